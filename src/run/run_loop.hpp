// run_loop.hpp -- the steps of a run: the state they start from (a new run's first rates,
// or a restart's stored state), then the steps to t_end by the way the options choose
// (stepping.hpp: global steps, gravity on its own step, individual steps), each followed by
// the guard, the observer, the progress line and the output due.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "run/diagnostics.hpp"
#include "core/errors.hpp"
#include "run/global_steps.hpp"
#include "run/individual_steps.hpp"
#include "time/integrator.hpp"
#include "core/particles.hpp"
#include "run/rates.hpp"
#include "run/restart.hpp"
#include "run/run_checks.hpp"
#include "run/run_options.hpp"
#include "run/run_output.hpp"
#include "run/simulation.hpp"
#include "run/split_steps.hpp"
#include "run/stepping.hpp"

namespace shatter {

// Stage: the state the steps start from. A restart takes it whole from the snapshot's
// state file (restart.hpp), the rates of the step that ended there included; a new run
// finishes its initial state (the same floor, yield and h bounds) and evaluates the first
// rates, after a warm-up evaluation that gathers c_i of eq. H6 (gradients.hpp) for the first
// real one.
template <int D>
RunState starting_state(Particles<D>& p, const Leapfrog<D>& integrator, RateEvaluation<D>& rates,
                        const RunOptions& opt, const Parameters& par) {
    RunState s;
    if (!opt.restart.empty()) {
        s = read_state(opt.restart, p, par, opt.problem);
        if (!(opt.t_end > s.t)) {
            throw InputError("restart: the snapshot is at t = " + show(s.t) + " s; t_end = " + show(opt.t_end) +
                             " s must be later");
        }
        return s;
    }
    start_modules(p);
    integrator.finish_stage(p);
    if (opt.hydro.gradient == GradientForm::normalised) rates(p);
    rates(p);
    s.dt_first = check_first_rates(p, opt);
    return s;
}

// The way of stepping the options ask for (stepping.hpp).
template <int D>
std::unique_ptr<Stepper<D>> make_stepper(const Leapfrog<D>& integrator, const RunOptions& opt) {
    if (opt.individual_steps) return std::make_unique<IndividualSteps<D>>(integrator, opt);
    if (opt.gravity_split.on()) return std::make_unique<SplitSteps<D>>();
    return std::make_unique<GlobalSteps<D>>();
}

// The loop of a run: the steps from the starting state to t_end, and what follows each:
// the guard, the observer, the progress line, conserved.dat and the snapshot due.
template <int D>
class RunLoop {
public:
    RunLoop(Particles<D>& p, const Box<D>& box, const RunOptions& opt, Leapfrog<D>& integrator,
            RateEvaluation<D>& rates, RunOutput<D>& output, const RunState& resumed, const StepObserver<D>& observe)
        : s_{p, box, opt, integrator, rates, [this](const StepDone& d) { after_step(d); }, resumed.t, resumed.step,
             resumed.dt_first, std::min(resumed.scheduled + opt.dt_out, opt.t_end), 1e-12 * opt.t_end,
             resumed.order, !opt.restart.empty()},
          stepper_(make_stepper(integrator, opt)), output_(output), observe_(observe),
          progress_(opt.progress_every_s, resumed.t) {}
    RunLoop(const RunLoop&) = delete;  // s_.after_step holds `this`

    void run() {
        try {
            while (s_.t < s_.opt.t_end - s_.t_tiny) stepper_->advance(s_);
        } catch (const RunError&) {
            output_.write_conserved();  // up to the last good step; snapshots on disk are kept
            throw;
        }
    }

    // What a snapshot's state holds of the run now (RunOutput adds the rest), the snapshot
    // due at `scheduled`.
    RunState clock_at(double scheduled) const {
        RunState state;
        state.t = s_.t, state.scheduled = scheduled, state.dt_first = s_.dt_first, state.step = s_.step;
        state.order = s_.rates.search.cell_order();
        return state;
    }
    double t() const { return s_.t; }
    long steps() const { return s_.step; }
    double updates() const { return updates_; }
    double step_cpu() const { return s_.step_cpu; }

private:
    // After every step (individual steps: substep), with what it did.
    void after_step(const StepDone& d) {
        Particles<D>& p = s_.p;
        const RunOptions& opt = s_.opt;
        updates_ += static_cast<double>(d.count);
        const bool injected = s_.step == opt.inject_nan_step;
        if (injected) p.v[p.size() / 2][0] = std::nan("");
        check_finite(p, s_.t, s_.step, injected ? nullptr : d.updated);
        if (observe_ && d.synchronised) observe_(s_.t, p);
        progress_.update(opt, s_.t, s_.step, d.ts, updates_);
        const bool snapshot_due = s_.t >= s_.next_out - s_.t_tiny;
        const bool record_due = d.synchronised && d.record_count % opt.conserved_every == 0;
        if (record_due || snapshot_due) output_.record(p, s_.t);
        if (snapshot_due) {
            output_.snapshot(p, s_.t, clock_at(s_.next_out));
            if (opt.verbose) {
                std::printf("%s: t = %.6g  step %ld  dt = %.3g (%s)  snapshot %d\n", opt.problem.c_str(), s_.t, s_.step,
                            d.ts.dt, d.ts.limited_by, output_.snapshots() - 1);
            }
            s_.next_out = std::min(s_.next_out + opt.dt_out, opt.t_end);
        }
    }

    Stepping<D> s_;
    std::unique_ptr<Stepper<D>> stepper_;
    RunOutput<D>& output_;
    const StepObserver<D>& observe_;
    ProgressLine progress_;
    double updates_ = 0.0;
};

}  // namespace shatter
