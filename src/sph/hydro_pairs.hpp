// hydro_pairs.hpp -- stage 4 of a rate evaluation (hydro.hpp): the pair loop and the
// equations it adds per pair. A pair's terms are taken in accumulate_pair_rates top to
// bottom in the order of lecture note 01: the kernel gradient (H6, H12), the viscosity
// (pair_viscosity: H4, H5, H13), continuity, force and work with self-gravity's h-terms
// (pressure_pair_terms: H1-H3, G7), a solid's stress force, velocity gradient and
// artificial stress (solid_pair_terms: H9, H10, S8-S10), the conductivity (H7). The labels
// H1-H13 are hydro.hpp's, S8-S10 strength.hpp's, G7 softening.hpp's.
// Templated on the kernel (inlined), on a fluid or a solid pair (Solid: the stress terms) and
// on the corrected gradient (H12, solids only); nothing else branches per pair but the
// options that are the same for every pair of the evaluation. The pieces are functions of
// their own, and the loop keeps i's data and sums in registers (OwnTerms): written as one
// function per pair instead, with GCC 12 the 3-D solid's loop ran 12-22% slower and the
// gas's 15% slower unless forced inline (measured with make bench's speed pairs).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/box.hpp"
#include "sph/gradients.hpp"
#include "core/particles.hpp"
#include "physics/strength.hpp"
#include "sph/viscosity.hpp"

namespace shatter {

// The options of the hydrodynamic rates.
struct HydroOptions {
    ViscosityOptions viscosity;
    GradientForm gradient = GradientForm::normalised;
};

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

// What the pair loop reads of each particle, gathered before it.
template <int D>
struct ParticleTerms {
    std::vector<double> pressure_over_rho2, volume, norm_sum;
    const double* gravity_h = nullptr;  // self-gravity scenes: gamma of softening.hpp (G7), or none
    std::vector<Mat<D>> S_over_rho2, grad_v_sum, R, L;  // strength scenes only
};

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
inline OwnTerms<D> own_terms(const Particles<D>& p, const ParticleTerms<D>& w, const HydroOptions& opt,
                             const ArtificialStress& as, const double* c, int i) {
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

}  // namespace shatter
