// elastic.scenes.hpp -- the scene of the 2-D elastic solids (plate, rings): strength, a
// linear (Murnaghan n = 1) EOS.
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/elastic.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of plate.cpp recompiles plate.cpp alone (gas.scenes.hpp says more). The plate
// and the rings share this one.
#pragma once

#include "eos.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct ElasticScene : Scene<2, Murnaghan> {
    static constexpr bool strength = true;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::ElasticScene>;
