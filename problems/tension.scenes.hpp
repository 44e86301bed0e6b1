// tension.scenes.hpp -- the scene of problems/tension.cpp: a 1-D solid with strength and
// damage, Tillotson.
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/tension.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of tension.cpp recompiles tension.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct TensionScene : Scene<1, Tillotson> {
    static constexpr bool strength = true;
    static constexpr bool damage = true;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::TensionScene>;
