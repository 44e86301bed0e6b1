// porosity.hpp -- P-alpha porosity: pores below the resolution, crushed by pressure
// (Herrmann 1969; Carroll & Holt 1972; SPH: Jutzi, Benz & Michel 2008, "JBM08").
//
// The distention alpha = rho_s / rho >= 1 relates the bulk density rho of the porous
// material to the density rho_s of its solid matrix (porosity 1 - 1/alpha). The matrix
// obeys its material's EOS P_s(rho_s, u) (Tillotson, Murnaghan); the bulk pressure is
//   P = P_s(alpha rho, u) / alpha                                                  (P1)
// (u per unit mass is the same in bulk and matrix: the pores carry no mass).
// The crush curve alpha(P) says how far a pressure P has crushed the pores:
//   elastic    P < P_e: the pores deform reversibly, with the elastic slope
//              dalpha/dP = alpha^2 / (rho_s0 c_s^2) (1 - 1/H(alpha)^2),
//              H(alpha) = 1 + (alpha - 1)(c_e - c_s) / (c_s (alpha_0 - 1))          (P2)
//              which makes the bulk wave speed H c_s: c_e at alpha_0, c_s at alpha = 1
//              (lecture note 08 sec. 8.3). alpha_e, the distention at P_e, follows from
//              integrating (P2) from (0, alpha_0) (GSL ODE, once at set-up, tabulated
//              at 65 pressures and read through a GSL cubic spline).
//   plastic    P_e <= P < P_s: alpha = 1 + (alpha_e - 1) f(P),  f(P_e) = 1, f(P_s) = 0  (P3)
//              quadratic (JBM08):  f = ((P_s - P) / (P_s - P_e))^2
//              steep (Jutzi et al. 2009, pumice; miluphcuda crushcurve_style 1):
//                f = [(a_E - a_t) ((P_t - P)/(P_t - P_e))^n1 (P < P_t only)
//                     + (a_t - 1) ((P_s - P)/(P_s - P_e))^n2] / (a_E - 1)
//                with a_E, a_t, P_t, n1, n2 the fit's shape parameters
//   solid      P >= P_s: alpha = 1.
// Evolution (JBM08; derived in lecture note 08 sec. 8.3): with alpha = alpha(P) while
// the pores are being crushed, dP/dt from (P1) and dalpha/dt = (dalpha/dP) dP/dt give
//   dalpha/dt = dalpha/dP (alpha dP_s/drho_s drho/dt + dP_s/du du/dt)
//               / (alpha + dalpha/dP (P - rho dP_s/drho_s))                         (P4)
//   with the partial derivatives of the matrix EOS at (rho_s, u). Which slope: the
//   curve's, (P2) below P_e and (P3) above, where the state is on the curve
//   (alpha >= alpha(P)); none inside it (a state crushed at a higher pressure before,
//   now at a lower one: it keeps its pores, so alpha is the curve's value at the largest
//   pressure reached, and pressure cycles do not ratchet it down). Pores never re-open:
//   dalpha/dt <= 0, and 1 <= alpha <= alpha_0 after every integrator stage.
// Sound speed (the peers' interpolation):  c = H(alpha) c_matrix(rho_s, u)              (P5)
//   which is c_e for the uncrushed solid and the matrix speed when fully compacted: the
//   Courant step then uses at least the elastic speed.
// Deviatoric stress of a porous solid (strength scenes): S = S_s / alpha, the matrix
//   deviator shared over the bulk (JBM08 sec. 3.3). With Hooke's law for S_s,
//   dS/dt = 2 (G/alpha) (eps_dot - tr eps_dot/3 I) + Jaumann terms - (dalpha/dt / alpha) S (P6)
//   so the bulk shear modulus is G/alpha; the yield strength takes the bulk pressure P
//   (Jutzi 2015 sec. 2.3.2); its cohesion is the matrix's, not divided by alpha
//   (miluphcuda's plasticity.cu; JBM08 share the stress, not the strength).
// Damage from compaction (JBM08; miluphcuda's internal_forces.cu and damage.cu; option
//   compaction_damage, on by default in scenes with damage): crushing the pores breaks the
//   matrix's bonds, so a particle's damage counts the pores it has lost,
//   D_c^(1/3) = s(alpha) - s(alpha_start)                                            (P8)
//   s(alpha) = [(f + delta)^(1/3) - delta^(1/3)] / [(1 + delta)^(1/3) - delta^(1/3)],
//   f = (alpha_0 - alpha) / (alpha_0 - 1),  delta = 0.01,
//   from 0 at alpha_0 to 1 at alpha = 1 (for delta -> 0, D_c = f: a fully compacted solid is
//   fully damaged); delta keeps ds/dalpha finite at alpha_0. alpha_start is the particle's
//   distention at t = 0: a core that starts crushed by its own weight starts intact, as in
//   miluphcuda, which integrates dD_c^(1/3)/dt = (ds/dalpha) dalpha/dt from 0. (P8) is that
//   integral, exact, the return (P7) included. The particle's damage is then
//   D = min(1, D_t + D_c), D_t the tensile damage of damage.hpp; D_t grows from the tensile
//   local strain as before (damage.hpp W2 takes D_t, as miluphcuda's does).
// Return to the curve (after every integrator stage): where a step has left alpha above the
//   curve at its own pressure, alpha' = alpha(P(alpha')) with rho and u fixed              (P7)
//   (u fixed: total energy is untouched; the pressure is that of the crushed state).
// Time step: dt <= delta_alpha / |dalpha/dt| ("rate:alpha"), a change of at most
//   delta_alpha per step (default 0.01, the peers' value).
// Parameters: alpha_0 [1], P_e, P_s [Pa], c_s (matrix) and c_e (elastic, uncrushed) [m/s],
// the matrix reference density rho_s0 [kg/m^3]; steep: P_t [Pa], a_E, a_t, n1, n2 [1];
// compaction damage on/off (delta = 0.01 [1], miluphcuda's).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "core/errors.hpp"
#include "physics/material.hpp"
#include "physics/module.hpp"
#include "eos/porous_eos.hpp"

