// scenes.cpp -- the engine compiled for one problem's scenes, or for half of them.
//
// The Makefile compiles this file once per scenes header, problems/NAME.scenes.hpp, named by
// SCENES (-DSCENES='"NAME.scenes.hpp"'), into build/obj/engines/NAME.o (ENGINE_PART 0 of
// ENGINE_PARTS 1: every scene); a header in its SPLIT_ENGINES twice, into NAME.0.o and NAME.1.o
// (part 0 and 1 of 2: the scenes at the even places of the list, and at the odd ones;
// engine.hpp CompiledEngine), so that the two halves build side by side. Every problem that
// includes the header links its engine. The header lists its scenes as
//     using Scenes = shatter::SceneList<A, B>;
#include "engine.hpp"
#include SCENES

template struct shatter::CompiledEngine<Scenes, ENGINE_PART, ENGINE_PARTS>;
