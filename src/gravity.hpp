// gravity.hpp -- self-gravity: direct summation (the exact reference) and a Barnes-Hut
// tree (octree in 3-D, quadtree in 2-D) with monopole and quadrupole moments. Both give
// the acceleration and the potential, so that the total energy including the
// gravitational energy W = (1/2) sum_i m_i phi_i can be followed.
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
//     a_i = -G m_j f r_ij/|r_ij|,  phi_i = G m_j phi. (The extra terms of an adaptive
//     softening length are left out: with h varying, energy is conserved only to the
//     accuracy with which h is constant over a step.)
// Tree (Barnes & Hut 1986): cells split into 2^D children down to at most `leaf_size`
//   particles. A cell of side l and centre of mass at distance d is used as a whole if
//   l/theta + delta < d, delta the offset of the centre of mass from the cell's centre
//   (Barnes 1994), and every particle in it lies outside the softening range
//   (d - half diagonal - delta > 2 eps_max: the cell's particles are within a half
//   diagonal of its geometric centre, which is delta from the centre of mass); else it
//   is opened. A leaf is summed directly. About its centre
//   of mass (no dipole), with M and Q = sum m (3 x x^T - |x|^2 I):
//     phi = -G [M/r + r^T Q r / (2 r^5)]
//     a   = -G [M r/r^3 - Q r/r^5 + (5/2) (r^T Q r) r/r^7]                                  (G4)
//   (Plummer: the monopole is softened as (G1).) theta -> 0 opens every cell: the tree sum
//   is then direct summation, in another order.
// Parameters: G [m^3 kg^-1 s^-2], softening (plummer | kernel), eps [m] (Plummer), theta,
//   quadrupole (bool), leaf_size.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "vectors.hpp"

namespace shatter {

enum class Softening { plummer, kernel };

struct GravityOptions {
    double G = 6.674e-11;          // gravitational constant [m^3 kg^-1 s^-2]
    Softening softening = Softening::kernel;
    double epsilon = 0.0;          // Plummer softening length [m]
    double theta = 0.5;            // opening angle of the tree [1]
    bool quadrupole = true;        // tree: monopole + quadrupole, or monopole only
    int leaf_size = 8;             // tree: particles per leaf at most
};

// (G2) and (G3) of the kernel softening: f such that a = -G m f r_hat, and phi per G m.
inline void kernel_softened(double r, double eps, double& force, double& potential) {
    const double q = r / eps;
    if (q >= 2.0) {
        force = 1.0 / (r * r);
        potential = -1.0 / r;
    } else if (q >= 1.0) {
        const double q2 = q * q, q3 = q2 * q, q4 = q3 * q;
        force = (8.0 / 3.0 * q - 3.0 * q2 + 1.2 * q3 - q4 / 6.0 - 1.0 / (15.0 * q2)) / (eps * eps);
        potential = (4.0 / 3.0 * q2 - q3 + 0.3 * q4 - q4 * q / 30.0 - 1.6 + 1.0 / (15.0 * q)) / eps;
    } else {
        const double q2 = q * q, q3 = q2 * q, q4 = q3 * q;
        force = (4.0 / 3.0 * q - 1.2 * q3 + 0.5 * q4) / (eps * eps);
        potential = (2.0 / 3.0 * q2 - 0.3 * q4 + 0.1 * q4 * q - 1.4) / eps;
    }
}

// The pair law in use: a_i = -G m_j (force/r) r_ij, phi_i = G m_j potential.
inline void softened_pair(double r, double eps_pair, const GravityOptions& o, double& force_over_r,
                          double& potential) {
    if (o.softening == Softening::plummer) {
        const double s2 = r * r + o.epsilon * o.epsilon, s = std::sqrt(s2);
        force_over_r = 1.0 / (s2 * s);
        potential = -1.0 / s;
    } else {
        double force;
        kernel_softened(r, eps_pair, force, potential);
        force_over_r = r > 0.0 ? force / r : 0.0;
    }
}

// Direct summation over all pairs, each once: a[i] and phi[i] are overwritten.
template <int D>
void direct_gravity(const std::vector<Vec<D>>& x, const std::vector<double>& m,
                    const std::vector<double>& h, const GravityOptions& o, std::vector<Vec<D>>& a,
                    std::vector<double>& phi) {
    const std::size_t n = x.size();
    a.assign(n, Vec<D>::Zero());
    phi.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        Vec<D> a_i = Vec<D>::Zero();
        double phi_i = 0.0;
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec<D> r = x[i] - x[j];
            double f, pot;
            softened_pair(r.norm(), 0.5 * (h[i] + h[j]), o, f, pot);
            a_i -= (o.G * m[j] * f) * r;
            a[j] += (o.G * m[i] * f) * r;
            phi_i += o.G * m[j] * pot;
            phi[j] += o.G * m[i] * pot;
        }
        a[i] += a_i;
        phi[i] += phi_i;
    }
}

