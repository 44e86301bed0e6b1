// global_steps.hpp -- every particle on one step, the smallest of all (timestep.hpp): the
// kick-drift-kick leapfrog of leapfrog.hpp, one rate evaluation a step (lecture note 03).
#pragma once

#include "stepping.hpp"

namespace shatter {

template <int D>
class GlobalSteps : public Stepper<D> {
public:
    // One step: kick, drift, predict; the rates at the new state; kick.
    void advance(Stepping<D>& s) override {
        TimeStep ts = choose_time_step(s.p, s.opt.step, s.opt.hydro.viscosity);
        s.check_collapse(ts);
        ts.dt = s.until_snapshot(ts.dt);
        s.count_step(ts.dt);
        const double t0 = cpu_seconds_now();
        s.reorder();
        s.integrator.kick_drift_predict(s.p, ts.dt, s.box);
        s.step_cpu += cpu_seconds_now() - t0;
        s.rates(s.p);
        const double t1 = cpu_seconds_now();
        s.integrator.kick(s.p, ts.dt);
        s.step_cpu += cpu_seconds_now() - t1;
        s.t += ts.dt;
        s.after_step({ts, s.p.size(), nullptr, true, s.step});
    }
};

}  // namespace shatter
