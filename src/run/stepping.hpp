// stepping.hpp -- what every way of stepping a run works on (Stepping: the particles, the
// integrator and the rates, the run's clock, the driver's work after each step) and the
// interface of a way (Stepper), whose advance() the run loop (run_loop.hpp) calls until
// t_end. The ways, each in its own file:
//   global_steps.hpp      every particle on the smallest step: kick-drift-kick (leapfrog.hpp)
//   split_steps.hpp       the same, with self-gravity on a step of its own (gravity_split.hpp)
//   individual_steps.hpp  each particle on its own power-of-two step (block_steps.hpp), with
//                         or without gravity on its own step
// make_stepper() (run_loop.hpp) picks the one the run options ask for.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "time/leapfrog.hpp"
#include "core/particles.hpp"
#include "run/rates.hpp"
#include "run/run_checks.hpp"
#include "run/run_options.hpp"
#include "time/timestep.hpp"

namespace shatter {

// What a step tells the driver: the step and what limited it, how many particles it
// updated (and which: null for all), whether the state is whole (with gravity on its own
// step only at a gravity step's end), and the count that conserved_every divides (the
// steps, or the gravity steps ended).
struct StepDone {
    TimeStep ts;
    std::size_t count;
    const std::vector<char>* updated = nullptr;
    bool synchronised = true;
    long record_count = 0;
};

template <int D>
struct Stepping {
    Particles<D>& p;
    const Box<D>& box;
    const RunOptions& opt;
    Leapfrog<D>& integrator;
    RateEvaluation<D>& rates;
    std::function<void(const StepDone&)> after_step;  // the driver's: guard, observer, output
    double t;         // [s]
    long step;        // steps (individual steps: substeps) so far
    double dt_first;  // the first step, against which a collapse is measured [s]
    double next_out;  // the time of the next snapshot [s]
    double t_tiny;    // 1e-12 t_end: a step that would end this close to a snapshot ends at it
    std::vector<int> pending_order;  // a restart's stored order: the next reordering's
    bool restarted;                  // no neighbour search yet (a restart's first block)
    double step_cpu = 0.0;           // the integrator's CPU seconds (the rates count their own)

    // max_steps and max_cpu_s (RunError, exit 3), counting this step of length dt.
    void count_step(double dt) { check_run_limits(opt, ++step, t, dt, cpu_seconds_now()); }

    // dt, or what is left to the next snapshot where a step of dt would reach it.
    double until_snapshot(double dt) const { return t + dt > next_out - t_tiny ? next_out - t : dt; }

    // Collapsed: a billionth of the first step, or too small to advance t at all.
    void check_collapse(const TimeStep& ts) const {
        if (!(ts.dt > 1e-9 * dt_first) || !(t + ts.dt > t)) {
            throw RunError(step_collapse_message(p, ts, dt_first, t, step));
        }
    }

    // Cache locality: neighbours close in memory (after a restart: the stored order).
    void reorder() {
        p.reorder(pending_order.empty() ? rates.search.cell_order() : pending_order);
        pending_order.clear();
    }

    // One step of every particle, dt long: kick, drift, predict (leapfrog.hpp); the rates at
    // the new state; kick. With `weights`, the kicks carry self-gravity's impulse
    // (gravity_split.hpp).
    void kick_drift_kick(double dt, const GravityKickWeights* weights = nullptr) {
        const double t0 = cpu_seconds_now();
        reorder();
        integrator.kick_drift_predict(p, dt, box, weights);
        step_cpu += cpu_seconds_now() - t0;
        rates(p);
        const double t1 = cpu_seconds_now();
        integrator.kick(p, dt, weights);
        step_cpu += cpu_seconds_now() - t1;
    }
};

template <int D>
class Stepper {
public:
    virtual ~Stepper() = default;
    virtual void advance(Stepping<D>& s) = 0;  // one step, or one block of individual steps
};

}  // namespace shatter
