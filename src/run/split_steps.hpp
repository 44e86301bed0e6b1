// split_steps.hpp -- every particle on one step, with self-gravity on a step of its own
// (gravity_step > 0): the multiple-time-step leapfrog of gravity_split.hpp. A gravity step
// is whole substeps of the global scheme (global_steps.hpp): the first carries the opening
// kick, the last the closing one with the new field; the tree is walked at its end only.
#pragma once

#include "time/gravity_split.hpp"
#include "run/stepping.hpp"

namespace shatter {

template <int D>
class SplitSteps : public Stepper<D> {
public:
    // One substep: kick, drift, predict (with the gravity step's kick weights); the rates
    // at the new state (the field at the gravity step's end only); kick.
    void advance(Stepping<D>& s) override {
        TimeStep ts = choose_time_step(s.p, s.opt.step, s.opt.hydro.viscosity);
        s.check_collapse(ts);
        const GravityKickWeights weights = substep(s, ts);
        s.count_step(ts.dt);
        s.rates.gravity_due = gravity_.over();
        s.kick_drift_kick(ts.dt, &weights);
        s.t += ts.dt;
        if (gravity_.over()) ++gravity_.ended;
        s.after_step({ts, s.p.size(), nullptr, gravity_.over(), gravity_.ended});
    }

private:
    // Stage: a new gravity step where the last one ended (G8: 2^k times the Courant step),
    // the substep's length (what is left, shared evenly) and its kick weights.
    GravityKickWeights substep(Stepping<D>& s, TimeStep& ts) {
        const bool opens = gravity_.over();
        if (opens) {
            const double limit = gravity_step_limit(s.p, s.opt.gravity_split.eta, s.opt.self_gravity.G);
            gravity_.open(ts.dt, limit, s.t, s.next_out, s.t_tiny);
        }
        ts.dt = gravity_substep(gravity_.left, ts.dt);
        const bool closes = ts.dt == gravity_.left;
        gravity_.left = closes ? 0.0 : gravity_.left - ts.dt;
        return gravity_kick_weights(s.opt.gravity_split.kick, gravity_.length, ts.dt, opens, closes);
    }

    GravityStep gravity_;
};

}  // namespace shatter
