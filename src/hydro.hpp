// hydro.hpp -- the SPH rates of change: continuity, momentum and energy equations
// with Monaghan artificial viscosity (Benz & Asphaug 1994 sec. 2; Monaghan 1992).
//
// Kernel between i and j at the mean smoothing length hbar = (h_i + h_j)/2, so that
// grad_i W_ij = -grad_j W_ji exactly and every pair term below acts equally and
// oppositely: momentum and total energy are conserved to round-off by the pair sums.
//   continuity   drho_i/dt = sum_j m_j (v_i - v_j) . grad_i W_ij                  (H1)
//   momentum     dv_i/dt   = -sum_j m_j (P_i/rho_i^2 + P_j/rho_j^2 + Pi_ij) grad_i W_ij  (H2)
//   energy       du_i/dt   =  sum_j m_j (P_i/rho_i^2 + Pi_ij/2) (v_i - v_j) . grad_i W_ij  (H3)
//   viscosity    Pi_ij of (H4), its Balsara factor (H5), the conductivity (H7) and the
//                switch's dalpha/dt (H13): viscosity.hpp
//   gradient     grad_i W_ij, normalised (H6) or corrected (H12): gradients.hpp
//   smoothing    dh_i/dt = -(h_i / (D rho_i)) drho_i/dt   (h ~ rho^(-1/D))           (H8)
// Self-gravity scenes with kernel softening: the softening's h-terms (softening.hpp G7),
//   dv_i/dt += -sum_j m_j (gamma_i + gamma_j) grad_i W_ij, added in the same pair loop
//   (the gradients of H1, so that they return to the kinetic energy exactly what the
//   change of h with rho takes from W).
// Strength scenes (scene.strength, strength.hpp) use the full stress sigma = -P I + S:
//   momentum   dv_i/dt += sum_j m_j (S_i/rho_i^2 + S_j/rho_j^2) . grad_i W_ij          (H9)
//   gradient   (grad v)_i = -(1/rho_i) sum_j m_j (v_i - v_j) (x) grad_i W_ij            (H10)
//   stress     dS_i/dt from (grad v)_i (strength.hpp eq. S3)
//   energy     du_i/dt += S_i : (grad v)_i / rho_i                                       (H11)
//   artificial stress (optional; strength.hpp eqs. S7-S9) in the same loop
// (H10) uses m_j/rho_i (the continuity form), which makes (H9) and (H11) conserve total
// energy exactly, as (H2) and (H3) do.
// Friction and damage scenes: the pressure of a damaged particle in tension is (1 - D) P
// (friction.hpp); particle_pressure() is the one place any module takes P from. Porosity
// scenes: P = P_s(alpha rho, u)/alpha and the shear modulus G/alpha (porosity.hpp). The shear
// rate is stored for mu(I).
// Stages of compute_hydro_rates (one function each): particle_terms, gradient_corrections
// (H12), update_balsara (H5), accumulate_pair_rates (the pair loop: pair_geometry, then
// pressure_viscosity_terms for H1-H3, artificial_viscosity for H4, stress_force for H9,
// artificial_stress_terms, conductivity_flux for H7), finish_rates (H6, H8, H13), solid_rates
// (H10, H11, strength.hpp S3).
// Reads: x, v, m, rho, u, h, grad_norm, balsara, alpha_visc, S, damage (+ EOS).
// Writes: P, cs, c_signal, mu_max, drho_dt, dv_dt, du_dt, dh_dt, grad_norm, balsara,
// dalpha_visc_dt, dS_dt, shear_rate.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "friction.hpp"
#include "gradients.hpp"
#include "kernels.hpp"
#include "material.hpp"
#include "neighbours.hpp"
#include "particles.hpp"
#include "strength.hpp"
#include "viscosity.hpp"

