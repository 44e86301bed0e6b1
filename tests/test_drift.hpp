// tests/test_drift.hpp -- the drift of the conserved quantities over a run of fixed steps,
// shared by the conservation tests (test_conservation.cpp) and the cracking block
// (test_damage.cpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "run/diagnostics.hpp"

namespace shatter {

struct Drift {
    double momentum, angular, energy;
};

// What the energy error is measured against: the initial total energy (a gas cloud), the
// initial kinetic energy (a cold solid, whose internal energy is ~0), or |W| (a
// self-gravitating body).
enum class EnergyScale { total, kinetic, gravitational };

// Evaluates the rates, then takes `steps` fixed steps of dt; returns the largest drifts
// relative to sum m|v|, sum m|x||v| and the chosen energy scale.
template <class P, class Rates, class Integrator, class BoxType>
Drift step_and_measure(P& p, Rates&& rates, Integrator& leapfrog, const BoxType& box, double dt,
                       int steps, EnergyScale scale) {
    rates();
    const Conserved c0 = conserved_quantities(p, 0.0);
    double p_scale = 0.0, l_scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        p_scale += p.m[i] * p.v[i].norm();
        l_scale += p.m[i] * p.x[i].norm() * p.v[i].norm();
    }
    const double E_scale = scale == EnergyScale::total     ? c0.total()
                           : scale == EnergyScale::kinetic ? c0.kinetic
                                                           : std::abs(c0.potential);
    Drift drift{0, 0, 0};
    for (int s = 0; s < steps; ++s) {
        leapfrog.kick_drift_predict(p, dt, box);
        rates();
        leapfrog.kick(p, dt);
        const Conserved c = conserved_quantities(p, (s + 1) * dt);
        drift.momentum = std::max(drift.momentum, (c.momentum - c0.momentum).norm() / p_scale);
        drift.angular = std::max(drift.angular, (c.angular - c0.angular).norm() / l_scale);
        drift.energy = std::max(drift.energy, std::abs(c.total() - c0.total()) / E_scale);
    }
    return drift;
}

}  // namespace shatter
