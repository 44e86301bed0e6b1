// scenes.cpp -- the engine compiled for one problem's scenes, or for half of them.
//
// The Makefile compiles this file twice per scenes header, problems/NAME.scenes.hpp, named by
// SCENES (-DSCENES='"NAME.scenes.hpp"'), with ENGINE_PART 0 and 1 into build/obj/engines/NAME.0.o
// and NAME.1.o: the scenes at the even places of the list, and at the odd ones (engine.hpp
// CompiledEngine), so that the two halves build side by side on two cores. Every problem that
// includes the header links both. The header lists its scenes as
//     using Scenes = shatter::SceneList<A, B>;
#include "engine.hpp"
#include SCENES

template struct shatter::CompiledEngine<Scenes, ENGINE_PART, 2>;