namespace shatter {

struct HydroOptions {
    ViscosityOptions viscosity;
    GradientForm gradient = GradientForm::normalised;
};

// --- per-particle terms ------------------------------------------------------------

// The pressure a particle carries: its (material's) EOS, then (friction and damage scenes) the damaged
// tension rule of friction.hpp, (1 - D) P for P < 0 (damage.hpp eq. W6). The one place every
// module takes P from.
// Porosity scenes: the P-alpha pressure of the particle's distention (porosity.hpp eq. P1).
template <int D>
void particle_pressure(const Particles<D>& p, const Materials& materials, std::size_t i, double& P, double& cs) {
    const Porous& e = particle_eos(p, materials, i);
    if (p.scene.porosity) e.evaluate(p.rho[i], p.u[i], p.distention[i], P, cs);
    else e.evaluate(p.rho[i], p.u[i], P, cs);
    if (p.scene.damaged_pressure()) P = damaged_pressure(P, p.damage[i]);
}

// --- the pair terms of (H1)-(H3), (H7), (H9), (H10) and the artificial stress --------------------

// The gradients a pair uses: i's side L_i grad, j's side L_j grad (H12), and the plain one
// (the viscosity's). Without the correction all three are the plain gradient.
template <int D>
struct PairGradients {
    Vec<D> i, j, plain;
};

// What one pair adds to each side's rates (j's by symmetry, with the opposite sign where
// the term is antisymmetric).
template <int D>
struct PairRates {
    double drho_i = 0.0, drho_j = 0.0, du_i = 0.0, du_j = 0.0;
    Vec<D> force = Vec<D>::Zero();  // dv_i/dt += m_j force, dv_j/dt -= m_i force
};

// (H1)-(H3) with the viscosity Pi: continuity, pressure and viscous force, PdV and viscous
// heat (shared equally by the pair). Corrected: each side's pressure term with its own
// gradient; the viscosity with the plain one (equal to the others when not corrected, and
// then factored, which is faster and the form of the equations).
template <bool Corrected, int D>
void pressure_viscosity_terms(const Vec<D>& dv, double pr2_i, double pr2_j, double Pi,
                              const PairGradients<D>& g, PairRates<D>& out) {
    if constexpr (!Corrected) {
        const double v_dot_grad = dv.dot(g.plain);
        out.drho_i = v_dot_grad;                                          // (H1), per m_j
        out.drho_j = v_dot_grad;
        out.force = -(pr2_i + pr2_j + Pi) * g.plain;                      // (H2)
        out.du_i = (pr2_i + 0.5 * Pi) * v_dot_grad;                       // (H3)
        out.du_j = (pr2_j + 0.5 * Pi) * v_dot_grad;
    } else {
        out.drho_i = dv.dot(g.i);
        out.drho_j = dv.dot(g.j);
        out.force = -(pr2_i * g.i + pr2_j * g.j + Pi * g.plain);
        const double viscous_heat = 0.5 * Pi * dv.dot(g.plain);
        out.du_i = pr2_i * out.drho_i + viscous_heat;
        out.du_j = pr2_j * out.drho_j + viscous_heat;
    }
}

// (H9): the deviatoric stress force of the pair (per m_j on i).
template <int D>
Vec<D> stress_force(const Mat<D>& S_over_rho2_i, const Mat<D>& S_over_rho2_j, const PairGradients<D>& g) {
    return S_over_rho2_i * g.i + S_over_rho2_j * g.j;
}

// strength.hpp (S8)-(S10): the artificial stress force of the pair (per m_j on i) and its
// heat (per m_j on i, per m_i on j), so that total energy stays conserved.
template <int D>
void artificial_stress_terms(const ArtificialStress& as, double fn, const Mat<D>& R_i, const Mat<D>& R_j,
                             const PairGeometry<D>& geo, const Vec<D>& dv, const PairGradients<D>& g,
                             Vec<D>& force, double& heat_i, double& heat_j) {
    if (as.central) {  // strength.hpp (S10): along r_ij only, the work shared equally
        const Vec<D> e = geo.inv_r * geo.dx;
        force = (fn * (e.dot(R_i * e) + e.dot(R_j * e))) * g.plain;
        heat_i = heat_j = -0.5 * dv.dot(force);
    } else {  // strength.hpp (S8), (S9)
        const Vec<D> R_i_grad = fn * (R_i * g.i), R_j_grad = fn * (R_j * g.j);
        force = R_i_grad + R_j_grad;
        heat_i = -dv.dot(R_i_grad);
        heat_j = -dv.dot(R_j_grad);
    }
}

// --- the stages of one rate evaluation ------------------------------------------------

// What the pair loop reads of each particle, gathered before it.
template <int D>
struct ParticleTerms {
    std::vector<double> pressure_over_rho2, volume, norm_sum;
    const double* gravity_h = nullptr;  // self-gravity scenes: gamma of softening.hpp (G7), or none
    std::vector<Mat<D>> S_over_rho2, grad_v_sum, R, L;  // strength scenes only
};

// Stage 1: P, cs and the signal speeds of every particle; P/rho^2, V = m/rho, S/rho^2 and
// the artificial stress R (strength.hpp eq. S7); the rates set to zero.
template <int D>
void particle_terms(Particles<D>& p, const Materials& materials, const HydroOptions& opt,
                    const StrengthParameters& strength, ParticleTerms<D>& w) {
    const std::size_t n = p.size();
    w.pressure_over_rho2.resize(n);
    w.volume.resize(n);
    w.norm_sum.assign(opt.gradient == GradientForm::normalised ? n : 0, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        particle_pressure(p, materials, i, p.P[i], p.cs[i]);
        w.pressure_over_rho2[i] = p.P[i] / (p.rho[i] * p.rho[i]);
        w.volume[i] = p.m[i] / p.rho[i];
        p.drho_dt[i] = 0.0;
        p.du_dt[i] = 0.0;
        p.mu_max[i] = 0.0;
        p.dv_dt[i].setZero();
    }
    std::fill(p.c_neighbours.begin(), p.c_neighbours.end(), 0.0);
    if (p.scene.strength) {
        const ArtificialStress& as = strength.artificial_stress;
        w.S_over_rho2.resize(n);
        w.grad_v_sum.assign(n, Mat<D>::Zero());
        w.R.resize(as.on() ? n : 0);
        for (std::size_t i = 0; i < n; ++i) {
            const Mat<D> S_i = p.S[i].template topLeftCorner<D, D>();
            w.S_over_rho2[i] = S_i / (p.rho[i] * p.rho[i]);
            if (as.on()) {
                w.R[i] = artificial_stress<D>(Mat<D>(S_i - p.P[i] * Mat<D>::Identity()), p.rho[i], as.epsilon);
            }
            p.c_signal[i] = longitudinal_speed(p.cs[i], particle_shear_modulus(p, i, materials, strength), p.rho[i]);
        }
    }
}

// The viscosity's sound speed (H4, H13) of every particle: a solid's c_L or its bulk
// speed (ViscositySpeed), a gas's cs.
template <int D>
const std::vector<double>& viscosity_sound_speed(const Particles<D>& p, const ViscosityOptions& visc) {
    const bool longitudinal = p.scene.strength && visc.speed == ViscositySpeed::longitudinal;
    return longitudinal ? p.c_signal : p.cs;
}

// Particle i in stage 4: its data, read once for its run of pairs, and its sums; all of it
// stays in registers while the partners j are updated in memory.
template <int D>
struct OwnTerms {
    Vec<D> x, v;
    double h, c, rho, pr2, m, V, norm, balsara, alpha;
    Mat<D> S_over_rho2 = Mat<D>::Zero(), R = Mat<D>::Zero(), L = Mat<D>::Identity();
    double drho = 0.0, du = 0.0, mu_max = 0.0, norm_sum = 0.0;  // the sums
    Vec<D> dv = Vec<D>::Zero();
    Mat<D> grad_v = Mat<D>::Zero();
};

// Stage 4, every pair: the viscosity Pi (H4, H5; with the switch, H13, the pair's mean
// alpha), with the largest mu of each side and (individual time steps, `c_neighbours` not
// null) each side's fastest neighbouring wave.
template <int D>
inline double pair_viscosity(Particles<D>& p, const ViscosityOptions& visc, const double* c,
                             double* c_neighbours, const double* c_wave, int i, int j,
                             const PairGeometry<D>& geo, const Vec<D>& dv,
                             OwnTerms<D>& own) {
    double mu;
    const double alpha = visc.alpha_switch ? 0.5 * (own.alpha + p.alpha_visc[j]) : own.alpha;
    double Pi = artificial_viscosity(dv.dot(geo.dx), geo.r2, geo.hbar, 0.5 * (own.c + c[j]),
                                     0.5 * (own.rho + p.rho[j]), alpha, visc, mu);
    if (visc.balsara) Pi *= 0.5 * (own.balsara + p.balsara[j]);
    own.mu_max = std::max(own.mu_max, -mu);
    p.mu_max[j] = std::max(p.mu_max[j], -mu);
    if (c_neighbours) {
        c_neighbours[i] = std::max(c_neighbours[i], c_wave[j]);
        c_neighbours[j] = std::max(c_neighbours[j], c_wave[i]);
    }
    return Pi;
}

// Stage 4, every pair: continuity, pressure and viscous force, PdV and viscous heat
// (H1)-(H3), and (self-gravity with h-terms) the gravitational h-term (softening.hpp G7).
template <int D, bool Corrected>
inline void pressure_pair_terms(Particles<D>& p, const ParticleTerms<D>& w, int i, int j, double Pi,
                                const Vec<D>& dv, const PairGradients<D>& g,
                                OwnTerms<D>& own) {
    const double m_j = p.m[j];
    PairRates<D> pair;
    pressure_viscosity_terms<Corrected>(dv, own.pr2, w.pressure_over_rho2[j], Pi, g, pair);
    own.drho += m_j * pair.drho_i;
    p.drho_dt[j] += own.m * pair.drho_j;
    own.dv += m_j * pair.force;
    p.dv_dt[j] -= own.m * pair.force;
    own.du += m_j * pair.du_i;
    p.du_dt[j] += own.m * pair.du_j;
    if (w.gravity_h) {  // along the gradients of (H1)
        const Vec<D> f_h = -(w.gravity_h[i] * g.i + w.gravity_h[j] * g.j);
        own.dv += m_j * f_h;
        p.dv_dt[j] -= own.m * f_h;
    }
}

// Stage 4, a solid pair: the stress force (H9), the velocity gradient (H10) and the
// artificial stress (strength.hpp S8-S10) with its heat.
template <int D, class Kernel>
inline void solid_pair_terms(Particles<D>& p, ParticleTerms<D>& w, const ArtificialStress& as, int j,
                             const PairGeometry<D>& geo, const Vec<D>& dv,
                             const PairGradients<D>& g, OwnTerms<D>& own) {
    const double m_j = p.m[j];
    const Vec<D> f_S = stress_force<D>(own.S_over_rho2, w.S_over_rho2[j], g);  // (H9)
    own.dv += m_j * f_S;
    p.dv_dt[j] -= own.m * f_S;
    own.grad_v += m_j * (dv * g.i.transpose());  // (H10)
    w.grad_v_sum[j] += own.m * (dv * g.j.transpose());
    if (!as.on()) return;
    const double f = Kernel::W(geo.r, geo.hbar) / Kernel::W(as.spacing, geo.hbar);
    const double fn = as.n == 4.0 ? (f * f) * (f * f) : std::pow(f, as.n);
    Vec<D> f_R;
    double heat_i, heat_j;
    artificial_stress_terms<D>(as, fn, own.R, w.R[j], geo, dv, g, f_R, heat_i, heat_j);
    own.dv += m_j * f_R;
    p.dv_dt[j] -= own.m * f_R;
    own.du += m_j * heat_i;
    p.du_dt[j] += own.m * heat_j;
}

// Stage 4, particle i's data for its run of pairs.
template <int D, bool Solid, bool Corrected>
inline OwnTerms<D> own_terms(const Particles<D>& p, const ParticleTerms<D>& w,
                                      const HydroOptions& opt, const ArtificialStress& as, const double* c, int i) {
    OwnTerms<D> own;
    own.x = p.x[i], own.v = p.v[i];
    own.h = p.h[i], own.c = c[i], own.rho = p.rho[i], own.pr2 = w.pressure_over_rho2[i], own.m = p.m[i];
    own.V = w.volume[i];
    own.norm = opt.gradient == GradientForm::normalised ? p.grad_norm[i] : 1.0;
    own.balsara = opt.viscosity.balsara ? p.balsara[i] : 1.0;
    own.alpha = opt.viscosity.alpha_switch ? p.alpha_visc[i] : opt.viscosity.alpha;
    own.mu_max = p.mu_max[i];
    if constexpr (Corrected) own.L = w.L[i];
    if constexpr (Solid) {
        own.S_over_rho2 = w.S_over_rho2[i];
        if (as.on()) own.R = w.R[i];
    }
    return own;
}

// Stage 4: every pair's terms, in one pass. The search emits the pairs of one particle i
// together: its data and its sums stay in registers for that run of pairs (OwnTerms), and
// only the partners j are updated in memory.
template <int D, class Kernel, bool Solid, bool Corrected>
void accumulate_pair_rates(Particles<D>& p, const PairList& pairs, const Box<D>& box,
                           const HydroOptions& opt, const StrengthParameters& strength,
                           ParticleTerms<D>& w) {
    const ViscosityOptions& visc = opt.viscosity;
    const bool normalised = opt.gradient == GradientForm::normalised;
    const ArtificialStress& as = strength.artificial_stress;
    const double* c = viscosity_sound_speed(p, visc).data();
    const double *V = w.volume.data(), *norm = p.grad_norm.data();
    // individual time steps: the neighbours' fastest wave (a solid's c_L, a gas's cs)
    const double* c_wave = Solid ? p.c_signal.data() : p.cs.data();
    double* c_neighbours = p.c_neighbours.empty() ? nullptr : p.c_neighbours.data();
    const std::size_t n_pairs = pairs.size();
    for (std::size_t k = 0; k < n_pairs;) {
        const int i = pairs[k].i;
        OwnTerms<D> own = own_terms<D, Solid, Corrected>(p, w, opt, as, c, i);
        for (; k < n_pairs && pairs[k].i == i; ++k) {
            const int j = pairs[k].j;
            PairGeometry<D> geo = pair_geometry<Kernel, D>(own.x, p.x[j], own.h, p.h[j], box);
            if (!geo.valid()) continue;  // coincident particles exert no kernel force
            if (normalised) {  // (H6): use c from the last evaluation, gather the next
                own.norm_sum += V[j] * (-geo.r * geo.dW);
                w.norm_sum[j] += own.V * (-geo.r * geo.dW);
                geo.dW *= 0.5 * (own.norm + norm[j]);
            }
            PairGradients<D> g;
            g.plain = geo.gradient();  // grad_i W_ij
            g.i = g.j = g.plain;
            if constexpr (Corrected) g.i = own.L * g.plain, g.j = w.L[j] * g.plain;
            const Vec<D> dv = own.v - p.v[j];
            const double Pi = pair_viscosity(p, visc, c, c_neighbours, c_wave, i, j, geo, dv, own);
            pressure_pair_terms<D, Corrected>(p, w, i, j, Pi, dv, g, own);
            if constexpr (Solid) solid_pair_terms<D, Kernel>(p, w, as, j, geo, dv, g, own);
            if (visc.alpha_u > 0.0) {  // (H7)
                const double flux = conductivity_flux(visc.alpha_u, p.P[i], p.P[j], p.u[i], p.u[j],
                                                      0.5 * (own.rho + p.rho[j]), geo.dW);
                own.du += p.m[j] * flux;
                p.du_dt[j] -= own.m * flux;
            }
        }
        p.drho_dt[i] += own.drho;
        p.dv_dt[i] += own.dv;
        p.du_dt[i] += own.du;
        p.mu_max[i] = own.mu_max;
        if (normalised) w.norm_sum[i] += own.norm_sum;
        if constexpr (Solid) w.grad_v_sum[i] += own.grad_v;
    }
}

// Individual time steps (block_steps.hpp): the particles whose rates a substep evaluates
// (active[i] = 1), and every pair of their neighbours, which the per-particle pair sums of
// (H12) and (H5) need whole for the neighbours too. The pair list given with it holds
// every pair of an active particle. Without it, every particle is active.
struct ActiveSubset {
    const std::vector<char>& active;
    PairList neighbour_pairs;
    bool operator()(std::size_t i) const { return active[i] != 0; }
};

inline bool is_active(const ActiveSubset* subset, std::size_t i) { return subset == nullptr || (*subset)(i); }

// Stage 5: the normalisation of the next evaluation (H6), dh/dt (H8) and the switch's
// dalpha/dt (H13, from drho/dt and the viscosity's sound speed); of the active particles
// only (an inactive one's sum holds only its active neighbours).
template <int D>
void finish_rates(Particles<D>& p, const HydroOptions& opt, const ParticleTerms<D>& w,
                  const ActiveSubset* subset = nullptr) {
    const ViscosityOptions& visc = opt.viscosity;
    if (visc.alpha_switch) {
        const std::vector<double>& c = viscosity_sound_speed(p, visc);
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!is_active(subset, i)) continue;
            const double div_v = -p.drho_dt[i] / p.rho[i];  // (H1)
            p.dalpha_visc_dt[i] = viscosity_alpha_rate(p.alpha_visc[i], div_v, c[i], p.h[i], visc);
        }
    }
    if (opt.gradient == GradientForm::normalised) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (is_active(subset, i)) p.grad_norm[i] = gradient_normalisation(w.norm_sum[i], D);
        }
    }
    if (p.options.evolve_h) {
        for (std::size_t i = 0; i < p.size(); ++i) p.dh_dt[i] = -p.h[i] / (D * p.rho[i]) * p.drho_dt[i];  // (H8)
    }
}

