// neighbours.hpp -- the domain (open or periodic per axis) and the cell-linked-list
// neighbour search that finds every interacting pair exactly once, in O(N).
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
// [x_i - 2h_i, x_i + 2h_i] on every axis; particles are counting-sorted by cell, so a
// run of cells along x is one contiguous block of memory. Work is O(N) for bounded
// h_max/h_median; the grid is capped at a few cells per particle, so particles flung
// far away cost memory O(N), not O(volume).
// Periodic axes use the minimum image, which needs 4 h_max < L on that axis; a larger
// h is an error (the box is too small for the resolution).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "vectors.hpp"

namespace shatter {

// The domain. lo and hi matter only on periodic axes: an open axis extends to infinity
// whatever they say (a problem with open boundaries leaves the Box as constructed).
template <int D>
struct Box {
    Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Ones();
    std::array<bool, D> periodic{};  // all open unless set

    Vec<D> length() const { return hi - lo; }

    // Minimum-image separation x_i - x_j.
    Vec<D> separation(const Vec<D>& xi, const Vec<D>& xj) const {
        Vec<D> dx = xi - xj;
        for (int d = 0; d < D; ++d) {
            if (!periodic[d]) continue;
            const double L = hi[d] - lo[d];
            if (dx[d] > 0.5 * L) dx[d] -= L;
            else if (dx[d] < -0.5 * L) dx[d] += L;
        }
        return dx;
    }

    // Maps a position back into [lo, hi) on the periodic axes.
    void wrap(Vec<D>& x) const {
        for (int d = 0; d < D; ++d) {
            if (!periodic[d]) continue;
            const double L = hi[d] - lo[d];
            if (x[d] < lo[d] || x[d] >= hi[d]) x[d] -= L * std::floor((x[d] - lo[d]) / L);
            if (x[d] >= hi[d]) x[d] = lo[d];  // rounding of the line above
        }
    }
};

struct Pair {
    int i, j;
};

// A read-only view of pairs (what the physics loops iterate over).
struct PairList {
    const Pair* data_;
    std::size_t size_;
    const Pair* begin() const { return data_; }
    const Pair* end() const { return data_ + size_; }
    std::size_t size() const { return size_; }
    const Pair& operator[](std::size_t k) const { return data_[k]; }
};

template <int D>
class NeighbourSearch {
public:
    // Finds all pairs with r_ij < h_i + h_j. Positions must lie inside the box on its
    // periodic axes (Box::wrap).
    void build(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box) {
        const int n = static_cast<int>(x.size());
        pair_count_ = 0;
        order_.resize(n);
        if (n > 0) {
            set_up_grid(x, h, box);
            sort_into_cells(x, h);
            for (int s = 0; s < n; ++s) {
                if (sorted_h_[s] <= h_cut_) gather<true>(s, box);
                else gather<false>(s, box);
            }
        }
        view_ = {pairs_.data(), pair_count_};
    }

    // The pairs of the last build (a view into storage reused between builds).
    const PairList& pairs() const { return view_; }
    // Particle indices in cell order: reorder particles with it for cache locality.
    const std::vector<int>& cell_order() const { return order_; }

private:
    void set_up_grid(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                     const Box<D>& box) {
        const std::size_t n = x.size();
        std::vector<double> hs(h);
        std::nth_element(hs.begin(), hs.begin() + (9 * n) / 10, hs.end());
        h_cut_ = hs[(9 * n) / 10];
        std::nth_element(hs.begin(), hs.begin() + n / 2, hs.end());
        double side = 1.5 * hs[n / 2];  // measured: 1.4-2x the median h is fastest
        const double h_max = *std::max_element(h.begin(), h.end());
        if (!(side > 0.0) || !std::isfinite(h_max)) {
            throw std::runtime_error("neighbour search: smoothing lengths must be positive and finite");
        }
        Vec<D> lo, extent;
        for (int d = 0; d < D; ++d) {
            if (box.periodic[d]) {
                lo[d] = box.lo[d];
                extent[d] = box.hi[d] - box.lo[d];
                if (4.0 * h_max >= extent[d]) {
                    throw std::runtime_error(
                        "neighbour search: periodic axis " + std::to_string(d) + " of length " +
                        std::to_string(extent[d]) + " is shorter than the kernel diameter 4h = " +
                        std::to_string(4.0 * h_max) + "; enlarge the box or lower h");
                }
            } else {
                double a = x[0][d], b = x[0][d];
                for (const auto& xi : x) {
                    a = std::min(a, xi[d]);
                    b = std::max(b, xi[d]);
                }
                lo[d] = a;
                extent[d] = std::max(b - a, 1e-300);
            }
        }
        // At most ~4 cells per particle: enlarge the side where the particles are sparse.
        const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
        for (;;) {
            double count = 1.0;
            for (int d = 0; d < D; ++d) count *= std::max(1.0, std::floor(extent[d] / side));
            if (count <= max_cells) break;
            side *= 1.25;
        }
        total_cells_ = 1;
        for (int d = 0; d < D; ++d) {
            ncell_[d] = static_cast<int>(std::max(1.0, std::floor(extent[d] / side)));
            cell_side_[d] = box.periodic[d] ? extent[d] / ncell_[d] : side;
            if (!box.periodic[d]) ncell_[d] = static_cast<int>(std::floor(extent[d] / side)) + 1;
            origin_[d] = lo[d];
            stride_[d] = total_cells_;
            total_cells_ *= ncell_[d];
        }
    }

    int cell_coordinate(double xd, int d) const {
        const int c = static_cast<int>(std::floor((xd - origin_[d]) / cell_side_[d]));
        return std::clamp(c, 0, ncell_[d] - 1);
    }

