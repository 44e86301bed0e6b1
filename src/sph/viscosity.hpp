// viscosity.hpp -- the artificial viscosity of the SPH momentum and energy equations
// (Monaghan 1992; Benz & Asphaug 1994 sec. 2), its Balsara shear limiter and the artificial
// conductivity (hydro.hpp adds them in its pair loop).
//   viscosity    Pi_ij = (-alpha cbar mu_ij + beta mu_ij^2) / rhobar   if v_ij . r_ij < 0,
//                mu_ij = hbar v_ij . r_ij / (r_ij^2 + eta^2 hbar^2),  eta^2 = 0.01    (H4)
//   Balsara      Pi_ij *= (f_i + f_j)/2, f = |div v| / (|div v| + |curl v| + 1e-4 c/h)  (H5)
//   switch       alpha of (H4) per particle, alpha -> (alpha_i + alpha_j)/2, evolved with
//                dalpha_i/dt = -(alpha_i - alpha_min) l c_i / h_i
//                              + max(-div v_i, 0) (alpha_max - alpha_i)              (H13)
//                (Morris & Monaghan 1997 eq. 11 with the source of Rosswog et al. 2000
//                eq. 13): alpha rises where the flow converges, at a rate set by the
//                compression itself, and decays to alpha_min over tau = h/(l c), l = 0.1 (a
//                few sound crossings of h, as Phantom's decay: Price et al. 2018 sec.
//                2.2.9). div v = -(1/rho) drho/dt of (H1): in rigid rotation and uniform flow
//                it is zero pair by pair (v_ij . grad W_ij = 0), so alpha stays at alpha_min.
//                The source is bounded by |div v| ~ mu/h, which the Courant step already
//                limits (dt |div v| < C/beta), so the field needs no step limit of its own;
//                it is clamped to [alpha_min, alpha_max]. beta stays fixed (as Phantom's).
//   conductivity du_i/dt += sum_j (m_j/rhobar) alpha_u v_u (u_i - u_j) dW_ij/dr,
//                v_u = sqrt(|P_i - P_j| / rhobar)   (Price 2008, eqs. 28 and 43)         (H7)
//                A pairwise-antisymmetric diffusion of u that acts only where the pressure
//                jumps: it removes the spurious pressure jump ("surface tension") that a
//                contact discontinuity otherwise keeps, which with the continuity equation
//                (density never smoothed) biases the whole Sod star state by ~3%.
// Signal speed of a solid: the longitudinal one, c_L^2 = c_EOS^2 + 4 G / (3 rho_i)
// (c_signal), for the Courant step; the viscosity (H4) takes c_L or the bulk c_EOS
// (ViscositySpeed; Benz & Asphaug 1994 use the bulk speed there; lecture note 04 sec. 4.3
// has the measured difference). cs stays the EOS's speed.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "sph/gradients.hpp"
#include "core/neighbours.hpp"
#include "core/particles.hpp"

