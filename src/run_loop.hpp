// run_loop.hpp -- the steps of a run: the state they start from (a new run's first rates,
// or a restart's stored state), then the global step or blocks of individual steps
// (integrator.hpp) to t_end, each followed by the guard, the observer, the progress line and
// the output due.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "diagnostics.hpp"
#include "errors.hpp"
#include "integrator.hpp"
#include "particles.hpp"
#include "rates.hpp"
#include "restart.hpp"
#include "run_checks.hpp"
#include "run_options.hpp"
#include "run_output.hpp"
#include "simulation.hpp"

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
    start_physics(p);
    integrator.finish_stage(p);
    if (opt.hydro.gradient == GradientForm::normalised) rates(p);
    rates(p);
    s.dt_first = check_first_rates(p, opt);
    return s;
}

// The loop of a run: steps from the starting state to t_end, with the global step or
// with individual (block) steps (integrator.hpp), and what follows each (sub)step: the
// guard, the observer, the progress line, conserved.dat and the snapshot due.
template <int D>
class RunLoop {
public:
    RunLoop(Particles<D>& p, const Box<D>& box, const RunOptions& opt, Leapfrog<D>& integrator,
            RateEvaluation<D>& rates, RunOutput<D>& output, const RunState& resumed,
            const StepObserver<D>& observe)
        : p_(p), box_(box), opt_(opt), integrator_(integrator), rates_(rates), output_(output), observe_(observe),
          blocks_(integrator, opt.blocks), t_(resumed.t), step_(resumed.step), dt_first_(resumed.dt_first),
          pending_order_(resumed.order), next_out_(std::min(resumed.scheduled + opt.dt_out, opt.t_end)),
          t_tiny_(1e-12 * opt.t_end), restarted_(!opt.restart.empty()), progress_(opt.progress_every_s, resumed.t) {}

    void run() {
        try {
            while (t_ < opt_.t_end - t_tiny_) {
                if (opt_.individual_steps) block();
                else global_step();
            }
        } catch (const RunError&) {
            output_.write_conserved();  // up to the last good step; snapshots on disk are kept
            throw;
        }
    }

    // What a snapshot's state holds of the run now (RunOutput adds the rest), the snapshot
    // due at `scheduled`.
    RunState clock_at(double scheduled) const {
        RunState s;
        s.t = t_, s.scheduled = scheduled, s.dt_first = dt_first_, s.step = step_;
        s.order = rates_.search.cell_order();
        return s;
    }
    double t() const { return t_; }
    long steps() const { return step_; }
    double updates() const { return updates_; }
    double step_cpu() const { return step_cpu_; }

private:
    // One step of every particle: kick, drift, predict; rates at the new state; kick. With
    // gravity on its own step (gravity_split.hpp) the step is a substep of the gravity step:
    // the first opens it, the last closes it with a new field.
    void global_step() {
        TimeStep ts = choose_time_step(p_, opt_.step, opt_.hydro.viscosity);
        check_collapse(ts);
        GravityKickWeights weights;
        if (opt_.gravity_split.on()) {
            weights = split_substep(ts);
        } else if (t_ + ts.dt > next_out_ - t_tiny_) {
            ts.dt = next_out_ - t_;
        }
        const GravityKickWeights* slow = opt_.gravity_split.on() ? &weights : nullptr;
        check_run_limits(opt_, ++step_, t_, ts.dt, cpu_seconds_now());  // CPU time of the process
        const double t0 = cpu_seconds_now();
        reorder();
        integrator_.kick_drift_predict(p_, ts.dt, box_, slow);
        step_cpu_ += cpu_seconds_now() - t0;
        rates_.gravity_due = gravity_left_ == 0.0;
        rates_(p_);
        const double t1 = cpu_seconds_now();
        integrator_.kick(p_, ts.dt, slow);
        step_cpu_ += cpu_seconds_now() - t1;
        t_ += ts.dt;
        if (gravity_left_ == 0.0) ++gravity_steps_;
        after_step(ts, p_.size());
    }

    // Stage: with individual steps, a gravity step opens at a block's start (every particle
    // synchronised): its length (G8: 2^k times the smallest particle step, cut to end at the
    // next snapshot), the opening kick and the fast rates after it.
    void open_gravity_step(double dt_smallest) {
        choose_gravity_step(dt_smallest);
        gravity_kick(p_, gravity_dt_);
        // the rates every particle's first half kick holds, of the kicked state (gravity_split.hpp;
        // measured: README table). Their search's order is the next reordering's (a restart's
        // stored order is that of the evaluation before it).
        rates_.gravity_due = false;
        rates_(p_);
        pending_order_.clear();
    }

