// compaction.scenes.hpp -- the scenes of problems/compaction.cpp: a 1-D porous fluid,
// P-alpha over Tillotson (pores=off: the matrix alone).
//
// A problem's scenes live in a header of their own so that the engine is compiled for them
// once (build/obj/engines/compaction.o, from src/engine/scenes.cpp), not with the problem file:
// an edit of compaction.cpp recompiles compaction.cpp alone (gas.scenes.hpp says more).
#pragma once

#include "eos.hpp"
#include "porosity.hpp"
#include "scene.hpp"
#include "simulation.hpp"

namespace shatter {

struct CompactionScene : Scene<1, Porous<Tillotson>> {
    static constexpr bool porosity = true;
};
using MatrixScene = Scene<1, Tillotson>;

}  // namespace shatter

// the scenes the engine is compiled for
using Scenes = shatter::SceneList<shatter::CompactionScene, shatter::MatrixScene>;
