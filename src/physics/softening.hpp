// softening.hpp -- the softened Newtonian pair law of self-gravity, its derivative with
// respect to the softening length, and the h-terms that make adaptive softening
// conservative; the options of self-gravity. Direct summation (gravity.hpp) and the tree
// (gravity_tree.hpp) both sum these pairs.
//
// Newtonian point masses (in 2-D: points in a plane with the 3-D 1/r law), softened:
//   Plummer   phi_ij = -G m_j / sqrt(r^2 + eps^2),  a_i = -G m_j r_ij / (r^2 + eps^2)^(3/2)   (G1)
//   kernel    the potential of a cubic-spline mass distribution of smoothing length
//             eps_ij = (h_i + h_j)/2 (Price & Monaghan 2007, eqs. A1-A2; Hernquist & Katz
//             1989); Newtonian beyond r = 2 eps_ij. With q = r/eps:
//     force  f(q) eps^2 = 4/3 q - 6/5 q^3 + 1/2 q^4                        q < 1
//                       = 8/3 q - 3 q^2 + 6/5 q^3 - 1/6 q^4 - 1/(15 q^2)   1 <= q < 2
//                       = 1/q^2                                           q >= 2           (G2)
//     potential phi(q) eps = 2/3 q^2 - 3/10 q^4 + 1/10 q^5 - 7/5                q < 1
//                          = 4/3 q^2 - q^3 + 3/10 q^4 - 1/30 q^5 - 8/5 + 1/(15 q)   1 <= q < 2
//                          = -1/q                                                 q >= 2   (G3)
//     a_i = -G m_j f r_ij/|r_ij|,  phi_i = G m_j phi.
//   The softening derivative, for the h-terms below: with phi = Phi(q)/eps and f = dphi/dr,
//     dphi/deps = -(phi + r f)/eps   (zero beyond 2 eps)                                   (G5)
// Adaptive softening, the h-terms (Price & Monaghan 2007, sec. 2.3): with eps_ij tied to
//   the smoothing lengths and h_i to rho_i (h ~ rho^(-1/D), dh/drho = -h/(D rho), eq. H8),
//   W = (1/2) sum_i m_i phi_i changes with h at fixed positions, by sum_i m_i zeta_i dh_i/dt,
//     zeta_i = (1/m_i) dW/dh_i = (G/2) sum_j m_j dphi/deps (r_ij, eps_ij)                 (G6)
//   (eps_ij = (h_i + h_j)/2: dphi_ij/dh_i = (1/2) dphi/deps). With drho_i/dt from the
//   continuity equation (H1), the pair force
//     dv_i/dt += -sum_j m_j (gamma_i + gamma_j) grad_i W_ij,  gamma_i = zeta_i dh_i/drho_i    (G7)
//   returns that energy to the kinetic energy exactly, pair by pair, equal and opposite:
//   E_kin + E_int + W is then conserved as with a fixed softening (hydro.hpp adds G7 in its
//   pair loop; gamma = 0 where h sits at a bound). Plummer softening has no h-terms.
// Parameters (GravityOptions): G [m^3 kg^-1 s^-2], softening (plummer | kernel), eps [m] (Plummer), theta,
//   quadrupole (bool), leaf_size, group_size, h_terms (bool).
#pragma once

#include <cmath>

namespace shatter {

enum class Softening { plummer, kernel };

struct GravityOptions {
    double G = 6.674e-11;          // gravitational constant [m^3 kg^-1 s^-2]
    Softening softening = Softening::kernel;
    double epsilon = 0.0;          // Plummer softening length [m]
    double theta = 0.5;            // opening angle of the tree [1]
    bool quadrupole = true;        // tree: monopole + quadrupole, or monopole only
    int leaf_size = 8;             // tree: particles per leaf at most
    int group_size = 64;           // tree: particles per group walk at most (0: walk per particle)
    bool h_terms = true;           // kernel softening: the h-terms (G7)
};

// A pair's softened law per G m_j: a_i = -G m_j force_over_r r_ij, phi_i = G m_j potential,
// and the derivative of the potential with respect to the softening length (G5).
struct SoftenedPair {
    double force_over_r, potential, dphi_deps;
};

// (G2), (G3) and (G5) of the kernel softening, without branches -- each piece is computed
// and one is selected -- so that the group walk's loop over its particle list vectorises.
// In force/r the 1/q^2 of (G2) becomes 1/(15 r^3). r = 0 selects the inner piece, which
// is finite there (the others' infinities are not selected).
inline SoftenedPair kernel_softened_pair(double r, double eps) {
    const double inv_eps = 1.0 / eps, inv_eps3 = inv_eps * inv_eps * inv_eps, inv_r = 1.0 / r;
    const double inv_r3 = inv_r * inv_r * inv_r;
    const double q = r * inv_eps, q2 = q * q, q3 = q2 * q, q4 = q3 * q, q5 = q4 * q;
    const double f_inner = (4.0 / 3.0 - 1.2 * q2 + 0.5 * q3) * inv_eps3;
    const double f_outer = (8.0 / 3.0 - 3.0 * q + 1.2 * q2 - q3 / 6.0) * inv_eps3 - inv_r3 / 15.0;
    const double p_inner = (2.0 / 3.0 * q2 - 0.3 * q4 + 0.1 * q5 - 1.4) * inv_eps;
    const double p_outer = (4.0 / 3.0 * q2 - q3 + 0.3 * q4 - q5 / 30.0 - 1.6) * inv_eps + inv_r / 15.0;
    SoftenedPair s;
    s.force_over_r = q < 1.0 ? f_inner : (q < 2.0 ? f_outer : inv_r3);
    s.potential = q < 1.0 ? p_inner : (q < 2.0 ? p_outer : -inv_r);
    s.dphi_deps = q < 2.0 ? -(s.potential + r * r * s.force_over_r) * inv_eps : 0.0;  // (G5)
    return s;
}

// (G2) and (G3) as written: f such that a = -G m f r_hat, and phi per G m.
inline void kernel_softened(double r, double eps, double& force, double& potential) {
    const SoftenedPair s = kernel_softened_pair(r, eps);
    force = s.force_over_r * r;
    potential = s.potential;
}

// The pair law in use, (G1) or (G2)-(G3) at eps_pair.
inline SoftenedPair softened_pair(double r, double eps_pair, const GravityOptions& o) {
    if (o.softening == Softening::plummer) {
        const double s2 = r * r + o.epsilon * o.epsilon, s = std::sqrt(s2);
        return {1.0 / (s2 * s), -1.0 / s, 0.0};
    }
    return kernel_softened_pair(r, eps_pair);
}

// (G7): gamma_i = zeta_i dh_i/drho_i = -zeta_i h_i/(D rho_i), 0 where h sits at one of
// its bounds [h_min, h_max] (there h does not follow rho).
inline double softening_h_term(double zeta, double h, double rho, int dim, double h_min, double h_max) {
    if (h <= h_min || h >= h_max) return 0.0;
    return -zeta * h / (dim * rho);
}

}  // namespace shatter
