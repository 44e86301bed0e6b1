// engine_2d.cpp -- the engine (engine.hpp) compiled for 2-D runs, into the library that every
// problem and the tests link; the three dimensions' files build side by side.
#include "run/engine.hpp"

namespace shatter {

template RunStats evolve<2>(Particles<2>&, const Box<2>&, const Materials&, const RunOptions&, const Parameters&,
                         const StepObserver<2>&);
template RunStats run<2>(Particles<2>&, const Box<2>&, const Materials&, const RunOptions&, const Parameters&,
                      const StepObserver<2>&);

}  // namespace shatter
