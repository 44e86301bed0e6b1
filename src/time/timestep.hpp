// timestep.hpp -- the time-step criteria: each particle's limits (Courant, acceleration,
// the rate limiters its fields declare), the global step and the individual ones.
//
// Time step (Monaghan 1992 sec. 10.3; Benz & Asphaug 1994 sec. 2.5):
//   courant       dt_c = C_cour  min_i h_i / (c_i + 1.2 (alpha c_i + beta max_j|mu_ij|)),
//                 (with the viscosity switch, alpha = its alpha_max)
//                 c_i the fastest wave: the longitudinal speed of a solid, cs of a gas
//   acceleration  dt_a = C_acc   min_i sqrt(h_i / |a_i|), a_i the whole acceleration (with
//                 gravity on its own step, gravity_split.hpp: the fast part and a_grav)
//   (individual steps take each particle's own limit, its Courant speed the fastest wave
//   of the particle and its neighbours, max(c_i, max_j c_j): c_neighbours)
//   rate limiter  dt_q = C_rate  min_i (|q_i| + q_floor) / |dq_i/dt|  for every evolved
//                 scalar declared with a limiter: rho (floor rho_min), u (floor u_floor;
//                 off when u_floor = 0) and D^(1/3) (floor 1, damage scenes);
//                 dt_alpha = delta_alpha / |dalpha/dt| for the distention (porosity scenes)
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include "sph/hydro.hpp"
#include "core/particles.hpp"

namespace shatter {

struct StepControl {
    double courant = 0.3;        // C_cour [1]
    double acceleration = 0.25;  // C_acc [1]
    double rate = 0.25;          // C_rate [1]
    double dt_max = std::numeric_limits<double>::infinity();  // [s]
};

struct TimeStep {
    double dt;
    // "courant", "acceleration", a field's rate limiter ("rate:rho", "rate:u", "rate:damage",
    // "rate:alpha": particles.hpp), "dt_max", or "block" (the block of individual steps)
    const char* limited_by;
    std::size_t particle = 0;  // slot of the particle that sets dt
};

// Every step limit of every particle: take(dt, why, i) once per criterion and particle,
// in a fixed order (Courant and acceleration particle by particle, then the rate limiters
// field by field). `wanted(i)` says which particles to visit.
template <int D, class Take, class Wanted>
void for_each_step_limit(const Particles<D>& p, const StepControl& ctl, const ViscosityOptions& visc,
                         Take&& take, Wanted&& wanted) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!wanted(i)) continue;
        // individual steps: the fastest wave of the particle and its neighbours
        const double c = p.c_neighbours.empty() ? p.signal_speed(i) : std::max(p.signal_speed(i), p.c_neighbours[i]);
        // with the viscosity switch (viscosity.hpp H13) alpha is its alpha_max: with the
        // particle's own alpha the plate is unstable at C_cour = 0.3 (docs/studies.md)
        const double signal = c + 1.2 * (visc.alpha * c + visc.beta * p.mu_max[i]);
        take(ctl.courant * p.h[i] / signal, "courant", i);
        // with gravity on its own step (gravity_split.hpp) the rate is the fast part: add a_grav
        const double a = p.options.gravity_split ? (p.dv_dt[i] + p.a_grav[i]).norm() : p.dv_dt[i].norm();
        if (a > 0.0) take(ctl.acceleration * std::sqrt(p.h[i] / a), "acceleration", i);
    }
    p.for_each_field([&](const FieldSpec& s, const auto& q, const auto&... rate) {
        if constexpr (sizeof...(rate) == 1) {
            using T = typename std::decay_t<decltype(q)>::value_type;
            if constexpr (std::is_same_v<T, double>) {
                if (!s.evolved || s.limiter == nullptr) return;
                const auto& dq = (rate, ...);
                for (std::size_t i = 0; i < q.size(); ++i) {
                    const double r = std::abs(dq[i]);
                    if (!(r > 0.0) || !wanted(i)) continue;
                    take(s.limiter_step > 0.0 ? s.limiter_step / r : ctl.rate * (std::abs(q[i]) + s.limiter_floor) / r,
                         s.limiter, i);
                }
            }
        }
    });
}

// The global step: the smallest limit of all.
template <int D>
TimeStep choose_time_step(const Particles<D>& p, const StepControl& ctl, const ViscosityOptions& visc) {
    TimeStep step{ctl.dt_max, "dt_max", 0};
    for_each_step_limit(p, ctl, visc, [&](double dt, const char* why, std::size_t i) {
        if (dt < step.dt) step = {dt, why, i};
    }, [](std::size_t) { return true; });
    return step;
}

// Each particle's own step (individual time steps): dt[i] and what limits it, for the
// particles with wanted(i); the others' entries are left as they are.
template <int D, class Wanted>
void particle_time_steps(const Particles<D>& p, const StepControl& ctl, const ViscosityOptions& visc,
                         std::vector<TimeStep>& dt, Wanted&& wanted) {
    dt.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (wanted(i)) dt[i] = {ctl.dt_max, "dt_max", i};
    }
    for_each_step_limit(p, ctl, visc, [&](double step, const char* why, std::size_t i) {
        if (step < dt[i].dt) dt[i] = {step, why, i};
    }, wanted);
}

}  // namespace shatter