// Stage 6, solids: from the velocity gradient (H10), dS/dt (strength.hpp eq. S3), the work
// (H11) and the shear rate of mu(I). After drho/dt and du/dt are complete (a porous solid's
// dS/dt will need them).
template <int D>
void solid_rates(Particles<D>& p, const Materials& materials, const StrengthParameters& strength,
                 const ParticleTerms<D>& w, const ActiveSubset* subset = nullptr) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!is_active(subset, i)) continue;
        const Tensor3 grad_v = embed<D>(Mat<D>(-w.grad_v_sum[i] / p.rho[i]));  // (H10)
        p.dS_dt[i] = deviatoric_stress_rate(p.S[i], grad_v, particle_shear_modulus(p, i, materials, strength));
        if (!p.shear_rate.empty()) p.shear_rate[i] = shear_rate(grad_v);  // for mu(I)
        p.du_dt[i] += deviatoric_work_rate(p.S[i], grad_v, p.rho[i]);     // (H11)
    }
}

// All rates: drho/dt, dv/dt, du/dt (and dh/dt, dS/dt), in named stages. With a subset,
// those of its active particles (the others' rates are partial sums: the integrator puts
// back the rates of their steps).
template <int D, class Kernel>
void compute_hydro_rates(Particles<D>& p, const PairList& pairs, const Box<D>& box,
                         const Materials& materials, const HydroOptions& opt,
                         const StrengthParameters& strength = {}, const std::vector<double>& gravity_h = {},
                         const ActiveSubset* subset = nullptr) {
    ParticleTerms<D> w;
    particle_terms(p, materials, opt, strength, w);                         // 1
    if (!gravity_h.empty()) w.gravity_h = gravity_h.data();
    const bool solid = p.scene.strength;
    const bool corrected = solid && opt.gradient == GradientForm::corrected;
    const PairList& whole = subset ? subset->neighbour_pairs : pairs;      // every neighbour's pairs
    if (corrected) w.L = gradient_corrections<D, Kernel>(p, whole, box);  // 2
    if (opt.viscosity.balsara) update_balsara<D, Kernel>(p, whole, box);   // 3
    if (corrected) accumulate_pair_rates<D, Kernel, true, true>(p, pairs, box, opt, strength, w);  // 4 (H12: solids)
    else if (solid) accumulate_pair_rates<D, Kernel, true, false>(p, pairs, box, opt, strength, w);
    else accumulate_pair_rates<D, Kernel, false, false>(p, pairs, box, opt, strength, w);
    finish_rates(p, opt, w, subset);                                        // 5
    if (solid) solid_rates(p, materials, strength, w, subset);              // 6
}

// compute_hydro_rates with the kernel of that name (kernels.hpp with_kernel): the pair
// loops of every kernel, compiled once per dimension into the library (src/hydro_1d.cpp,
// hydro_2d.cpp, hydro_3d.cpp), beside the engine that calls them (rates.hpp).
template <int D>
using HydroRates = void (*)(Particles<D>&, const PairList&, const Box<D>&, const Materials&, const HydroOptions&,
                            const StrengthParameters&, const std::vector<double>&, const ActiveSubset*);

template <int D>
HydroRates<D> hydro_rates_with_kernel(const std::string& kernel) {
    return with_kernel<D>(kernel, [](auto k) -> HydroRates<D> { return &compute_hydro_rates<D, decltype(k)>; });
}
extern template HydroRates<1> hydro_rates_with_kernel<1>(const std::string&);
extern template HydroRates<2> hydro_rates_with_kernel<2>(const std::string&);
extern template HydroRates<3> hydro_rates_with_kernel<3>(const std::string&);

}  // namespace shatter