    // A new gravity step's length (G8: 2^k times `dt`, cut to end at the next snapshot).
    void choose_gravity_step(double dt) {
        const double limit = gravity_step_limit(p_, opt_.gravity_split.eta, opt_.self_gravity.G);
        gravity_dt_ = gravity_step_length(dt, limit);
        if (t_ + gravity_dt_ > next_out_ - t_tiny_) gravity_dt_ = next_out_ - t_;
        gravity_left_ = gravity_dt_;
    }

    // Stage: a substep of the gravity step (gravity_split.hpp): a new gravity step where the
    // last one ended (G8: 2^k times the Courant step, cut to end at the next snapshot), the
    // substep's length (what is left, shared evenly) and its kick weights.
    GravityKickWeights split_substep(TimeStep& ts) {
        const bool opens = gravity_left_ == 0.0;
        if (opens) choose_gravity_step(ts.dt);
        ts.dt = gravity_substep(gravity_left_, ts.dt);
        const bool closes = ts.dt == gravity_left_;
        gravity_left_ = closes ? 0.0 : gravity_left_ - ts.dt;
        return gravity_kick_weights(opt_.gravity_split.kick, gravity_dt_, ts.dt, opens, closes);
    }

    // One block of individual steps, from a synchronisation point to the next
    // (integrator.hpp): the block and the levels from every particle's own step, then
    // substeps to the end of the next step to end, each with the rates of its active
    // particles only.
    void block() {
        const double t_block = t_;
        begin_block();
        while (!blocks_.block_ended()) substep(t_block);
    }

    // Stage: every particle's own step, the block's length and levels (the limiter across
    // the pairs of the last evaluation, which ended the last block), the reordering, and
    // every particle's first half kick.
    void begin_block() {
        particle_time_steps(p_, opt_.step, opt_.hydro.viscosity, dt_, [](std::size_t) { return true; });
        const TimeStep smallest = *std::min_element(dt_.begin(), dt_.end(),
                                                    [](const TimeStep& a, const TimeStep& b) { return a.dt < b.dt; });
        check_collapse(smallest);
        const double t0 = cpu_seconds_now();
        if (restarted_) rates_.search.build(p_.x, p_.h, box_);  // the limiter's pairs (a restart has none)
        restarted_ = false;
        if (opt_.gravity_split.on() && gravity_left_ == 0.0) open_gravity_step(smallest.dt);
        // the global rule: a step that would end within t_tiny of the next snapshot ends at it
        // (and, with gravity on its own step, a block ends at the gravity step's end at the latest)
        const double T = blocks_.plan_block(dt_, [&](double T) {
            T = t_ + T > next_out_ - t_tiny_ ? next_out_ - t_ : T;
            return opt_.gravity_split.on() ? std::min(T, gravity_left_) : T;
        }, rates_.search.pairs());
        if (opt_.gravity_split.on()) {
            block_closes_gravity_ = T == gravity_left_;
            gravity_left_ = block_closes_gravity_ ? 0.0 : gravity_left_ - T;
        }
        const std::vector<int> order = pending_order_.empty() ? rates_.search.cell_order() : pending_order_;
        reorder();
        blocks_.reorder(order);
        blocks_.start_block(p_);
        step_cpu_ += cpu_seconds_now() - t0;
    }

    // Stage: one substep: drift and predict every particle to the next step's end, the
    // rates of the active ones (of all, the global step's evaluation, where all are), their
    // kick, and, inside the block, their next steps.
    void substep(double t_block) {
        check_run_limits(opt_, ++step_, t_, blocks_.block_length(), cpu_seconds_now());
        const double t1 = cpu_seconds_now();
        blocks_.drift_predict(p_, blocks_.next_end(), box_);
        const bool all = blocks_.active_count() == p_.size();
        step_cpu_ += cpu_seconds_now() - t1;
        rates_.gravity_due = block_closes_gravity_ && blocks_.block_ended();
        if (all) rates_(p_);
        else rates_(p_, &blocks_.active());
        const double t2 = cpu_seconds_now();
        blocks_.end_kick(p_);
        if (opt_.gravity_split.on() && rates_.gravity_due) {  // the closing kick, with the new field
            gravity_kick(p_, gravity_dt_);
            ++gravity_steps_;
        }
        t_ = blocks_.block_ended() ? t_block + blocks_.block_length() : t_block + blocks_.elapsed();
        TimeStep ts{blocks_.block_length(), "block", 0};
        if (!blocks_.block_ended()) {
            particle_time_steps(p_, opt_.step, opt_.hydro.viscosity, dt_,
                                [&](std::size_t i) { return blocks_.active()[i] != 0; });
            ts = smallest_active_step();
            check_collapse(ts);
            const long collapsed = blocks_.start_active_steps(p_, dt_, rates_.pairs(), box_);
            if (collapsed >= 0) {
                throw RunError(step_collapse_message(p_, dt_[collapsed], dt_first_, t_, step_) +
                               " (below 2^-52 of the block of individual steps)");
            }
        }
        step_cpu_ += cpu_seconds_now() - t2;
        after_step(ts, blocks_.active_count(), all ? nullptr : &blocks_.active());
    }

