// damage.cpp -- the parameters of damage.hpp: their registration and reading (the module owns them).
#include "damage.hpp"

#include "parameters.hpp"

namespace shatter {

void add_damage_parameters(Parameters& par, double k, double m) {
    par.add_real("weibull_k", k, "m^-3", "Weibull flaw density k of n(eps) = k eps^m (damage.hpp eq. W1)",
                 between(1e-10, 1e100));
    par.add_real("weibull_m", m, "1", "Weibull exponent m", between(1.0, 50.0));
    par.add_real("crack_speed", 0.4, "c_l", "crack growth speed c_g / c_l (damage.hpp eq. W4)", between(0.01, 1.0));
    par.add_choice("growth_law", "count", growth_law_names(),
                   "d D^(1/3)/dt = n c_g / R_s with n active flaws (count), c_g / R_s once one is (single), "
                   "n^(1/3) c_g / R_s (cube_root, OpenSPH's), or D = the crack volume (4 pi/3) sum a_j^3 / V_p, "
                   "a_j growing at c_g (volume)");
    par.add_choice("strain_modulus", "matrix", {"matrix", "state"},
                   "Young modulus E of the local strain (damage.hpp eq. W2): the matrix's constant E (miluphcuda, "
                   "the seed's) or E = 9KG/(3K+G) of the particle's current state (eq. W3)");
    par.add_int("flaw_seed", 1, "-", "seed of the GSL mt19937 that deals the flaws", between(0, 4294967295.0));
}

DamageParameters read_damage_parameters(const Parameters& par) {
    DamageParameters d{par.real("weibull_k"), par.real("weibull_m"), par.real("crack_speed"),
                       growth_law(par.text("growth_law"))};
    d.matrix_modulus = par.text("strain_modulus") == "matrix";
    return d;
}

}  // namespace shatter
