// porosity.cpp -- the parameters of porosity.hpp: their registration and reading (the module owns them).
#include "physics/porosity.hpp"

#include "core/parameters.hpp"

namespace shatter {

void add_crush_curve_parameters(Parameters& par, const PorosityParameters& d) {
    par.add_choice("crush_curve", d.form == CrushForm::steep ? "steep" : "quadratic", {"quadratic", "steep"},
                   "crush curve f(P) of porosity.hpp eq. P3: quadratic (Jutzi et al. 2008) or steep (2009)");
    par.add_real("P_e", d.P_e, "Pa", "elastic limit of the crush curve", between(0.0, 1e12));
    par.add_real("P_s", d.P_s, "Pa", "pressure of full compaction", between(1.0, 1e13));
    par.add_real("c_s", d.c_solid, "m/s", "sound speed of the matrix (porosity.hpp eq. P2)", between(1.0, 1e5));
    par.add_real("c_e", d.c_elastic, "m/s", "elastic wave speed of the uncrushed porous solid", between(1.0, 1e5));
    par.add_real("P_t", d.P_t, "Pa", "steep curve: transition pressure", between(0.0, 1e13));
    par.add_real("alpha_E", d.alpha_E, "1", "steep curve: shape distention a_E", between(1.0, 100.0));
    par.add_real("alpha_t", d.alpha_t, "1", "steep curve: distention at P_t", between(1.0, 100.0));
    par.add_real("n1", d.n1, "1", "steep curve: exponent below P_t", between(1.0, 50.0));
    par.add_real("n2", d.n2, "1", "steep curve: exponent of the last branch", between(1.0, 50.0));
    par.add_real("alpha_step", 0.01, "1", "time-step limit: the largest change of alpha in one step",
                 between(1e-5, 1.0));
}

void add_compaction_damage_parameter(Parameters& par) {
    par.add_choice("compaction_damage", "on", {"on", "off"},
                   "damage from crushing the pores, D = min(1, D_t + D_c) (porosity.hpp eq. P8; JBM08, miluphcuda)");
}

bool read_compaction_damage(const Parameters& par) { return par.text("compaction_damage") == "on"; }

PorosityParameters read_crush_curve(const Parameters& par, double alpha_0, double rho_solid) {
    PorosityParameters q;
    q.form = par.text("crush_curve") == "steep" ? CrushForm::steep : CrushForm::quadratic;
    q.alpha_0 = alpha_0;
    q.rho_solid = rho_solid;
    q.P_e = par.real("P_e"), q.P_s = par.real("P_s");
    q.c_solid = par.real("c_s"), q.c_elastic = par.real("c_e");
    q.P_t = par.real("P_t"), q.alpha_E = par.real("alpha_E"), q.alpha_t = par.real("alpha_t");
    q.n1 = par.real("n1"), q.n2 = par.real("n2");
    return q;
}

}  // namespace shatter
