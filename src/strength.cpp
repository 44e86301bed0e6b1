// strength.cpp -- the parameters of strength.hpp: their registration and reading (the module owns them).
#include "strength.hpp"

#include "parameters.hpp"

namespace shatter {

void add_artificial_stress_parameters(Parameters& par, double epsilon) {
    par.add_real("stress_eps", epsilon, "1", "artificial stress epsilon (strength.hpp eq. S7), 0 = off",
                 between(0.0, 2.0));
    par.add_real("stress_n", 4.0, "1", "artificial stress exponent n (strength.hpp eq. S8)", between(1.0, 16.0));
    par.add_choice("stress_form", "central", {"central", "gray"},
                   "artificial stress: its part along r_ij (strength.hpp eq. S10) or as Gray et al. (eq. S8)");
}

ArtificialStress read_artificial_stress(const Parameters& par, double particle_spacing) {
    return {par.real("stress_eps"), par.real("stress_n"), particle_spacing,
            par.text("stress_form") == "central"};
}

}  // namespace shatter
