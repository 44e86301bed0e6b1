// modules.hpp -- the physics modules the driver walks, in this order, at each point of a run
// where a module acts (module.hpp: its check, start, rates and stage closure). A new module
// is its own file and one line in this list (lecture note 03 sec. 3.7).
// Not in the list, because the driver's stages are theirs: hydrodynamics and the stress
// rate (hydro.hpp), the yield step at every stage's end (yield.hpp), self-gravity
// (rates.hpp: its h-terms join the pair loop).
#pragma once

#include <vector>

#include "physics/damage.hpp"
#include "physics/material.hpp"
#include "physics/module.hpp"
#include "physics/porosity.hpp"
#include "physics/uniform_gravity.hpp"

namespace shatter {

using PhysicsModules = ModuleList<DamageModule,          // Grady-Kipp damage from Weibull flaws
                                  PorosityModule,        // P-alpha porosity
                                  UniformGravityModule>;  // a uniform external field

// Each module's parameters that every problem has (module.hpp add_parameters).
inline void add_module_parameters(Parameters& par) {
    PhysicsModules::for_each([&](auto m) { m.add_parameters(par); });
}

// Before anything is written: each module's checks.
template <class Particles, class Options>
void check_modules(const Particles& p, const Materials& materials, const Options& opt) {
    PhysicsModules::for_each([&](auto m) { m.check(p, materials, opt); });
}

// Once, before the first stage of a new run.
template <class Particles>
void start_modules(Particles& p) {
    PhysicsModules::for_each([&](auto m) { m.start(p); });
}

// After the hydrodynamic rates: each module's own.
template <class Particles, class Options>
void module_rates(Particles& p, const Materials& materials, const Options& opt, const std::vector<char>* active) {
    PhysicsModules::for_each([&](auto m) { m.rates(p, materials, opt, active); });
}

// After each integrator stage: each module's closure (damage.hpp W5, porosity.hpp P7, P8).
template <class Particles>
void close_module_stages(Particles& p, const Materials* materials) {
    PhysicsModules::for_each([&](auto m) { m.close_stage(p, materials); });
}

}  // namespace shatter
