// neighbours.hpp -- the cell-linked-list neighbour search that finds every interacting pair
// exactly once, in O(N), in the domain of box.hpp (open or periodic per axis).
//
// Pair criterion. Particles i and j interact through the kernel at the mean smoothing
// length hbar = (h_i + h_j)/2 (hydro.hpp), whose support is 2 hbar, so
//     i and j are neighbours  <=>  r_ij < h_i + h_j.
// Variable h, each pair once. Particles are split at h_cut, the 90th percentile of h:
//   small (h_i <= h_cut): particle i scans only the particles after it in cell order, inside
//     r < h_i + h_cut, and takes the small ones: h_i + h_j <= h_i + h_cut, so no small pair
//     is missed, and each is seen from one side only (half the distance checks of a
//     full gather).
//   large (h_i > h_cut): particle i gathers everyone inside r < 2 h_i and takes the small
//     ones and the large ones with h_j < h_i (ties: later in cell order); h_i + h_j <= 2 h_i
//     for those, so the sphere holds them.
// A particle with a large h pays for its own large sphere only; nobody else does.
// Cells. Cubic cells of side about 1.5 x the median h (fewer, longer runs of cells beat a
// tighter search volume: 1.0x costs ~20% more) (an axis is split into whole cells, so
// a periodic axis has cells of exactly L/n). Particle i visits the cells that overlap
// [x_i - 2h_i, x_i + 2h_i] on every axis; particles are sorted by cell (z, then y, then
// x), so a run of cells along x is one contiguous block of memory.
// Dense or sparse. While the bounding box holds at most ~4 cells per particle, the cells
// are a dense grid over it (a counting sort, two array look-ups per run). Beyond that --
// a fragment flung far away -- only the occupied cells are stored, as a list of their
// integer coordinates packed into 64 bits and radix-sorted, and a run along x is found by
// a search in it that starts where the same row's last one ended. Either
// way the cell size stays set by h however far particles fly, memory is O(N), and the
// pairs come out in the same order (both sort by cell, z then y then x, then index).
// Work is O(N) either way for bounded h_max/h_median (sparse: a search per row of cells,
// short when it starts near; its cost against the dense grid's is measured in docs/validation.md).
// Periodic axes use the minimum image, which needs 4 h_max < L on that axis; a larger
// h is an error (the box is too small for the resolution).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/box.hpp"
#include "core/vectors.hpp"

namespace shatter {

template <int D>
class NeighbourSearch {
public:
    // Finds all pairs with r_ij < h_i + h_j. Positions must lie inside the box on its
    // periodic axes (Box::wrap).
    void build(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box);

    // Individual time steps: the pairs with r_ij < h_i + h_j that have an active particle
    // (active[i] = 1) in them, each once, without looking at the pairs of two inactive ones.
    // An active particle a gathers within reach_a = h_a + max(h_cut, h_a), which holds every
    // partner b with h_b <= max(h_cut, h_a); two active ones take their pair from the first
    // (in cell order) whose reach holds it. A partner beyond that has h_b > h_cut and h_b >
    // h_a, so r < 2 h_b: an inactive large particle gathers within 2 h_b for its active
    // partners that their reach missed (and skips blocks of cells without one).
    void build_active(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box,
                      const std::vector<char>& active);

    // The pairs of the last build (a view into storage reused between builds).
    const PairList& pairs() const { return view_; }
    // Particle indices in cell order: reorder particles with it for cache locality.
    const std::vector<int>& cell_order() const { return order_; }

private:
    // The members declared inline are defined in neighbours.cpp, where the compiler inlines
    // them into build() and build_active() (gather() not inlined makes Sod 3% slower).

    // The cells and the sort, then gather_all(n) emits the pairs.
    template <class GatherAll>
    inline void build_pairs(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box,
                            GatherAll&& gather_all);

    inline void set_up_grid(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                            const Box<D>& box);

    // The grid's lower corner and extent per axis: the box on a periodic axis (which must
    // hold the kernel diameter 4 h_max), the particles' bounding box on an open one.
    static inline void grid_extent(const std::vector<Vec<D>>& x, double h_max, const Box<D>& box, Vec<D>& lo,
                                   Vec<D>& extent);

    // The integer cell coordinate along axis d: in [0, ncell) on a periodic axis. On an open
    // one, from 0 at the lowest particle; but where a sparse axis spans more than bound_
    // cells (2^20 in 3-D), from the median particle, within +-bound_: the cells beyond
    // merge into the outermost ones, which costs the few particles that far out
    // candidates, never a pair.
    inline long long cell_coordinate(double xd, int d) const;
    // The same before a periodic axis is folded into [0, ncell) (what the search's reach needs).
    inline long long unwrapped_coordinate(double xd, int d) const;

