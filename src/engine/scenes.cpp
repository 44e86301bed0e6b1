// scenes.cpp -- the engine compiled for one problem's scenes.
//
// The Makefile compiles this file once per scenes header, problems/NAME.scenes.hpp, named
// by SCENES (-DSCENES='"NAME.scenes.hpp"'), into build/obj/engines/NAME.o; every problem
// that includes that header links the object. The header lists its scenes as
//     using Scenes = shatter::SceneList<A, B>;
#include "engine.hpp"
#include SCENES

template struct shatter::CompiledEngine<Scenes>;
