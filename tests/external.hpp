// tests/external.hpp -- what every test file includes from outside the project besides the
// library's own list (src/core/external.hpp): GoogleTest. The Makefile precompiles the two together
// once per build directory (build/pch/tests.hpp.gch) and gives them to every test compile
// with -include: about 0.5 s and 70 MB less per test file. (No #pragma once: the compiler
// includes it once, first, with -include.)
#include <gtest/gtest.h>
