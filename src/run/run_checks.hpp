// run_checks.hpp -- what a run refuses before it writes anything (exit 2, InputError):
// an impossible initial state, a particle count beyond the memory, a material index out of
// the set, a porous state beyond its crush curve, a first step too small for max_steps;
// and the messages that name the particle that set a collapsing step.
#pragma once

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>

#include <unistd.h>

#include "core/errors.hpp"
#include "sph/hydro.hpp"
#include "time/integrator.hpp"
#include "core/particles.hpp"
#include "run/run_options.hpp"

namespace shatter {

// Checks what the physics needs of the initial state, before anything is written: every
// state field that particles.hpp declares is finite and within its allowed values.
template <int D>
void check_initial_state(const Particles<D>& p) {
    if (p.size() == 0) throw InputError("the scene has no particles");
    p.for_each_field([&](const FieldSpec& s, const auto& q, const auto&...) {
        if (!s.state || !s.on) return;
        for (std::size_t i = 0; i < q.size(); ++i) {
            using T = typename std::decay_t<decltype(q)>::value_type;
            bool ok;
            if constexpr (std::is_arithmetic_v<T>) {
                ok = std::isfinite(static_cast<double>(q[i])) && s.admits(static_cast<double>(q[i]));
            } else {
                ok = q[i].allFinite();
            }
            if (ok) continue;
            std::ostringstream m;
            m << "particle " << p.id[i] << " has an impossible initial " << s.name;
            if constexpr (std::is_arithmetic_v<T>) m << " = " << static_cast<double>(q[i]);
            m << " [" << s.unit << "]; allowed: finite";
            if (std::isfinite(s.lo) || std::isfinite(s.hi)) {
                m << ", " << (s.lo_open ? "> " : ">= ") << s.lo;
                if (std::isfinite(s.hi)) m << " and <= " << s.hi;
            }
            throw InputError(m.str());
        }
    });
}

// Refuses the options that only a solid can use, in a fluid, and artificial stress without
// the spacing it is scaled by.
template <int D>
void check_solid_options(const Particles<D>& p, const RunOptions& opt) {
    if (opt.hydro.gradient == GradientForm::corrected && !p.scene.strength) {
        throw InputError("gradient=corrected is for solids (scenes with strength); use normalised or standard");
    }
    if (p.scene.strength && opt.strength.artificial_stress.on() && !(opt.strength.artificial_stress.spacing > 0.0)) {
        throw InputError("artificial stress needs the initial particle spacing (> 0)");
    }
}

// The memory of one particle of this scene, in bytes: every field it may carry (all
// options on), and its share of the neighbour list: half the particles within 2h, twice
// over (the list grows by doubling), 8 bytes a pair.
template <int D>
double bytes_per_particle_needed(const Scene& scene, double h_factor) {
    Particles<D> q(scene);
    q.resize(1);
    FieldOptions all;
    all.balsara = all.grad_norm = all.shear_rate = all.evolve_h = all.crack_moments = all.compaction_damage = true;
    q.configure(all);
    const double r = 2.0 * h_factor;  // kernel support in particle spacings
    const double within = D == 1 ? 2.0 * r : (D == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r);
    return q.bytes_per_particle() + 2.0 * 0.5 * within * sizeof(Pair);
}

// The flaw table's share of a particle: about ln N + 0.6 thresholds and one offset.
inline double flaw_bytes_per_particle(double count) {
    return (std::log(std::max(count, 1.0)) + 4.0) * sizeof(double) + sizeof(std::size_t);
}

// Refuses, before any particle is made, a count that the pair list cannot index (int) or
// that needs more than half of this machine's memory; `what` says where the count comes
// from ("N = 400: 400^3 lattice points").
template <int D>
void check_particle_count(const Scene& scene, double count, double h_factor, const std::string& what) {
    const double per_particle = bytes_per_particle_needed<D>(scene, h_factor) +
                                (scene.damage ? flaw_bytes_per_particle(count) : 0.0);
    const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
    const double limit = std::min(0.5 * memory, per_particle * 1e9);  // and at most 1e9 particles
    if (count >= 1.0 && count * per_particle <= limit) return;
    std::ostringstream s;
    s.precision(3);
    if (count < 1.0) {
        s << what << " gives no particles";
    } else {
        s << what << " gives " << count << " particles; at " << std::fixed << std::setprecision(0) << per_particle
          << std::defaultfloat << std::setprecision(3) << " bytes each (fields and neighbour pairs) they need "
          << count * per_particle << " bytes, more than " << limit << " (half of this machine's memory, and at "
          << "most 1e9 particles): use fewer particles";
    }
    throw InputError(s.str());
}

// The state of the particle that set a time step, for the messages below.
template <int D>
std::string limiting_particle(const Particles<D>& p, const TimeStep& ts) {
    const std::size_t i = ts.particle;
    std::ostringstream s;
    s << "limited by " << ts.limited_by << " of particle id " << p.id[i] << " at x = " << p.x[i].transpose()
      << ": rho = " << p.rho[i] << ", drho/dt = " << p.drho_dt[i] << ", u = " << p.u[i] << ", h = " << p.h[i]
      << ", |a| = " << p.dv_dt[i].norm();
    return s.str();
}

// Why the step collapsed, with the state of the particle that set it.
template <int D>
std::string step_collapse_message(const Particles<D>& p, const TimeStep& ts, double dt_first, double t,
                                  long step) {
    std::ostringstream s;
    s << "time step collapsed to dt = " << ts.dt << " s (the first step was " << dt_first << " s) at t = " << t
      << " (step " << step << "), " << limiting_particle(p, ts);
    return s.str();
}

// Stage: refuses, before anything is written, a run that its first time step shows
// cannot reach t_end within max_steps.
template <int D>
void check_step_count(const Particles<D>& p, const TimeStep& ts, const RunOptions& opt) {
    const double needed = opt.t_end / ts.dt;
    if (needed <= static_cast<double>(opt.max_steps)) return;
    std::ostringstream s;
    s << "t_end = " << opt.t_end << " s is about " << needed << " steps away at the first time step dt = " << ts.dt
      << " s (" << limiting_particle(p, ts) << "), more than max_steps = " << opt.max_steps
      << ": shorten t_end, change the parameters that set the sound speed or the acceleration, or raise max_steps";
    throw InputError(s.str());
}

// Stage: the checks that the first evaluation of the rates makes possible, before anything
// is written: a NaN from the set-up is refused input, and so is a run too long for
// max_steps. Returns the first time step, dt_1.
template <int D>
double check_first_rates(Particles<D>& p, const RunOptions& opt) {
    try {
        check_finite(p, 0.0, 0);
    } catch (const NonFiniteError& e) {
        throw InputError(std::string("the initial state gives a ") + e.what() +
                         " (before any step: check the set-up, e.g. too few neighbours for h_factor)");
    }
    const TimeStep first = choose_time_step(p, opt.step, opt.hydro.viscosity);
    check_step_count(p, first, opt);
    return first.dt;
}

}  // namespace shatter
