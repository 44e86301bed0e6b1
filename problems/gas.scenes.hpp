// gas.scenes.hpp -- the scene of the gas problems (sod, sedov, noh): hydrodynamics only, an
// ideal gas, in 1, 2 and 3 dimensions.
//
// A scenes header holds a problem's scenes, so that the engine is compiled for them once
// (build/obj/engines/gas.o, from src/engine/scenes.cpp) and not in each problem file: an
// edit of sod.cpp recompiles sod.cpp alone. The three gas problems share this one.
#pragma once

#include "eos.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

template <int D>
using GasScene = Scene<D, IdealGas>;

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::GasScene<1>, shatter::GasScene<2>, shatter::GasScene<3>>;
