// hydro_1d.cpp -- the pair loops of hydro.hpp, every kernel's, compiled for 1-D runs into the
// library (the engine, engine_1d.cpp, calls them through hydro_rates_with_kernel).
#include "sph/hydro.hpp"

namespace shatter {

SHATTER_HYDRO_RATES(1, CubicSpline);
SHATTER_HYDRO_RATES(1, WendlandC2);
SHATTER_HYDRO_RATES(1, WendlandC4);
template HydroRates<1> hydro_rates_with_kernel<1>(const std::string&);

}  // namespace shatter
