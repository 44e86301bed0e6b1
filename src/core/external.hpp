// external.hpp -- the library headers (Eigen, the C++ standard library, GSL) that nearly every
// object of shatter includes, precompiled once by the Makefile (build/pch/external.hpp.gch)
// and given to every compile with -include: parsing them is about 3 s of each of ~45
// compiles. Nothing here is needed for correctness: every file still includes what it uses,
// and a compile without this header builds the same code. Add a header here only if most
// files include it. (No #pragma once: the compiler includes it once, first, with -include.)

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iterator>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <numbers>
#include <numeric>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_roots.h>
