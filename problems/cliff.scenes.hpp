// cliff.scenes.hpp -- the scenes of problems/cliff.cpp: 2-D (or 3-D slab) damaged solid with
// friction, under gravity.
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/cliff.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of cliff.cpp recompiles cliff.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

template <int D>
struct CliffScene : Scene<D, Murnaghan> {
    static constexpr bool strength = true;
    static constexpr bool friction = true;
    static constexpr bool external_gravity = true;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::CliffScene<2>, shatter::CliffScene<3>>;
