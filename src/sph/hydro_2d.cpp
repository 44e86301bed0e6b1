// hydro_2d.cpp -- the pair loops of hydro.hpp, every kernel's, compiled for 2-D runs into the
// library (the engine, engine_2d.cpp, calls them through hydro_rates_with_kernel).
#include "sph/hydro.hpp"

namespace shatter {

SHATTER_HYDRO_RATES(2, CubicSpline);
SHATTER_HYDRO_RATES(2, WendlandC2);
SHATTER_HYDRO_RATES(2, WendlandC4);
template HydroRates<2> hydro_rates_with_kernel<2>(const std::string&);

}  // namespace shatter
