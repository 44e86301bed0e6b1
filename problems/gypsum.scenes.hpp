// gypsum.scenes.hpp -- the scenes of problems/gypsum.cpp: 3-D porous solid with damage and
// Collins strength + friction (or von Mises).
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/gypsum.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of gypsum.cpp recompiles gypsum.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "porosity.hpp"
#include "strength.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct GypsumVonMisesScene : Scene<3, Materials<Porous<Tillotson>>> {
    static constexpr bool strength = true;
    static constexpr bool damage = true;
    static constexpr bool multi_material = true;  // 0: the target, 1: the projectile
    static constexpr bool porosity = true;
};
struct GypsumScene : GypsumVonMisesScene {
    static constexpr bool friction = true;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::GypsumVonMisesScene, shatter::GypsumScene>;
