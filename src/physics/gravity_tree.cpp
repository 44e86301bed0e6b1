// gravity_tree.cpp -- the Barnes-Hut tree of gravity_tree.hpp (its moments, opening test and
// walks are described there), compiled once for 1, 2 and 3 dimensions into the library.
#include "physics/gravity_tree.hpp"

namespace shatter {

template <int D>
void GravityTree<D>::build(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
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

// Every particle, walked in groups (Barnes 1990): the tree is walked once for each group -- a
// cell of at most group_size particles, or a leaf -- and the group shares the interaction list
// that walk makes.
template <int D>
void GravityTree<D>::evaluate_groups(const GravityOptions& o, std::vector<Vec<D>>& a, std::vector<double>& phi,
                                     std::vector<double>& dphi) const {
    if (cells_.empty()) return;
    std::vector<int> groups(1, 0);
    while (!groups.empty()) {
        const Cell& c = cells_[groups.back()];
        groups.pop_back();
        if (c.first_child < 0 || c.end - c.begin <= o.group_size) {
            evaluate_group(c, o, a, phi, dphi);
            continue;
        }
        for (int k = 0; k < children_per_cell; ++k) {
            if (c.child_mask >> k & 1) groups.push_back(c.first_child + k);
        }
    }
}

// The walk per particle (group_size = 0): the reference that `make bench` times the group walk
// against.
template <int D>
void GravityTree<D>::evaluate(int i, const GravityOptions& o, Vec<D>& a, double& phi, double& dphi) const {
    a.setZero();
    phi = dphi = 0.0;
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
        const double d2 = r.squaredNorm();
        if (accepted(c, d2, h[i], o)) {
            add_multipole(c, r, std::sqrt(d2), o, a, phi);
        } else if (c.first_child < 0) {  // a leaf: its particles directly
            for (int k = c.begin; k < c.end; ++k) {
                const int j = order_[k];
                if (j == i) continue;
                const Vec<D> rij = x_i - x[j];
                const SoftenedPair s = softened_pair(rij.norm(), 0.5 * (h[i] + h[j]), o);
                a -= (o.G * m[j] * s.force_over_r) * rij;
                phi += o.G * m[j] * s.potential;
                dphi += m[j] * s.dphi_deps;
            }
        } else {
            push_children(c);
        }
    }
}

// The opening test (gravity_tree.hpp): the cell looks small enough from d, and its farthest
// particle is outside the softening range of h; both on d^2.
template <int D>
bool GravityTree<D>::accepted(const Cell& c, double d2, double h, const GravityOptions& o) {
    const double reach = o.softening == Softening::kernel ? 2.0 * std::max(h, c.h_max) : 2.0 * o.epsilon;
    const double size = c.side + o.theta * c.offset, extent = c.half_diagonal + c.offset + reach;
    return size * size < o.theta * o.theta * d2 && extent * extent < d2;
}

template <int D>
void GravityTree<D>::push_children(const Cell& c) const {
    for (int k = 0; k < children_per_cell; ++k) {
        if (c.child_mask >> k & 1) stack_.push_back(c.first_child + k);
    }
}

// The list of group g: the tree walked once with the opening test at the nearest point of the
// group's bounding box, and the group's largest h; then put in columns.
template <int D>
void GravityTree<D>::interaction_list(const Cell& g, const GravityOptions& o) const {
    const std::vector<Vec<D>>& x = *x_;
    Vec<D> lo = x[order_[g.begin]], hi = lo;
    for (int k = g.begin; k < g.end; ++k) lo = lo.cwiseMin(x[order_[k]]), hi = hi.cwiseMax(x[order_[k]]);
    const Vec<D> centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    far_cells_.clear();
    far_particles_.clear();
    near_particles_.clear();
    group_slot_.resize(g.end - g.begin);
    stack_.assign(1, 0);
    while (!stack_.empty()) {
        const Cell& c = cells_[stack_.back()];
        stack_.pop_back();
        const double d2 = box_distance2(c.centre_of_mass, centre, half);
        if (accepted(c, d2, g.h_max, o)) {
            far_cells_.push_back(&c);
        } else if (c.first_child < 0) {
            const bool own = c.begin >= g.begin && c.end <= g.end;  // a leaf of the group
            for (int k = c.begin; k < c.end; ++k) {
                const int j = order_[k];
                if (own) {
                    group_slot_[k - g.begin] = static_cast<int>(near_particles_.size());
                    near_particles_.push_back(j);
                } else if (point_mass(j, centre, half, g.h_max, o)) {
                    far_particles_.push_back(j);
                } else {
                    near_particles_.push_back(j);
                }
            }
        } else {
            push_children(c);
        }
    }
    fill_columns();
}

// The squared distance from p to the nearest point of the box centre +- half.
template <int D>
double GravityTree<D>::box_distance2(const Vec<D>& p, const Vec<D>& centre, const Vec<D>& half) {
    return ((p - centre).cwiseAbs() - half).cwiseMax(0.0).squaredNorm();
}

// A particle of another leaf summed as a point mass, where the pair law is the point-mass one
// for every particle of the group (gravity_tree.hpp).
template <int D>
bool GravityTree<D>::point_mass(int j, const Vec<D>& centre, const Vec<D>& half, double h_max,
                                const GravityOptions& o) const {
    if (o.softening == Softening::plummer) return true;
    const double d2 = box_distance2((*x_)[j], centre, half);
    const double reach = 2.0 * std::max(h_max, (*h_)[j]);
    return d2 > reach * reach;
}

template <int D>
void GravityTree<D>::fill_columns() const {
    const std::size_t n_cells = far_cells_.size();
    const std::size_t nf = far_.n = n_cells + far_particles_.size(), nn = near_.n = near_particles_.size();
    far_.data.assign(far_columns * nf, 0.0);
    near_.data.assign(near_columns * nn, 0.0);
    double* f = far_.data.data();
    constexpr int q_column[3][3] = {{4, 5, 6}, {5, 7, 8}, {6, 8, 9}};
    for (std::size_t k = 0; k < n_cells; ++k) {
        const Cell& c = *far_cells_[k];
        for (int d = 0; d < D; ++d) f[d * nf + k] = c.centre_of_mass[d];
        f[3 * nf + k] = c.mass;
        for (int a = 0; a < D; ++a)
            for (int b = a; b < D; ++b) f[q_column[a][b] * nf + k] = c.Q(a, b);
    }
    for (std::size_t k = n_cells; k < nf; ++k) {  // point masses: Q = 0
        const int j = far_particles_[k - n_cells];
        for (int d = 0; d < D; ++d) f[d * nf + k] = (*x_)[j][d];
        f[3 * nf + k] = (*m_)[j];
    }
    double* q = near_.data.data();
    for (std::size_t k = 0; k < nn; ++k) {
        const int j = near_particles_[k];
        for (int d = 0; d < D; ++d) q[d * nn + k] = (*x_)[j][d];
        q[3 * nn + k] = (*m_)[j];
        q[4 * nn + k] = (*h_)[j];
    }
}

// Each particle of the group against the shared list; particle i is given zero mass in the
// list while it is summed (its own leaf is always opened).
template <int D>
void GravityTree<D>::evaluate_group(const Cell& g, const GravityOptions& o, std::vector<Vec<D>>& a,
                                    std::vector<double>& phi, std::vector<double>& dphi) const {
    interaction_list(g, o);
    const bool plummer = o.softening == Softening::plummer;
    for (int k = g.begin; k < g.end; ++k) {
        const int i = order_[k];
        double& m_self = near_.data[3 * near_.n + group_slot_[k - g.begin]];
        const double m_i = m_self;
        m_self = 0.0;
        std::array<double, D> a_i{};
        double phi_i = 0.0, dphi_i = 0.0;
        const std::size_t cells = far_cells_.size();
        if (o.quadrupole) {  // the cells with their quadrupoles, the point masses without
            if (plummer) far_sum<true, true>(i, o, 0, cells, a_i, phi_i);
            else far_sum<true, false>(i, o, 0, cells, a_i, phi_i);
        } else {
            if (plummer) far_sum<false, true>(i, o, 0, cells, a_i, phi_i);
            else far_sum<false, false>(i, o, 0, cells, a_i, phi_i);
        }
        if (plummer) far_sum<false, true>(i, o, cells, far_.n, a_i, phi_i);
        else far_sum<false, false>(i, o, cells, far_.n, a_i, phi_i);
        if (plummer) near_sum<true>(i, o, a_i, phi_i, dphi_i);
        else near_sum<false>(i, o, a_i, phi_i, dphi_i);
        m_self = m_i;
        for (int d = 0; d < D; ++d) a[i][d] = o.G * a_i[d];
        phi[i] = o.G * phi_i;
        dphi[i] = dphi_i;
    }
}

// The group's particle i as a point in 3-D (z = 0 in a 2-D tree).
template <int D>
auto GravityTree<D>::position3(int i) const -> std::array<double, 3> {
    std::array<double, 3> p{};
    for (int d = 0; d < D; ++d) p[d] = (*x_)[i][d];
    return p;
}

// (G4) over entries [begin, end) of the far list, per G.
template <int D>
template <bool Quadrupole, bool Plummer>
void GravityTree<D>::far_sum(int i, const GravityOptions& o, std::size_t begin, std::size_t end,
                             std::array<double, D>& a, double& phi) const {
    const auto [X, Y, Z] = position3(i);
    const double eps2 = o.epsilon * o.epsilon;
    const std::size_t n = far_.n;
    const double* f = far_.data.data();
    const double *cx = f, *cy = f + n, *cz = f + 2 * n, *cm = f + 3 * n;
    const double *qxx = f + 4 * n, *qxy = f + 5 * n, *qxz = f + 6 * n, *qyy = f + 7 * n, *qyz = f + 8 * n,
                 *qzz = f + 9 * n;
    double ax = 0.0, ay = 0.0, az = 0.0, pot = 0.0;
#pragma omp simd reduction(+ : ax, ay, az, pot)
    for (std::size_t k = begin; k < end; ++k) {
        const double rx = X - cx[k], ry = Y - cy[k], rz = Z - cz[k], r2 = rx * rx + ry * ry + rz * rz;
        const double inv_s = 1.0 / std::sqrt(Plummer ? r2 + eps2 : r2);
        double radial = -cm[k] * inv_s * inv_s * inv_s;
        pot += -cm[k] * inv_s;
        if constexpr (Quadrupole) {
            const double inv = Plummer ? 1.0 / std::sqrt(r2) : inv_s, inv2 = inv * inv;
            const double inv5 = inv2 * inv2 * inv;
            const double Qx = qxx[k] * rx + qxy[k] * ry + qxz[k] * rz;
            const double Qy = qxy[k] * rx + qyy[k] * ry + qyz[k] * rz;
            const double Qz = qxz[k] * rx + qyz[k] * ry + qzz[k] * rz;
            const double rQr = rx * Qx + ry * Qy + rz * Qz;
            radial -= 2.5 * rQr * inv5 * inv2;
            ax += inv5 * Qx;
            ay += inv5 * Qy;
            az += inv5 * Qz;
            pot += -0.5 * rQr * inv5;
        }
        ax += radial * rx;
        ay += radial * ry;
        az += radial * rz;
    }
    const double acc[3] = {ax, ay, az};
    for (int d = 0; d < D; ++d) a[d] += acc[d];
    phi += pot;
}

// The pair law over the list's particles, per G.
template <int D>
template <bool Plummer>
void GravityTree<D>::near_sum(int i, const GravityOptions& o, std::array<double, D>& a, double& phi,
                              double& dphi) const {
    const auto [X, Y, Z] = position3(i);
    const double h_i = (*h_)[i], eps2 = o.epsilon * o.epsilon;
    const std::size_t n = near_.n;
    const double* q = near_.data.data();
    const double *px = q, *py = q + n, *pz = q + 2 * n, *pm = q + 3 * n, *ph = q + 4 * n;
    double ax = 0.0, ay = 0.0, az = 0.0, pot = 0.0, dpot = 0.0;
#pragma omp simd reduction(+ : ax, ay, az, pot, dpot)
    for (std::size_t k = 0; k < n; ++k) {
        const double rx = X - px[k], ry = Y - py[k], rz = Z - pz[k], r2 = rx * rx + ry * ry + rz * rz;
        SoftenedPair s;
        if constexpr (Plummer) {
            const double inv_s = 1.0 / std::sqrt(r2 + eps2);
            s = {inv_s * inv_s * inv_s, -inv_s, 0.0};
        } else {
            s = kernel_softened_pair(std::sqrt(r2), 0.5 * (h_i + ph[k]));
        }
        const double radial = -pm[k] * s.force_over_r;
        ax += radial * rx;
        ay += radial * ry;
        az += radial * rz;
        pot += pm[k] * s.potential;
        dpot += pm[k] * s.dphi_deps;
    }
    const double acc[3] = {ax, ay, az};
    for (int d = 0; d < D; ++d) a[d] += acc[d];
    phi += pot;
    dphi += dpot;
}

// (G4): the cell as a whole, r = x_i - centre of mass (the walk per particle).
template <int D>
void GravityTree<D>::add_multipole(const Cell& c, const Vec<D>& r, double d, const GravityOptions& o, Vec<D>& a,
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

// Fills cell `index` (already allocated) with the particles order_[begin, end): a leaf, or 2^D
// children allocated as one block and built in place.
template <int D>
void GravityTree<D>::build_cell(int index, int begin, int end, const Vec<D>& centre, double side) {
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

template <int D>
void GravityTree<D>::set_geometry(Cell& c) {
    c.half_diagonal = 0.5 * std::sqrt(static_cast<double>(D)) * c.side;
    c.offset = c.mass > 0.0 ? (c.centre_of_mass - c.centre).norm() : 0.0;
}

template <int D>
void GravityTree<D>::finish_leaf(int index) {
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
    c.centre_of_mass = c.mass > 0.0 ? Vec<D>(c.centre_of_mass / c.mass) : c.centre;  // massless: its centre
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
template <int D>
void GravityTree<D>::finish_parent(int index) {
    Cell& c = cells_[index];
    c.mass = 0.0;
    c.centre_of_mass.setZero();
    c.h_max = 0.0;
    for (int k = 0; k < children_per_cell; ++k) {
        const Cell& child = cells_[c.first_child + k];
        c.mass += child.mass;
        c.centre_of_mass += child.mass * child.centre_of_mass;
        c.h_max = std::max(c.h_max, child.h_max);
        if (child.end > child.begin) c.child_mask |= 1 << k;
    }
    c.centre_of_mass = c.mass > 0.0 ? Vec<D>(c.centre_of_mass / c.mass) : c.centre;
    set_geometry(c);
    c.Q.setZero();
    for (int k = 0; k < children_per_cell; ++k) {
        const Cell& child = cells_[c.first_child + k];
        if (child.mass == 0.0) continue;
        const Vec<D> s = child.centre_of_mass - c.centre_of_mass;
        c.Q += child.Q + child.mass * (3.0 * s * s.transpose() - s.squaredNorm() * Mat<D>::Identity());
    }
}

template class GravityTree<1>;
template class GravityTree<2>;
template class GravityTree<3>;

}  // namespace shatter
