// particles.cpp -- the particle container (particles.hpp) compiled for 1, 2 and 3 dimensions,
// once, into the library: its members that walk every field are not recompiled in every
// file that holds particles.
#include "core/particles.hpp"

namespace shatter {

template struct Particles<1>;
template struct Particles<2>;
template struct Particles<3>;

}  // namespace shatter
