// engine_3d.cpp -- the engine (engine.hpp) compiled for 3-D runs, into the library that every
// problem and the tests link; the three dimensions' files build side by side.
#include "run/engine.hpp"

namespace shatter {

template RunStats evolve<3>(Particles<3>&, const Box<3>&, const Materials&, const RunOptions&, const Parameters&,
                         const StepObserver<3>&);
template RunStats run<3>(Particles<3>&, const Box<3>&, const Materials&, const RunOptions&, const Parameters&,
                      const StepObserver<3>&);

}  // namespace shatter
