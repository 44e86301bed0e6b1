// gravity.hpp -- self-gravity: direct summation (the exact reference) and a Barnes-Hut
// tree (gravity_tree.hpp: octree in 3-D, quadtree in 2-D, with monopole and quadrupole
// moments) over the softened pair law of softening.hpp. Both give the acceleration and the
// potential, so that the total energy including the gravitational energy
// W = (1/2) sum_i m_i phi_i can be followed, and zeta of the h-terms (G6).
#pragma once

#include <vector>

#include "physics/gravity_tree.hpp"
#include "physics/softening.hpp"
#include "core/vectors.hpp"

namespace shatter {

// Direct summation over all pairs, each once: a[i] and phi[i] are overwritten, and zeta[i]
// (if given) = (1/m_i) dW/dh_i = (G/2) sum_j m_j dphi/deps (r_ij, eps_ij)          (G6)
template <int D>
void direct_gravity(const std::vector<Vec<D>>& x, const std::vector<double>& m,
                    const std::vector<double>& h, const GravityOptions& o, std::vector<Vec<D>>& a,
                    std::vector<double>& phi, std::vector<double>* zeta = nullptr) {
    const std::size_t n = x.size();
    a.assign(n, Vec<D>::Zero());
    phi.assign(n, 0.0);
    std::vector<double> dphi(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> a_i = Vec<D>::Zero();
        double phi_i = 0.0, dphi_i = 0.0;
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec<D> r = x[i] - x[j];
            const SoftenedPair s = softened_pair(r.norm(), 0.5 * (h[i] + h[j]), o);
            a_i -= (o.G * m[j] * s.force_over_r) * r;
            a[j] += (o.G * m[i] * s.force_over_r) * r;
            phi_i += o.G * m[j] * s.potential;
            phi[j] += o.G * m[i] * s.potential;
            dphi_i += m[j] * s.dphi_deps;
            dphi[j] += m[i] * s.dphi_deps;
        }
        a[i] += a_i;
        phi[i] += phi_i;
        dphi[i] += dphi_i;
    }
    if (zeta) {
        zeta->resize(n);
        for (std::size_t i = 0; i < n; ++i) (*zeta)[i] = 0.5 * o.G * dphi[i];
    }
}

// The tree for every particle: a[i] and phi[i] are overwritten, and zeta[i] (G6) if given.
template <int D>
void tree_gravity(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
                  const GravityOptions& o, std::vector<Vec<D>>& a, std::vector<double>& phi,
                  GravityTree<D>& tree, std::vector<double>* zeta = nullptr) {
    tree.build(x, m, h, o.leaf_size);
    a.resize(x.size());
    phi.resize(x.size());
    std::vector<double> dphi(x.size());
    if (o.group_size > 0) {
        tree.evaluate_groups(o, a, phi, dphi);
    } else {
        for (int i : tree.order()) tree.evaluate(i, o, a[i], phi[i], dphi[i]);
    }
    if (zeta) {
        zeta->resize(x.size());
        for (std::size_t i = 0; i < x.size(); ++i) (*zeta)[i] = 0.5 * o.G * dphi[i];
    }
}

}  // namespace shatter