    // The cell key, most significant axis first, so that keys sort as z, then y, then x
    // (the order of the dense grid's linear index); packed into 64 bits for the sparse list.
    using CellKey = std::array<long long, D>;
    static constexpr double coordinate_bound = 1e15;
    static constexpr int key_bits = D == 1 ? 62 : 63 / D;

    inline std::uint64_t packed(const CellKey& key) const;

    inline CellKey key_of(const Vec<D>& x) const;

    inline long long dense_index(const CellKey& key) const;

    // Particles sorted by (cell, index): a counting sort over the dense grid, or a radix
    // sort by packed key and the list of the occupied cells with where each begins.
    inline void sort_into_cells(const std::vector<Vec<D>>& x, const std::vector<double>& h);

    inline void sort_dense(int n);

    // A stable LSD radix sort of (packed key, index) pairs, 16 bits a pass, a pass skipped
    // where every key has the same digit: O(N). The pairs come in index order, so equal
    // keys keep it, as the dense grid's counting sort does.
    static inline void radix_sort(std::vector<std::pair<std::uint64_t, int>>& a,
                                  std::vector<std::pair<std::uint64_t, int>>& scratch);

    inline void sort_sparse(int n);

    // The particles of the cells from (a, row) to (b, row) along x -- key holds a and the
    // row -- as one block [begin, end) of the sorted particles (empty if none is occupied):
    // two look-ups in the dense grid, a search in the sparse list.
    inline std::pair<int, int> run_block(CellKey key, long long b) const;

    // The first occupied cell not below q, by galloping from position `finger`: O(log of
    // the distance), one or two steps when the answer is near.
    inline std::size_t search_from(std::size_t finger, std::uint64_t q) const;

    // Cells along axis d overlapping [xd - reach, xd + reach]: the wrapped cell coordinate
    // and the image shift to add to a neighbour's coordinate (0, or +-L on a periodic axis),
    // each cell at most once.
    struct Cell {
        long long index;
        double shift;
    };
    inline void cells_along(int d, double xd, double reach, bool periodic, double length,
                            std::vector<Cell>& out) const;

    // What a particle's gather takes: small and large (every pair once, build()), active and
    // large_inactive (the pairs with an active particle, build_active()).
    enum class Mode { small, large, active, large_inactive };

    // The active gather's reach (build_active()).
    double active_reach(double h) const { return h + std::max(h_cut_, h); }

    template <Mode mode>
    inline void gather(int s, const Box<D>& box);

    // xi_image = x_i minus the image shift of this block: plain differences, no wrapping.
    // Branch-free: every candidate is written, and the count advances only for a pair
    // (the accept test is ~50/50 and would mispredict as a branch). Ties in h are broken
    // by sorted position s, any total order will do.
    template <Mode mode>
    inline void scan(int begin, int end, int s, const Vec<D>& xi_image, double hi);

    std::array<int, D> ncell_{}, stride_{};  // cells along each axis (periodic; dense: all)
    std::array<bool, D> box_periodic_{};
    bool sparse_ = false;
    long long total_cells_ = 0;  // dense grid
    std::array<long long, D> lowest_{}, highest_{};  // occupied cell coordinates along each axis
    Vec<D> origin_, cell_side_;
    double h_cut_ = 0.0;
    long long bound_ = 0;              // the largest cell coordinate on an open axis
    std::vector<CellKey> keys_;        // every particle's cell
    std::vector<std::uint64_t> cells_;  // sparse: the occupied cells, packed and sorted
    std::vector<std::pair<std::uint64_t, int>> sort_pairs_, sort_scratch_;  // sparse: the radix sort's
    struct Finger {
        std::uint64_t row = ~0ULL;
        std::size_t at = 0;
    };
    mutable std::array<Finger, 64> fingers_{};
    std::vector<int> cell_begin_, order_;
    std::vector<int> active_before_;  // build_active(): active particles before each sorted position
    std::vector<Vec<D>> sorted_x_;
    std::vector<double> sorted_h_;
    std::array<std::vector<Cell>, D> along_;
    std::vector<Pair> pairs_;
    std::size_t pair_count_ = 0;
    PairList view_{nullptr, 0};
};

extern template class NeighbourSearch<1>;
extern template class NeighbourSearch<2>;
extern template class NeighbourSearch<3>;

}  // namespace shatter
