// collapse.scenes.hpp -- the scenes of problems/collapse.cpp: 3-D gas with self-gravity, by
// direct summation or a tree.
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/collapse.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of collapse.cpp recompiles collapse.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct TreeScene : Scene<3, IdealGas> {
    static constexpr GravityModel gravity = GravityModel::tree;
};
struct DirectScene : Scene<3, IdealGas> {
    static constexpr GravityModel gravity = GravityModel::direct;
};

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::TreeScene, shatter::DirectScene>;