// The Barnes-Hut tree: built once per evaluation, then walked for every particle.
template <int D>
class GravityTree {
public:
    static constexpr int children_per_cell = 1 << D;

    void build(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
               int leaf_size) {
        x_ = &x;
        m_ = &m;
        h_ = &h;
        leaf_size_ = std::max(1, leaf_size);
        cells_.clear();
        order_.resize(x.size());
        std::iota(order_.begin(), order_.end(), 0);
        if (x.empty()) return;
        Vec<D> lo = x[0], hi = x[0];
        for (const Vec<D>& p : x) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
        const double side = std::max((hi - lo).maxCoeff(), 1e-300) * (1.0 + 1e-12);
        cells_.resize(1);
        build_cell(0, 0, static_cast<int>(x.size()), 0.5 * (lo + hi), side);
    }

    // Acceleration and potential of particle i (excluded from its own sum).
    void evaluate(int i, const GravityOptions& o, Vec<D>& a, double& phi) const {
        a.setZero();
        phi = 0.0;
        if (cells_.empty()) return;
        const std::vector<Vec<D>>& x = *x_;
        const std::vector<double>& m = *m_;
        const std::vector<double>& h = *h_;
        const Vec<D> x_i = x[i];
        std::vector<int>& stack = stack_;
        stack.assign(1, 0);
        while (!stack.empty()) {
            const Cell& c = cells_[stack.back()];
            stack.pop_back();
            const Vec<D> r = x_i - c.centre_of_mass;
            const double d = r.norm();
            const double reach = o.softening == Softening::kernel ? 2.0 * std::max(h[i], c.h_max)
                                                                   : 2.0 * o.epsilon;
            // Barnes-Hut, with the offset of the centre of mass from the cell centre added
            // (Barnes 1994): a lopsided cell is opened earlier
            // and the softening guard: the farthest particle of the cell lies within
            // half_diagonal + offset of its centre of mass
            const bool far = c.side + o.theta * c.offset < o.theta * d &&
                             d - c.half_diagonal - c.offset > reach;
            if (far) {
                add_multipole(c, r, d, o, a, phi);
            } else if (c.first_child < 0) {  // a leaf: its particles directly
                for (int k = c.begin; k < c.end; ++k) {
                    const int j = order_[k];
                    if (j == i) continue;
                    const Vec<D> rij = x_i - x[j];
                    double f, pot;
                    softened_pair(rij.norm(), 0.5 * (h[i] + h[j]), o, f, pot);
                    a -= (o.G * m[j] * f) * rij;
                    phi += o.G * m[j] * pot;
                }
            } else {
                for (int k = 0; k < children_per_cell; ++k) {
                    const int child = c.first_child + k;
                    if (cells_[child].mass > 0.0) stack.push_back(child);
                }
            }
        }
    }

    std::size_t cell_count() const { return cells_.size(); }
    // The particles in tree order: walking them in this order keeps the cells in cache.
    const std::vector<int>& order() const { return order_; }

private:
    struct Cell {
        Vec<D> centre = Vec<D>::Zero(), centre_of_mass = Vec<D>::Zero();
        Mat<D> Q = Mat<D>::Zero();  // quadrupole about the centre of mass
        double side = 0.0, mass = 0.0, h_max = 0.0;
        double half_diagonal = 0.0, offset = 0.0;  // sqrt(D) side/2, |centre of mass - centre|
        int begin = 0, end = 0, first_child = -1;
    };

    // (G4): the cell as a whole, r = x_i - centre of mass.
    static void add_multipole(const Cell& c, const Vec<D>& r, double d, const GravityOptions& o, Vec<D>& a,
                              double& phi) {
        if (o.softening == Softening::plummer) {
            const double s2 = d * d + o.epsilon * o.epsilon, s = std::sqrt(s2);
            a -= (o.G * c.mass / (s2 * s)) * r;
            phi -= o.G * c.mass / s;
        } else {
            const double inv = 1.0 / d;
            a -= (o.G * c.mass * inv * inv * inv) * r;
            phi -= o.G * c.mass * inv;
        }
        if (!o.quadrupole) return;
        const double inv = 1.0 / d, inv2 = inv * inv, inv5 = inv2 * inv2 * inv;
        const Vec<D> Qr = c.Q * r;
        const double rQr = r.dot(Qr);
        a += o.G * (Qr * inv5 - 2.5 * rQr * inv5 * inv2 * r);
        phi -= 0.5 * o.G * rQr * inv5;
    }