    // The smallest step among the active particles' new ones, for the progress line.
    TimeStep smallest_active_step() const {
        TimeStep best{std::numeric_limits<double>::infinity(), "block", 0};
        for (std::size_t i = 0; i < p_.size(); ++i) {
            if (blocks_.active()[i] && dt_[i].dt < best.dt) best = dt_[i];
        }
        return best;
    }

    // Collapsed: a billionth of the first step, or too small to advance t at all.
    void check_collapse(const TimeStep& ts) const {
        if (!(ts.dt > 1e-9 * dt_first_) || !(t_ + ts.dt > t_)) {
            throw RunError(step_collapse_message(p_, ts, dt_first_, t_, step_));
        }
    }

    // cache locality: neighbours close in memory (after a restart: the stored order)
    void reorder() {
        p_.reorder(pending_order_.empty() ? rates_.search.cell_order() : pending_order_);
        pending_order_.clear();
    }

    // `updated`: the particles whose rates this step evaluated (individual steps), or null.
    void after_step(const TimeStep& ts, std::size_t count, const std::vector<char>* updated = nullptr) {
        updates_ += static_cast<double>(count);
        const bool injected = step_ == opt_.inject_nan_step;
        if (injected) p_.v[p_.size() / 2][0] = std::nan("");
        check_finite(p_, t_, step_, injected ? nullptr : updated);
        // with gravity on its own step the state is whole at the step's boundaries only
        const bool synchronised = !opt_.gravity_split.on() ||
                                  (gravity_left_ == 0.0 && (!opt_.individual_steps || blocks_.block_ended()));
        if (observe_ && synchronised) observe_(t_, p_);
        progress_.update(opt_, t_, step_, ts, updates_);
        const bool snapshot_due = t_ >= next_out_ - t_tiny_;
        // with gravity on its own step: at its boundaries only, where phi is the current one
        const bool record_due = opt_.gravity_split.on()
                                    ? synchronised && gravity_steps_ % opt_.conserved_every == 0
                                    : step_ % opt_.conserved_every == 0;
        if (record_due || snapshot_due) output_.record(p_, t_);
        if (snapshot_due) {
            output_.snapshot(p_, t_, clock_at(next_out_));
            if (opt_.verbose) {
                std::printf("%s: t = %.6g  step %ld  dt = %.3g (%s)  snapshot %d\n", opt_.problem.c_str(), t_, step_,
                            ts.dt, ts.limited_by, output_.snapshots() - 1);
            }
            next_out_ = std::min(next_out_ + opt_.dt_out, opt_.t_end);
        }
    }

    Particles<D>& p_;
    const Box<D>& box_;
    const RunOptions& opt_;
    Leapfrog<D>& integrator_;
    RateEvaluation<D>& rates_;
    RunOutput<D>& output_;
    const StepObserver<D>& observe_;
    BlockSteps<D> blocks_;
    double t_;
    long step_;
    double dt_first_;
    std::vector<int> pending_order_;  // the reordering the next step begins with
    double next_out_, t_tiny_;
    bool restarted_;
    ProgressLine progress_;
    std::vector<TimeStep> dt_;  // individual steps: each particle's own
    double updates_ = 0.0, step_cpu_ = 0.0;
    // gravity on its own step: the one under way, what is left of it, how many have ended
    double gravity_dt_ = 0.0, gravity_left_ = 0.0;
    long gravity_steps_ = 0;
    bool block_closes_gravity_ = false;  // individual steps: the block under way ends the gravity step
};

}  // namespace shatter
