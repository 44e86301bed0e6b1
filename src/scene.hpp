// scene.hpp -- how a problem declares the physics it uses.
//
// A scene is a small compile-time description, in the problem's scenes header
// (problems/NAME.scenes.hpp), e.g.
//     template <int D> using GasScene = shatter::Scene<D, shatter::IdealGas>;
//     struct ElasticScene : shatter::Scene<2, Murnaghan> { static constexpr bool strength = true; };
// The driver tests these constants with `if constexpr`, so physics that a scene leaves
// off is still compiled and type-checked but costs no time, and the particle container
// (particles.hpp) allocates no memory for its fields. The engine is compiled once for
// each scene of the header's list (simulation.hpp SceneList, engine.hpp).
//
// The physics a scene can switch on, each off in the base scene. check_scene() refuses at
// compile time a combination that makes no sense (friction without strength, ...).
#pragma once

namespace shatter {

enum class GravityModel { none, direct, tree };

template <int Dim, class EquationOfState>
struct Scene {
    static_assert(Dim >= 1 && Dim <= 3, "a scene has 1, 2 or 3 dimensions");
    static constexpr int dim = Dim;
    using Eos = EquationOfState;

    // Deviatoric stress S with the Jaumann rate and a yield criterion (strength.hpp).
    static constexpr bool strength = false;
    // Pressure-dependent yield (Collins et al. 2004) and friction of damaged rock
    // (friction.hpp); needs strength. Brings the per-particle damage D.
    static constexpr bool friction = false;
    // A uniform external gravity field g along -y (2-D) or -z (3-D); its value is a run option.
    static constexpr bool external_gravity = false;
    // Grady-Kipp tensile damage grown from Weibull flaws (damage.hpp); needs strength.
    // Brings D, D^(1/3), the active-flaw record and the flaw table.
    static constexpr bool damage = false;
    // Several materials (a target and a projectile): a per-particle material index, and
    // the scene's Eos is a Materials<Eos> set (strength.hpp): each material's EOS,
    // strength and (friction scenes) friction. Needs strength.
    static constexpr bool multi_material = false;
    // P-alpha porosity with a crush curve (porosity.hpp): the per-particle distention, and
    // the scene's Eos is Porous<Matrix> (or Materials<Porous<Matrix>>), a matrix EOS with
    // its crush curve.
    static constexpr bool porosity = false;
    // Self-gravity (gravity.hpp): none, direct summation or a Barnes-Hut tree.
    static constexpr GravityModel gravity = GravityModel::none;
};

// Refuses, at compile time, a combination of physics that makes no sense.
template <class S>
constexpr void check_scene() {
    static_assert(!S::friction || S::strength, "friction acts on the deviatoric stress: it needs strength");
    static_assert(!S::external_gravity || S::dim >= 2, "external gravity acts along y or z: dim >= 2");
    static_assert(!S::damage || S::strength, "damage grows from the stress and acts on it: it needs strength");
    static_assert(!S::multi_material || S::strength, "a set of materials carries their strength: it needs strength");
}

}  // namespace shatter
