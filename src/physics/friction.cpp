// friction.cpp -- the parameter of friction.hpp that every friction problem takes: the
// strength of intact rock in tension (eq. F1).
#include "physics/friction.hpp"

#include "core/parameters.hpp"

namespace shatter {

void add_intact_tension_parameter(Parameters& par) {
    par.add_choice("intact_tension", "constant", {"constant", "cone"},
                   "intact rock in tension (friction.hpp F1): constant Y_i = Y0 (miluphcuda, the code lineage of Jutzi 2015), "
                   "or the cone max(0, Y0 + mu_i P)");
}

IntactTension read_intact_tension(const Parameters& par) {
    return par.text("intact_tension") == "cone" ? IntactTension::cone : IntactTension::constant;
}

}  // namespace shatter
