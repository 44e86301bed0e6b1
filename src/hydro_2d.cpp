// hydro_2d.cpp -- the pair loops of hydro.hpp, every kernel's, compiled for 2-D runs into the
// library (the engine, engine_2d.cpp, calls them through hydro_rates_with_kernel).
#include "hydro.hpp"

namespace shatter {

template HydroRates<2> hydro_rates_with_kernel<2>(const std::string&);

}  // namespace shatter
