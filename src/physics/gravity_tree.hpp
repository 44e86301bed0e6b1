// gravity_tree.hpp -- the Barnes-Hut tree of self-gravity (octree in 3-D, quadtree in
// 2-D), walked per particle or per group of particles, over the pair law of softening.hpp.
//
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
// Group walk (Barnes 1990): the tree is walked once per group of at most `group_size`
//   particles (a cell), with d in the test above the distance from the centre of mass to
//   the nearest point of the group's bounding box, so that a cell taken whole is far
//   enough for every particle of the group; the group shares the interaction list, which
//   is evaluated in loops the compiler vectorises. A particle of an opened leaf beyond
//   2 max(h) of the group's box is a point mass there (Newtonian). group_size = 0: the
//   walk per particle.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "physics/softening.hpp"
#include "core/vectors.hpp"

namespace shatter {

// The Barnes-Hut tree: built once per evaluation, then walked per group of particles.
template <int D>
class GravityTree {
public:
    static constexpr int children_per_cell = 1 << D;

    void build(const std::vector<Vec<D>>& x, const std::vector<double>& m, const std::vector<double>& h,
               int leaf_size);

    // Every particle, walked in groups (Barnes 1990): the tree is walked once for each
    // group -- a cell of at most group_size particles, or a leaf -- and the group shares
    // the interaction list that walk makes. The opening test is the per-particle one with
    // d the distance from the centre of mass to the nearest point of the group's bounding
    // box, so that a cell accepted for the group is far enough for each of its particles.
    // a, phi and dphi (sum_j m_j dphi/deps, for (G6)) are overwritten; they must hold one
    // entry per particle.
    void evaluate_groups(const GravityOptions& o, std::vector<Vec<D>>& a, std::vector<double>& phi,
                         std::vector<double>& dphi) const;

    // The walk per particle (group_size = 0): the reference that `make bench` times the
    // group walk against. Particle i is excluded from its own sum.
    void evaluate(int i, const GravityOptions& o, Vec<D>& a, double& phi, double& dphi) const;

    std::size_t cell_count() const { return cells_.size(); }
    // The particles in tree order: walking them in this order keeps the cells in cache.
    const std::vector<int>& order() const { return order_; }

private:
    // The members declared inline are defined in gravity_tree.cpp, where the compiler inlines
    // them into the public ones, as it does members defined in a class.

    struct Cell {  // what the walk reads first, together in memory
        Vec<D> centre_of_mass = Vec<D>::Zero();
        double mass = 0.0, side = 0.0, h_max = 0.0;
        double half_diagonal = 0.0, offset = 0.0;  // sqrt(D) side/2, |centre of mass - centre|
        int first_child = -1, child_mask = 0;      // bit k: child k holds particles (massless
                                                   // ones too: test particles, remnant.hpp)
        int begin = 0, end = 0;
        Mat<D> Q = Mat<D>::Zero();  // quadrupole about the centre of mass
        Vec<D> centre = Vec<D>::Zero();
    };

    // The opening test: a cell at distance d (from its centre of mass) is taken whole if
    // it looks small enough, with the offset of the centre of mass from the cell centre
    // added (Barnes 1994: a lopsided cell is opened earlier), and if its farthest particle
    // -- within half_diagonal + offset of the centre of mass -- is outside the softening
    // range of a particle of smoothing length h.
    // Both tests are made on d^2, without a square root.
    static inline bool accepted(const Cell& c, double d2, double h, const GravityOptions& o);

    inline void push_children(const Cell& c) const;

    // A group's interaction list in columns -- column c of entry k at data[c n + k] -- so
    // that the loops over it vectorise: the cells taken whole (centre of mass x, y, z,
    // mass, quadrupole xx, xy, xz, yy, yz, zz) and the particles summed pair by pair
    // (x, y, z, mass, h). A 2-D tree fills z with zeros: its points lie in a plane with the
    // 3-D 1/r law, and r^T Q r with r_z = 0 needs only the plane's block of Q.
    struct Columns {
        std::vector<double> data;
        std::size_t n = 0;
    };
    static constexpr int far_columns = 10, near_columns = 5;

    // The list of group g: the tree walked once with the opening test at the nearest
    // point of the group's bounding box, and the group's largest h; then put in columns.
    inline void interaction_list(const Cell& g, const GravityOptions& o) const;

    // The squared distance from p to the nearest point of the box centre +- half.
    static inline double box_distance2(const Vec<D>& p, const Vec<D>& centre, const Vec<D>& half);

    // A particle of another leaf is summed as a point mass -- a cell of one particle, in
    // the far list -- if the pair law is the point-mass one for every particle of the
    // group: beyond 2 max(h) of the group's box with kernel softening (Newtonian there),
    // always with Plummer softening (the far list softens its monopole the same way).
    inline bool point_mass(int j, const Vec<D>& centre, const Vec<D>& half, double h_max,
                           const GravityOptions& o) const;

    inline void fill_columns() const;

    // Each particle of the group against the shared list; particle i is given zero mass
    // in the list while it is summed (its own leaf is always opened).
    inline void evaluate_group(const Cell& g, const GravityOptions& o, std::vector<Vec<D>>& a,
                               std::vector<double>& phi, std::vector<double>& dphi) const;

    // The group's particle i as a point in 3-D (z = 0 in a 2-D tree).
    inline std::array<double, 3> position3(int i) const;

    // (G4) over entries [begin, end) of the far list, per G. Plummer softens the monopole
    // as (G1).
    template <bool Quadrupole, bool Plummer>
    inline void far_sum(int i, const GravityOptions& o, std::size_t begin, std::size_t end, std::array<double, D>& a,
                        double& phi) const;

    // The pair law over the list's particles, per G.
    template <bool Plummer>
    inline void near_sum(int i, const GravityOptions& o, std::array<double, D>& a, double& phi, double& dphi) const;

    // (G4): the cell as a whole, r = x_i - centre of mass (the walk per particle).
    static inline void add_multipole(const Cell& c, const Vec<D>& r, double d, const GravityOptions& o, Vec<D>& a,
                                     double& phi);

    // Fills cell `index` (already allocated) with the particles order_[begin, end): a leaf,
    // or 2^D children allocated as one block and built in place.
    inline void build_cell(int index, int begin, int end, const Vec<D>& centre, double side);

    static inline void set_geometry(Cell& c);

    inline void finish_leaf(int index);

    // Moments of a cell from its children: mass, centre of mass, and the quadrupole by the
    // parallel-axis shift Q = sum_c [Q_c + M_c (3 s s^T - |s|^2 I)], s = com_c - com.
    inline void finish_parent(int index);

    const std::vector<Vec<D>>* x_ = nullptr;
    const std::vector<double>* m_ = nullptr;
    const std::vector<double>* h_ = nullptr;
    int leaf_size_ = 8;
    std::vector<Cell> cells_;
    std::vector<int> order_, scratch_, sorted_;  // scratch_, sorted_: the build's counting sort
    mutable std::vector<int> stack_;
    // the group walk's interaction list: cells and particles, then in columns
    mutable std::vector<const Cell*> far_cells_;
    mutable std::vector<int> far_particles_, near_particles_, group_slot_;
    mutable Columns far_, near_;
};

extern template class GravityTree<1>;
extern template class GravityTree<2>;
extern template class GravityTree<3>;

}  // namespace shatter
