// physics.hpp -- what the physics modules do at the three points of a run where the driver
// calls them without naming them:
//   check_physics_input   before anything is written: each module's checks of the initial
//                         state and of the options it needs (run() in engine.hpp)
//   start_physics         once, before the first stage of a new run (not a restart): what
//                         a module records of the starting state (run_loop.hpp)
//   physics_rates         after the hydrodynamic (and strength) rates: the rates a module
//                         adds of its own (RateEvaluation in rates.hpp)
//   close_physics_stage   after each integration stage, once the fields' own clamps are
//                         applied: what brings a module's state back to where it is allowed
//                         (Leapfrog::finish_stage in leapfrog.hpp)
// Each is a list of `if (scene.module)` lines, in the order the physics needs; a scene
// pays only for the modules it switches on (a branch per call, none per particle or pair). A new module adds its lines here (and
// its fields in particles.hpp); rates.hpp, leapfrog.hpp and engine.hpp stay as they are.
// Hydrodynamics itself (hydro.hpp) and self-gravity (gravity.hpp, whose h-terms join the
// hydrodynamic pair loop) are called by RateEvaluation directly. `RunOptions` is the run's
// options (run_options.hpp), a template parameter here only because run_options.hpp
// includes the integrator, which includes this header.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include "damage.hpp"
#include "errors.hpp"
#include "friction.hpp"
#include "hydro.hpp"
#include "material.hpp"
#include "particles.hpp"
#include "porosity.hpp"
#include "strength.hpp"

namespace shatter {

// Refuses a particle whose material index is not in the scene's set of materials.
template <int D>
void check_materials(const Particles<D>& p, const Materials& materials) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.material[i] >= materials.size()) {
            throw InputError("particle " + show(p.id[i]) + " has material " + show(static_cast<long>(p.material[i])) +
                             ", but the scene has " + show(static_cast<long>(materials.size())) + " materials");
        }
    }
}

// Refuses a porous particle whose state lies beyond its crush curve (more distended than
// the curve allows at its pressure; porosity.hpp), or beyond alpha_0.
template <int D>
void check_distention(const Particles<D>& p, const Materials& materials) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Porous& e = particle_eos(p, materials, i);
        double P, cs;
        e.evaluate(p.rho[i], p.u[i], p.distention[i], P, cs);
        const double allowed = e.porous() ? e.crush().distention(P) : 1.0;
        if (p.distention[i] <= allowed * (1.0 + 1e-12)) continue;
        throw InputError("particle " + show(p.id[i]) + " starts with distention alpha = " + show(p.distention[i]) +
                         " at P = " + show(P) + " Pa, beyond its crush curve (alpha <= " + show(allowed) +
                         "): a porous solid starts at rho = rho_s0 / alpha_0 and P <= 0, or on the curve");
    }
}

// Before the run: the flaws (damage.hpp), the material indices, the distention against its
// crush curve, and the options that only a solid can use.
template <int D, class RunOptions>
void check_physics_input(const Particles<D>& p, const Materials& materials, const RunOptions& opt) {
    const Scene& scene = p.scene;
    if (scene.damage) check_flaws(p, opt.damage);
    if (scene.multi_material) check_materials(p, materials);
    if (scene.porosity) check_distention(p, materials);
    if (opt.hydro.gradient == GradientForm::corrected && !scene.strength) {
        throw InputError("gradient=corrected is for solids (scenes with strength); use normalised or "
                         "standard");
    }
    if (scene.strength && opt.strength.artificial_stress.on() &&
        !(opt.strength.artificial_stress.spacing > 0.0)) {
        throw InputError("artificial stress needs the initial particle spacing (> 0)");
    }
}

// Before the first stage of a new run: the distention that compaction damage counts from
// (porosity.hpp eq. P8).
template <int D>
void start_physics(Particles<D>& p) {
    if (p.scene.porosity) {
        if (!p.distention_start.empty()) p.distention_start = p.distention;
    }
}

// A uniform external field: g along -y in 2-D, -z in 3-D.
template <int D>
void add_uniform_gravity(Particles<D>& p, double g) {
    for (std::size_t i = 0; i < p.size(); ++i) p.dv_dt[i][D - 1] -= g;
}

// After the hydrodynamic rates: damage growth (damage.hpp), the distention's rate
// (porosity.hpp), the external field. With `active` (individual time steps) only the
// active particles' rates.
template <int D, class RunOptions>
void physics_rates(Particles<D>& p, const Materials& materials, const RunOptions& opt,
                   const std::vector<char>* active) {
    const Scene& scene = p.scene;
    if (scene.damage) damage_rates(p, opt.damage, opt.strength, &materials, active);
    if (scene.porosity) {
        distention_rates(p, [&](std::size_t i) -> const Porous& { return particle_eos(p, materials, i); }, active);
    }
    if (scene.external_gravity) add_uniform_gravity(p, opt.external_g);
}

// After a stage: the damage cap (damage.hpp eq. W5), the distention returned to its crush
// curve (porosity.hpp eq. P7; before the yield limit, which takes P), the damage from
// compaction added (eq. P8, where that option is on), then the yield limit
// (strength.hpp eq. S5; with friction.hpp's strength in friction scenes, reduced by the
// damage; each material's Y0 and u_melt in a scene of several).
// `materials` may be null only in a scene without friction, porosity or several materials.
template <int D>
void close_physics_stage(Particles<D>& p, const Materials* materials, const StrengthParameters& strength,
                         const FrictionParameters& friction) {
    const Scene& scene = p.scene;
    if ((scene.friction || scene.porosity || scene.multi_material) && materials == nullptr) {
        throw std::invalid_argument("close_physics_stage: a friction, porous or multi-material scene needs its "
                                    "materials");
    }
    if (scene.damage) apply_damage_cap(p);
    if (scene.porosity) {
        const auto eos_of = [&](std::size_t i) -> const Porous& { return particle_eos(p, *materials, i); };
        return_to_crush_curves(p, eos_of);
        if (scene.damage) add_compaction_damage(p, eos_of);
    }
    if (scene.friction) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            double P, cs;
            particle_pressure(p, *materials, i, P, cs);
            const double rate = p.shear_rate.empty() ? 0.0 : p.shear_rate[i];
            const double u_melt = particle_strength(p, i, *materials, strength).u_melt;
            limit_to_yield_surface(p.S[i], yield_strength(particle_friction(p, i, *materials, friction), P, p.u[i],
                                                          u_melt, p.damage[i], rate));
        }
    } else if (scene.multi_material) {
        limit_stresses(p, [&](std::size_t i) -> const StrengthParameters& { return materials->strength(p.material[i]); });
    } else if (scene.strength) {
        limit_stresses(p, strength);
    }
}

}  // namespace shatter
