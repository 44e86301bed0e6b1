// flyer.scenes.hpp -- the scenes of problems/flyer.cpp: a 1-D solid with strength (or with
// pressure-dependent strength), Tillotson.
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/flyer.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of flyer.cpp recompiles flyer.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct FlyerScene : Scene<1, Tillotson> {
    static constexpr bool strength = true;
};
struct FlyerFrictionScene : FlyerScene {
    static constexpr bool friction = true;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::FlyerScene, shatter::FlyerFrictionScene>;
