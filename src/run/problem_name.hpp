// problem_name.hpp -- a problem's name: the name of its file.
//
// The Makefile compiles problems/NAME.cpp with -DPROBLEM_NAME='"NAME"', so the name in a
// problem's messages ("sod: error: ..."), its help, its result line (problem=sod) and its
// default output directory (output/sod) is that of the file. A copy, problems/lax.cpp,
// is "lax" everywhere without an edit (README: make your own problem).
#pragma once

#include <string>

#ifndef PROBLEM_NAME
#error "a problem is compiled with -DPROBLEM_NAME='\"NAME\"', the name of its file (the Makefile's problem objects)"
#endif

namespace shatter {

inline constexpr const char* problem_name = PROBLEM_NAME;

// The default output directory of the problem: output/NAME.
inline std::string problem_output_dir() { return std::string("output/") + problem_name; }

}  // namespace shatter