    // Fills cell `index` (already allocated) with the particles order_[begin, end): a leaf,
    // or 2^D children allocated as one block and built in place.
    void build_cell(int index, int begin, int end, const Vec<D>& centre, double side) {
        cells_[index] = Cell{};
        cells_[index].centre = centre;
        cells_[index].side = side;
        cells_[index].begin = begin;
        cells_[index].end = end;
        if (end - begin <= leaf_size_ || side < 1e-12 * (centre.norm() + side)) {
            finish_leaf(index);
            return;
        }
        // sort the range by child (bit d set: the upper half along axis d): a counting sort
        const std::vector<Vec<D>>& x = *x_;
        std::array<int, children_per_cell + 1> start{};
        scratch_.resize(end - begin);
        for (int k = begin; k < end; ++k) {
            int child = 0;
            for (int d = 0; d < D; ++d) child |= (x[order_[k]][d] >= centre[d]) << d;
            scratch_[k - begin] = child;
            ++start[child + 1];
        }
        for (int child = 0; child < children_per_cell; ++child) start[child + 1] += start[child];
        sorted_.resize(end - begin);  // both buffers are free again before the recursion
        std::array<int, children_per_cell + 1> fill = start;
        for (int k = begin; k < end; ++k) sorted_[fill[scratch_[k - begin]]++] = order_[k];
        std::copy(sorted_.begin(), sorted_.end(), order_.begin() + begin);

        const int first = static_cast<int>(cells_.size());
        cells_.resize(cells_.size() + children_per_cell);
        cells_[index].first_child = first;
        for (int child = 0; child < children_per_cell; ++child) {
            Vec<D> offset;
            for (int d = 0; d < D; ++d) offset[d] = ((child >> d) & 1) ? 0.25 * side : -0.25 * side;
            build_cell(first + child, begin + start[child], begin + start[child + 1], centre + offset,
                       0.5 * side);
        }
        finish_parent(index);
    }

    static void set_geometry(Cell& c) {
        c.half_diagonal = 0.5 * std::sqrt(static_cast<double>(D)) * c.side;
        c.offset = c.mass > 0.0 ? (c.centre_of_mass - c.centre).norm() : 0.0;
    }

    void finish_leaf(int index) {
        Cell& c = cells_[index];
        const std::vector<Vec<D>>& x = *x_;
        const std::vector<double>& m = *m_;
        const std::vector<double>& h = *h_;
        c.mass = 0.0;
        c.centre_of_mass.setZero();
        c.h_max = 0.0;
        for (int k = c.begin; k < c.end; ++k) {
            const int j = order_[k];
            c.mass += m[j];
            c.centre_of_mass += m[j] * x[j];
            c.h_max = std::max(c.h_max, h[j]);
        }
        if (c.mass > 0.0) c.centre_of_mass /= c.mass;
        set_geometry(c);
        c.Q.setZero();
        for (int k = c.begin; k < c.end; ++k) {
            const int j = order_[k];
            const Vec<D> s = x[j] - c.centre_of_mass;
            c.Q += m[j] * (3.0 * s * s.transpose() - s.squaredNorm() * Mat<D>::Identity());
        }
    }

    // Moments of a cell from its children: mass, centre of mass, and the quadrupole by the
    // parallel-axis shift Q = sum_c [Q_c + M_c (3 s s^T - |s|^2 I)], s = com_c - com.
    void finish_parent(int index) {
        Cell& c = cells_[index];
        c.mass = 0.0;
        c.centre_of_mass.setZero();
        c.h_max = 0.0;
        for (int k = 0; k < children_per_cell; ++k) {
            const Cell& child = cells_[c.first_child + k];
            c.mass += child.mass;
            c.centre_of_mass += child.mass * child.centre_of_mass;
            c.h_max = std::max(c.h_max, child.h_max);
        }
        if (c.mass > 0.0) c.centre_of_mass /= c.mass;
        set_geometry(c);
        c.Q.setZero();
        for (int k = 0; k < children_per_cell; ++k) {
            const Cell& child = cells_[c.first_child + k];
            if (child.mass == 0.0) continue;
            const Vec<D> s = child.centre_of_mass - c.centre_of_mass;
            c.Q += child.Q + child.mass * (3.0 * s * s.transpose() - s.squaredNorm() * Mat<D>::Identity());
        }
    }

    const std::vector<Vec<D>>* x_ = nullptr;
    const std::vector<double>* m_ = nullptr;
    const std::vector<double>* h_ = nullptr;
    int leaf_size_ = 8;
    std::vector<Cell> cells_;
    std::vector<int> order_, scratch_, sorted_;  // scratch_, sorted_: the build's counting sort
    mutable std::vector<int> stack_;
};

// The tree for every particle: a[i] and phi[i] are overwritten.
template <int D>
void tree_gravity(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
                  const GravityOptions& o, std::vector<Vec<D>>& a, std::vector<double>& phi,
                  GravityTree<D>& tree) {
    tree.build(x, m, h, o.leaf_size);
    a.resize(x.size());
    phi.resize(x.size());
    for (int i : tree.order()) tree.evaluate(i, o, a[i], phi[i]);
}

}  // namespace shatter
