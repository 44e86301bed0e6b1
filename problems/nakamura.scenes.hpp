// nakamura.scenes.hpp -- the scenes of problems/nakamura.cpp: 3-D solid with strength and
// damage, Tillotson (fracture=off: no damage).
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/nakamura.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of nakamura.cpp recompiles nakamura.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "strength.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct IntactScene : Scene<3, Materials<Tillotson>> {
    static constexpr bool strength = true;
    static constexpr bool multi_material = true;  // 0: the target, 1: the projectile
};
struct NakamuraScene : IntactScene {
    static constexpr bool damage = true;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::IntactScene, shatter::NakamuraScene>;
