// scene.hpp -- how a problem declares the physics it uses: a plain value, chosen at run time.
//
// A scene says which modules a run switches on, e.g.
//     const Scene gas;                                             // hydrodynamics only
//     const Scene elastic{.strength = true};                       // an elastic solid
//     const Scene rock{.strength = true, .friction = true, .gravity = GravityModel::tree};
// The particle container (particles.hpp) sizes only the fields of the modules a scene
// switches on, and the driver calls only those modules, so a run pays only for what it
// uses (bytes_per_particle() and the particle-updates per second measure it). The engine
// is compiled once per dimension, into the library every problem links (engine.hpp);
// the dimension is the one template parameter of the particles.
// check_scene() refuses a combination that makes no sense (friction without strength,
// ...) before anything is written (InputError, exit 2).
#pragma once

#include <string>

#include "core/errors.hpp"

namespace shatter {

enum class GravityModel { none, direct, tree };

struct Scene {
    // Deviatoric stress S with the Jaumann rate and a yield criterion (strength.hpp).
    bool strength = false;
    // Pressure-dependent yield (Collins et al. 2004) and friction of damaged rock
    // (friction.hpp); needs strength. Brings the per-particle damage D.
    bool friction = false;
    // A uniform external gravity field g along -y (2-D) or -z (3-D); its value is a run option.
    bool external_gravity = false;
    // Grady-Kipp tensile damage grown from Weibull flaws (damage.hpp); needs strength.
    // Brings D, D^(1/3), the active-flaw record and the flaw table.
    bool damage = false;
    // Several materials (a target and a projectile): a per-particle material index into the
    // run's Materials (material.hpp), each with its EOS, strength and friction. Needs strength.
    bool multi_material = false;
    // P-alpha porosity with a crush curve (porosity.hpp): the per-particle distention; each
    // material's EOS is a matrix EOS with its crush curve (Porous).
    bool porosity = false;
    // Self-gravity (gravity.hpp): none, direct summation or a Barnes-Hut tree.
    GravityModel gravity = GravityModel::none;

    bool self_gravity() const { return gravity != GravityModel::none; }
    // A damaged particle carries (1 - D) P in tension (friction.hpp): friction or damage scenes.
    bool damaged_pressure() const { return friction || damage; }
};

// Refuses a combination of physics that makes no sense, in `dim` dimensions.
inline void check_scene(const Scene& s, int dim) {
    if (dim < 1 || dim > 3) throw InputError("a scene has 1, 2 or 3 dimensions");
    if (s.friction && !s.strength) throw InputError("friction acts on the deviatoric stress: it needs strength");
    if (s.external_gravity && dim < 2) throw InputError("external gravity acts along y or z: dim >= 2");
    if (s.damage && !s.strength) throw InputError("damage grows from the stress and acts on it: it needs strength");
    if (s.multi_material && !s.strength) {
        throw InputError("a set of materials carries their strength: it needs strength");
    }
}

}  // namespace shatter