namespace shatter {

// Which sound speed the artificial viscosity (H4) uses in a solid. A gas has only cs.
//   bulk          c_EOS, as Benz & Asphaug 1994 (sec. 2.1)
//   longitudinal  c_L = sqrt(c_EOS^2 + 4G/(3 rho)), the fastest wave
// The Courant step uses c_L in both cases.
enum class ViscositySpeed { bulk, longitudinal };

struct ViscosityOptions {
    double alpha = 1.0;     // linear (bulk) coefficient [1]; alpha_max of the switch (H13)
    double beta = 2.0;      // quadratic (von Neumann-Richtmyer) coefficient [1]
    double eta2 = 0.01;     // eta^2, keeps mu finite at small r [1]
    bool balsara = false;   // Balsara (1995) shear limiter
    double alpha_u = 0.0;   // artificial conductivity (Price 2008) [1]; 0 = off
    ViscositySpeed speed = ViscositySpeed::longitudinal;  // solids only
    bool alpha_switch = false;  // alpha per particle, evolved by (H13)
    double alpha_min = 0.1;     // the floor of the switch [1]
    double alpha_decay = 0.1;   // l of the decay time tau = h/(l c) [1]
};

// The longitudinal wave speed of a solid: c_L^2 = c^2 + 4 G / (3 rho).
inline double longitudinal_speed(double cs, double G, double rho) {
    return std::sqrt(cs * cs + 4.0 * G / (3.0 * rho));
}

// --- artificial viscosity (H4), (H5) -------------------------------------------------------

// Pi_ij of (H4) with the pair's alpha (opt.alpha, or the switch's mean); mu_ij returned
// through mu. Written without a branch (mu = 0 for receding pairs gives Pi = 0): about half
// the pairs approach, and the branch would mispredict.
inline double artificial_viscosity(double v_dot_r, double r2, double hbar, double cbar,
                                   double rhobar, double alpha, const ViscosityOptions& opt, double& mu) {
    const double denominator = r2 + opt.eta2 * hbar * hbar;
    const double inverse = 1.0 / (denominator * rhobar);  // one division for both
    mu = hbar * std::min(v_dot_r, 0.0) * rhobar * inverse;
    return (-alpha * cbar * mu + opt.beta * mu * mu) * denominator * inverse;
}

// dalpha/dt of the switch (H13), from div v = -(1/rho) drho/dt and the viscosity's c.
inline double viscosity_alpha_rate(double alpha, double div_v, double c, double h,
                                   const ViscosityOptions& opt) {
    const double decay = -(alpha - opt.alpha_min) * opt.alpha_decay * c / h;
    const double source = std::max(-div_v, 0.0) * (opt.alpha - alpha);
    return decay + source;
}

// Balsara factor f of eq. (H5) from div v and |curl v|.
inline double balsara_factor(double div_v, double curl_v, double cs, double h) {
    const double a = std::abs(div_v);
    return a / (a + curl_v + 1e-4 * cs / h);
}

// div v and |curl v| by the SPH estimate -(1/rho_i) sum_j m_j v_ij (.,x) grad_i W_ij,
// then the Balsara factor of every particle (only called when the switch is on).
template <int D, class Kernel>
void update_balsara(Particles<D>& p, const PairList& pairs, const Box<D>& box) {
    const std::size_t n = p.size();
    std::vector<double> div(n, 0.0);
    std::vector<Vec<D>> curl_sum;  // curl accumulated as vector; in 2-D only its z part
    std::vector<double> curl_z(n, 0.0);
    if constexpr (D == 3) curl_sum.assign(n, Vec<D>::Zero());
    for (const Pair& pr : pairs) {
        const int i = pr.i, j = pr.j;
        const auto g = pair_geometry<Kernel, D>(p.x[i], p.x[j], p.h[i], p.h[j], box);
        if (!g.valid()) continue;
        const Vec<D> grad = g.gradient();
        const Vec<D> dv = p.v[i] - p.v[j];
        const double vg = dv.dot(grad);
        div[i] -= p.m[j] * vg;
        div[j] -= p.m[i] * vg;
        if constexpr (D == 2) {
            const double c = dv[0] * grad[1] - dv[1] * grad[0];
            curl_z[i] -= p.m[j] * c;
            curl_z[j] -= p.m[i] * c;
        } else if constexpr (D == 3) {
            const Vec<D> c = dv.cross(grad);
            curl_sum[i] -= p.m[j] * c;
            curl_sum[j] -= p.m[i] * c;
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        double curl = 0.0;
        if constexpr (D == 2) curl = std::abs(curl_z[i]);
        if constexpr (D == 3) curl = curl_sum[i].norm();
        p.balsara[i] = balsara_factor(div[i] / p.rho[i], curl / p.rho[i], p.cs[i], p.h[i]);
    }
}

// (H7): the conductive flux of u from i to j (per m_j on i; -per m_i on j).
inline double conductivity_flux(double alpha_u, double P_i, double P_j, double u_i, double u_j,
                                double rhobar, double dW) {
    const double v_u = std::sqrt(std::abs(P_i - P_j) / rhobar);
    return alpha_u * v_u * (u_i - u_j) / rhobar * dW;
}

}  // namespace shatter
