// global_steps.hpp -- every particle on one step, the smallest of all (timestep.hpp): the
// kick-drift-kick leapfrog of leapfrog.hpp, one rate evaluation a step (lecture note 03).
#pragma once

#include "run/stepping.hpp"

namespace shatter {

template <int D>
class GlobalSteps : public Stepper<D> {
public:
    // One step: the smallest particle step (cut to end at the next snapshot), then
    // kick, drift, predict; the rates at the new state; kick (Stepping::kick_drift_kick).
    void advance(Stepping<D>& s) override {
        TimeStep ts = choose_time_step(s.p, s.opt.step, s.opt.hydro.viscosity);
        s.check_collapse(ts);
        ts.dt = s.until_snapshot(ts.dt);
        s.count_step(ts.dt);
        s.kick_drift_kick(ts.dt);
        s.t += ts.dt;
        s.after_step({ts, s.p.size(), nullptr, true, s.step});
    }
};

}  // namespace shatter