namespace shatter {

// s(alpha) of (P8): the cube root of the compaction damage of a solid crushed from alpha_0
// to alpha (alpha_0 > 1).
inline double compaction_damage_cbrt(double alpha, double alpha_0) {
    constexpr double delta = 0.01;
    const double f = std::clamp((alpha_0 - alpha) / (alpha_0 - 1.0), 0.0, 1.0);
    return (std::cbrt(f + delta) - std::cbrt(delta)) / (std::cbrt(1.0 + delta) - std::cbrt(delta));
}

// (P8): D = min(1, D_t + D_c) for every porous particle, after each integrator stage (once
// alpha is on its curve, P7), D_t = (D^(1/3))^3 of damage.hpp. Only where the option has
// sized alpha_start (p.distention_start).
template <class Particles, class EosOf>
void add_compaction_damage(Particles& p, EosOf&& eos_of) {
    if (p.distention_start.empty()) return;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto& eos = eos_of(i);
        if (!eos.porous()) continue;
        const double alpha_0 = eos.crush().parameters().alpha_0;
        const double s = std::max(0.0, compaction_damage_cbrt(p.distention[i], alpha_0) -
                                           compaction_damage_cbrt(p.distention_start[i], alpha_0));
        const double t = p.damage_cbrt[i];
        p.damage[i] = std::min(1.0, t * t * t + s * s * s);
    }
}

// (P7) for every particle (eos_of(i) as below), after each integrator stage.
template <class Particles, class EosOf>
void return_to_crush_curves(Particles& p, EosOf&& eos_of) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.distention[i] = eos_of(i).crushed_distention(p.rho[i], p.u[i], p.distention[i]);
    }
}

// (P4) for every particle, after the other rates are complete (it needs drho/dt and du/dt),
// and the last term of (P6) in strength scenes. eos_of(i) is particle i's Porous EOS.
template <class Particles, class EosOf>
void distention_rates(Particles& p, EosOf&& eos_of, const std::vector<char>* active = nullptr) {
    const bool solid = !p.S.empty();
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (active && !(*active)[i]) continue;  // individual time steps: its step's rates stay
        const double alpha = p.distention[i];
        const double rate = eos_of(i).distention_rate(p.rho[i], p.u[i], alpha, p.P[i], p.drho_dt[i], p.du_dt[i]);
        p.ddistention_dt[i] = rate;
        if (solid && rate != 0.0) p.dS_dt[i] -= (rate / alpha) * p.S[i];
    }
}

// Refuses a porous particle whose state lies beyond its crush curve (more distended than
// the curve allows at its pressure), or beyond alpha_0.
template <class Particles, class EosOf>
void check_distention(const Particles& p, EosOf&& eos_of) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Porous& e = eos_of(i);
        double P, cs;
        e.evaluate(p.rho[i], p.u[i], p.distention[i], P, cs);
        const double allowed = e.porous() ? e.crush().distention(P) : 1.0;
        if (p.distention[i] <= allowed * (1.0 + 1e-12)) continue;
        throw InputError("particle " + show(p.id[i]) + " starts with distention alpha = " + show(p.distention[i]) +
                         " at P = " + show(P) + " Pa, beyond its crush curve (alpha <= " + show(allowed) +
                         "): a porous solid starts at rho = rho_s0 / alpha_0 and P <= 0, or on the curve");
    }
}

// The module (module.hpp), in porosity scenes: the check of the initial distention, the
// distention that compaction damage counts from (P8), the rate (P4), and after each stage
// the return to the crush curve (P7, before the yield step, which takes P) and the damage
// from compaction (P8).
struct PorosityModule : Module {
    template <class Particles, class Options>
    static void check(const Particles& p, const Materials& materials, const Options&) {
        if (p.scene.porosity) check_distention(p, eos_of(p, materials));
    }
    template <class Particles>
    static void start(Particles& p) {
        if (p.scene.porosity && !p.distention_start.empty()) p.distention_start = p.distention;
    }
    template <class Particles, class Options>
    static void rates(Particles& p, const Materials& materials, const Options&, const std::vector<char>* active) {
        if (p.scene.porosity) distention_rates(p, eos_of(p, materials), active);
    }
    template <class Particles>
    static void close_stage(Particles& p, const Materials* materials) {
        if (!p.scene.porosity) return;
        if (!materials) throw std::invalid_argument("the porosity module's stage closure needs the materials");
        return_to_crush_curves(p, eos_of(p, *materials));
        if (p.scene.damage) add_compaction_damage(p, eos_of(p, *materials));
    }

private:
    template <class Particles>
    static auto eos_of(const Particles& p, const Materials& materials) {
        return [&p, &materials](std::size_t i) -> const Porous& { return particle_eos(p, materials, i); };
    }
};

}  // namespace shatter
