// box.hpp -- the domain, open or periodic per axis, with its minimum-image separation; and
// the pairs of particles the neighbour search finds (neighbours.hpp) and every pair loop
// iterates over.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "core/vectors.hpp"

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

}  // namespace shatter
