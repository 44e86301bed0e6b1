// engine_1d.cpp -- the engine (engine.hpp) compiled for 1-D runs, into the library that every
// problem and the tests link; the three dimensions' files build side by side.
#include "run/engine.hpp"

namespace shatter {

template RunStats evolve<1>(Particles<1>&, const Box<1>&, const Materials&, const RunOptions&, const Parameters&,
                         const StepObserver<1>&);
template RunStats run<1>(Particles<1>&, const Box<1>&, const Materials&, const RunOptions&, const Parameters&,
                      const StepObserver<1>&);

}  // namespace shatter
