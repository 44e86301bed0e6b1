// rings.scenes.hpp -- the scene of problems/rings.cpp: 2-D solid with strength, linear
// (Murnaghan n = 1) EOS.
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/rings.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of rings.cpp recompiles rings.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct RingsScene : Scene<2, Murnaghan> {
    static constexpr bool strength = true;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::RingsScene>;