    void sort_into_cells(const std::vector<Vec<D>>& x, const std::vector<double>& h) {
        const int n = static_cast<int>(x.size());
        cell_of_.resize(n);
        cell_start_.assign(total_cells_ + 1, 0);
        for (int i = 0; i < n; ++i) {
            int c = 0;
            for (int d = 0; d < D; ++d) c += stride_[d] * cell_coordinate(x[i][d], d);
            cell_of_[i] = c;
            ++cell_start_[c + 1];
        }
        for (int c = 0; c < total_cells_; ++c) cell_start_[c + 1] += cell_start_[c];
        std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (int i = 0; i < n; ++i) order_[fill[cell_of_[i]]++] = i;
        sorted_x_.resize(n);
        sorted_h_.resize(n);
        for (int s = 0; s < n; ++s) {
            sorted_x_[s] = x[order_[s]];
            sorted_h_[s] = h[order_[s]];
        }
    }

    // Cells along axis d overlapping [xd - reach, xd + reach]: the wrapped cell coordinate
    // and the image shift to add to a neighbour's coordinate (0, or +-L on a periodic axis),
    // each cell at most once.
    struct Cell {
        int index;
        double shift;
    };
    void cells_along(int d, double xd, double reach, bool periodic, double length,
                     std::vector<Cell>& out) const {
        out.clear();
        int a = static_cast<int>(std::floor((xd - reach - origin_[d]) / cell_side_[d]));
        int b = static_cast<int>(std::floor((xd + reach - origin_[d]) / cell_side_[d]));
        if (periodic) {
            if (b - a + 1 >= ncell_[d]) {  // the whole axis: take the nearest image per cell
                const int centre = cell_coordinate(xd, d);
                a = centre - ncell_[d] / 2;
                b = a + ncell_[d] - 1;
            }
            for (int c = a; c <= b; ++c) {
                const int wraps = c >= 0 ? c / ncell_[d] : -((-c + ncell_[d] - 1) / ncell_[d]);
                out.push_back({c - wraps * ncell_[d], wraps * length});
            }
        } else {
            for (int c = std::max(a, 0); c <= std::min(b, ncell_[d] - 1); ++c) out.push_back({c, 0.0});
        }
    }

    template <bool small>
    void gather(int s, const Box<D>& box) {
        const Vec<D>& xi = sorted_x_[s];
        const double hi = sorted_h_[s];
        const Vec<D> length = box.length();
        const double reach = small ? hi + h_cut_ : 2.0 * hi;
        for (int d = 0; d < D; ++d) {
            cells_along(d, xi[d], reach, box.periodic[d], length[d], along_[d]);
        }
        // Odometer over the axes 1..D-1; along axis 0, consecutive cells with the same
        // image shift are one contiguous block of particles.
        std::array<std::size_t, D> k{};
        Vec<D> shift;
        for (;;) {
            int base = 0;
            for (int d = 1; d < D; ++d) {
                base += stride_[d] * along_[d][k[d]].index;
                shift[d] = along_[d][k[d]].shift;
            }
            const auto& run = along_[0];
            std::size_t r = 0;
            while (r < run.size()) {
                std::size_t e = r;
                while (e + 1 < run.size() && run[e + 1].index == run[e].index + 1 &&
                       run[e + 1].shift == run[r].shift) {
                    ++e;
                }
                shift[0] = run[r].shift;
                int begin = cell_start_[base + run[r].index];
                const int end = cell_start_[base + run[e].index + 1];
                if constexpr (small) begin = std::max(begin, s + 1);  // later in cell order only
                if (begin < end) scan<small>(begin, end, s, xi - shift, hi);
                r = e + 1;
            }
            int d = 1;
            for (; d < D; ++d) {
                if (++k[d] < along_[d].size()) break;
                k[d] = 0;
            }
            if (d == D) break;
        }
    }

    // xi_image = x_i minus the image shift of this block: plain differences, no wrapping.
    // Branch-free: every candidate is written, and the count advances only for a pair
    // (the accept test is ~50/50 and would mispredict as a branch). Ties in h are broken
    // by sorted position s, any total order will do.
    template <bool small>
    void scan(int begin, int end, int s, const Vec<D>& xi_image, double hi) {
        if (pair_count_ + (end - begin) > pairs_.size()) {
            pairs_.resize(2 * (pair_count_ + (end - begin)) + 1024);
        }
        Pair* out = pairs_.data();
        std::size_t count = pair_count_;
        const int i = order_[s];
        for (int t = begin; t < end; ++t) {
            const double hj = sorted_h_[t];
            const double reach = hi + hj;
            const double r2 = (xi_image - sorted_x_[t]).squaredNorm();
            // small: only small partners (t > s already); large: small partners, and large
            // ones with a smaller h (ties: later in cell order)
            const bool this_side = small ? hj <= h_cut_
                                         : (hj <= h_cut_ || hj < hi || (hj == hi && t > s));
            out[count] = {i, order_[t]};
            count += (r2 < reach * reach) & this_side;
        }
        pair_count_ = count;
    }

    std::array<int, D> ncell_{}, stride_{};
    Vec<D> origin_, cell_side_;
    int total_cells_ = 0;
    double h_cut_ = 0.0;
    std::vector<int> cell_of_, cell_start_, order_;
    std::vector<Vec<D>> sorted_x_;
    std::vector<double> sorted_h_;
    std::array<std::vector<Cell>, D> along_;
    std::vector<Pair> pairs_;
    std::size_t pair_count_ = 0;
    PairList view_{nullptr, 0};
};

}  // namespace shatter
