// hydro_3d.cpp -- the pair loops of hydro.hpp, every kernel's, compiled for 3-D runs into the
// library (the engine, engine_3d.cpp, calls them through hydro_rates_with_kernel).
#include "sph/hydro.hpp"

namespace shatter {

SHATTER_HYDRO_RATES(3, CubicSpline);
SHATTER_HYDRO_RATES(3, WendlandC2);
SHATTER_HYDRO_RATES(3, WendlandC4);
template HydroRates<3> hydro_rates_with_kernel<3>(const std::string&);

}  // namespace shatter
