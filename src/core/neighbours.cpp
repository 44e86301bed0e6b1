// neighbours.cpp -- the cell-linked-list neighbour search of neighbours.hpp (the algorithm is
// described there), compiled once for 1, 2 and 3 dimensions into the library.
#include "core/neighbours.hpp"

namespace shatter {

// Finds all pairs with r_ij < h_i + h_j.
template <int D>
void NeighbourSearch<D>::build(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box) {
    build_pairs(x, h, box, [&](int n) {
        for (int s = 0; s < n; ++s) {
            if (sorted_h_[s] <= h_cut_) gather<Mode::small>(s, box);
            else gather<Mode::large>(s, box);
        }
    });
}

// Individual time steps: the pairs with r_ij < h_i + h_j that have an active particle
// (active[i] = 1) in them, each once, without looking at the pairs of two inactive ones.
template <int D>
void NeighbourSearch<D>::build_active(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box,
                                      const std::vector<char>& active) {
    build_pairs(x, h, box, [&](int n) {
        active_before_.resize(n + 1);
        active_before_[0] = 0;
        Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (int s = 0; s < n; ++s) {
            const bool a = active[order_[s]] != 0;
            active_before_[s + 1] = active_before_[s] + a;
            if (a) lo = lo.cwiseMin(sorted_x_[s]), hi = hi.cwiseMax(sorted_x_[s]);
        }
        // a large inactive particle farther than 2h from the active ones' bounding box
        // (open axes) has no active partner
        const auto near_active = [&](int s) {
            for (int d = 0; d < D; ++d) {
                if (box.periodic[d]) continue;
                const double reach = 2.0 * sorted_h_[s];
                if (sorted_x_[s][d] + reach < lo[d] || sorted_x_[s][d] - reach > hi[d]) return false;
            }
            return true;
        };
        for (int s = 0; s < n; ++s) {
            if (active[order_[s]]) gather<Mode::active>(s, box);
            else if (sorted_h_[s] > h_cut_ && near_active(s)) gather<Mode::large_inactive>(s, box);
        }
    });
}

// The cells and the sort, then gather_all(n) emits the pairs.
template <int D>
template <class GatherAll>
void NeighbourSearch<D>::build_pairs(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box,
                                     GatherAll&& gather_all) {
    const int n = static_cast<int>(x.size());
    pair_count_ = 0;
    order_.resize(n);
    if (n > 0) {
        set_up_grid(x, h, box);
        sort_into_cells(x, h);
        gather_all(n);
    }
    view_ = {pairs_.data(), pair_count_};
}

template <int D>
void NeighbourSearch<D>::set_up_grid(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Box<D>& box) {
    const std::size_t n = x.size();
    std::vector<double> hs(h);
    std::nth_element(hs.begin(), hs.begin() + (9 * n) / 10, hs.end());
    h_cut_ = hs[(9 * n) / 10];
    std::nth_element(hs.begin(), hs.begin() + n / 2, hs.end());
    const double side = 1.5 * hs[n / 2];  // measured: 1.4-2x the median h is fastest
    const double h_max = *std::max_element(h.begin(), h.end());
    if (!(side > 0.0) || !std::isfinite(h_max)) {
        throw std::runtime_error("neighbour search: smoothing lengths must be positive and finite");
    }
    Vec<D> lo, extent;
    grid_extent(x, h_max, box, lo, extent);
    double dense_cells = 1.0;
    for (int d = 0; d < D; ++d) {
        box_periodic_[d] = box.periodic[d];
        ncell_[d] = static_cast<int>(std::max(1.0, std::floor(extent[d] / side)));
        cell_side_[d] = box.periodic[d] ? extent[d] / ncell_[d] : side;
        origin_[d] = lo[d];
        dense_cells *= box.periodic[d] ? ncell_[d] : std::floor(extent[d] / side) + 1.0;
    }
    // Dense while the bounding box holds at most ~4 cells per particle, else sparse.
    sparse_ = dense_cells > 4.0 * static_cast<double>(n) + 64.0;
    if (sparse_) {  // coordinates from the lowest particle if they fit the bound, else
        bound_ = (1LL << (key_bits - 1)) - 1;  // about the median particle
        std::vector<double> along(n);
        for (int d = 0; d < D; ++d) {
            if (box.periodic[d] || extent[d] / side < static_cast<double>(bound_)) continue;
            for (std::size_t i = 0; i < n; ++i) along[i] = x[i][d];
            std::nth_element(along.begin(), along.begin() + n / 2, along.end());
            origin_[d] = along[n / 2];
        }
        return;
    }
    bound_ = static_cast<long long>(coordinate_bound);
    total_cells_ = 1;
    for (int d = 0; d < D; ++d) {
        if (!box.periodic[d]) ncell_[d] = static_cast<int>(std::floor(extent[d] / side)) + 1;
        stride_[d] = total_cells_;
        total_cells_ *= ncell_[d];
    }
}

// The grid's lower corner and extent per axis: the box on a periodic axis (which must hold the
// kernel diameter 4 h_max), the particles' bounding box on an open one.
template <int D>
void NeighbourSearch<D>::grid_extent(const std::vector<Vec<D>>& x, double h_max, const Box<D>& box, Vec<D>& lo,
                                     Vec<D>& extent) {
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
}

// The integer cell coordinate along axis d: in [0, ncell) on a periodic axis; on an open one
// from the lowest particle, or the median one within +-bound_ (neighbours.hpp).
template <int D>
long long NeighbourSearch<D>::cell_coordinate(double xd, int d) const {
    const long long c = unwrapped_coordinate(xd, d);
    return box_periodic_[d] ? std::clamp(c, 0LL, static_cast<long long>(ncell_[d] - 1)) : c;
}

// The same before a periodic axis is folded into [0, ncell) (what the search's reach needs).
template <int D>
long long NeighbourSearch<D>::unwrapped_coordinate(double xd, int d) const {
    const double bound = static_cast<double>(bound_);
    return static_cast<long long>(std::clamp(std::floor((xd - origin_[d]) / cell_side_[d]), -bound, bound));
}

template <int D>
std::uint64_t NeighbourSearch<D>::packed(const CellKey& key) const {
    std::uint64_t k = 0;
    for (int a = 0; a < D; ++a) k = (k << key_bits) | static_cast<std::uint64_t>(key[a] + bound_ + 1);
    return k;
}

template <int D>
auto NeighbourSearch<D>::key_of(const Vec<D>& x) const -> CellKey {
    CellKey key;
    for (int d = 0; d < D; ++d) key[D - 1 - d] = cell_coordinate(x[d], d);
    return key;
}

template <int D>
long long NeighbourSearch<D>::dense_index(const CellKey& key) const {
    long long c = 0;
    for (int d = 0; d < D; ++d) c += stride_[d] * key[D - 1 - d];
    return c;
}

// Particles sorted by (cell, index): a counting sort over the dense grid, or a radix sort by
// packed key and the list of the occupied cells with where each begins.
template <int D>
void NeighbourSearch<D>::sort_into_cells(const std::vector<Vec<D>>& x, const std::vector<double>& h) {
    const int n = static_cast<int>(x.size());
    keys_.resize(n);
    for (int i = 0; i < n; ++i) keys_[i] = key_of(x[i]);
    if (sparse_) sort_sparse(n);
    else sort_dense(n);
    sorted_x_.resize(n);
    sorted_h_.resize(n);
    for (int s = 0; s < n; ++s) {
        sorted_x_[s] = x[order_[s]];
        sorted_h_[s] = h[order_[s]];
    }
}

template <int D>
void NeighbourSearch<D>::sort_dense(int n) {
    cell_begin_.assign(total_cells_ + 1, 0);
    for (int i = 0; i < n; ++i) ++cell_begin_[dense_index(keys_[i]) + 1];
    for (int c = 0; c < total_cells_; ++c) cell_begin_[c + 1] += cell_begin_[c];
    std::vector<int> fill(cell_begin_.begin(), cell_begin_.end() - 1);
    for (int i = 0; i < n; ++i) order_[fill[dense_index(keys_[i])]++] = i;
    for (int d = 0; d < D; ++d) lowest_[d] = 0, highest_[d] = ncell_[d] - 1;
}

// A stable LSD radix sort of (packed key, index) pairs, 16 bits a pass, a pass skipped where
// every key has the same digit: O(N).
template <int D>
void NeighbourSearch<D>::radix_sort(std::vector<std::pair<std::uint64_t, int>>& a,
                                    std::vector<std::pair<std::uint64_t, int>>& scratch) {
    scratch.resize(a.size());
    std::vector<std::size_t> count(1 << 16);
    for (int shift = 0; shift < 64; shift += 16) {
        std::fill(count.begin(), count.end(), 0);
        for (const auto& e : a) ++count[(e.first >> shift) & 0xFFFF];
        if (count[(a.front().first >> shift) & 0xFFFF] == a.size()) continue;  // one digit for all
        std::size_t start = 0;
        for (std::size_t& c : count) start += std::exchange(c, start);
        for (const auto& e : a) scratch[count[(e.first >> shift) & 0xFFFF]++] = e;
        a.swap(scratch);
    }
}

template <int D>
void NeighbourSearch<D>::sort_sparse(int n) {
    std::vector<std::pair<std::uint64_t, int>>& sorted = sort_pairs_;
    sorted.resize(n);
    for (int i = 0; i < n; ++i) sorted[i] = {packed(keys_[i]), i};
    radix_sort(sorted, sort_scratch_);
    cells_.clear();
    cell_begin_.clear();
    for (int s = 0; s < n; ++s) {
        order_[s] = sorted[s].second;
        if (s == 0 || sorted[s].first != cells_.back()) {
            cells_.push_back(sorted[s].first);
            cell_begin_.push_back(s);
        }
    }
    cell_begin_.push_back(n);
    fingers_.fill(Finger{});  // the memo of run_block holds positions in the old list
    for (int d = 0; d < D; ++d) lowest_[d] = highest_[d] = keys_[0][D - 1 - d];
    for (const CellKey& key : keys_) {  // the occupied range along each axis
        for (int d = 0; d < D; ++d) {
            lowest_[d] = std::min(lowest_[d], key[D - 1 - d]);
            highest_[d] = std::max(highest_[d], key[D - 1 - d]);
        }
    }
}

// The particles of the cells from (a, row) to (b, row) along x -- key holds a and the row --
// as one block [begin, end) of the sorted particles (empty if none is occupied): two look-ups
// in the dense grid, a search in the sparse list.
template <int D>
auto NeighbourSearch<D>::run_block(CellKey key, long long b) const -> std::pair<int, int> {
    if (!sparse_) {
        const long long first = dense_index(key);
        return {cell_begin_[first], cell_begin_[first + (b - key[D - 1]) + 1]};
    }
    const std::uint64_t first_key = packed(key);
    key[D - 1] = b;
    const std::uint64_t last_key = packed(key);
    // consecutive particles (in cell order) ask for nearly the same cells of a row: the
    // search starts from where this row's last one ended (a direct-mapped memo by row)
    const std::uint64_t row = first_key >> key_bits;
    Finger& memo = fingers_[(row * 0x9E3779B97F4A7C15ULL) >> 58];  // Fibonacci hashing, 64 slots
    const std::size_t start = memo.row == row ? memo.at : cells_.size() / 2;
    const std::size_t first = search_from(start, first_key);
    memo = {row, first};
    std::size_t last = first;
    while (last < cells_.size() && cells_[last] <= last_key) ++last;
    return {cell_begin_[first], cell_begin_[last]};
}

// The first occupied cell not below q, by galloping from position `finger`: O(log of the
// distance), one or two steps when the answer is near.
template <int D>
std::size_t NeighbourSearch<D>::search_from(std::size_t finger, std::uint64_t q) const {
    const std::size_t n = cells_.size();
    finger = std::min(finger, n);  // any start gives the answer; a near one, quickly
    const auto at = [&](std::size_t lo, std::size_t hi) {
        return static_cast<std::size_t>(std::lower_bound(cells_.begin() + lo, cells_.begin() + hi, q) - cells_.begin());
    };
    if (finger < n && cells_[finger] < q) {  // the answer lies after the finger
        std::size_t lo = finger + 1, step = 1, hi = std::min(finger + step, n);
        while (hi < n && cells_[hi] < q) lo = hi + 1, step *= 2, hi = std::min(finger + step, n);
        return at(lo, hi);
    }
    if (finger == 0 || cells_[finger - 1] < q) return finger;  // the answer is the finger
    std::size_t hi = finger - 1, step = 1, lo = hi >= step ? hi - step : 0;  // before it
    while (lo > 0 && cells_[lo] >= q) hi = lo, step *= 2, lo = hi >= step ? hi - step : 0;
    return at(lo, hi + 1);
}

template <int D>
void NeighbourSearch<D>::cells_along(int d, double xd, double reach, bool periodic, double length,
                                     std::vector<Cell>& out) const {
    out.clear();
    long long a = unwrapped_coordinate(xd - reach, d), b = unwrapped_coordinate(xd + reach, d);
    if (periodic) {
        const long long n = ncell_[d];
        if (b - a + 1 >= n) {  // the whole axis: take the nearest image per cell
            a = cell_coordinate(xd, d) - n / 2;
            b = a + n - 1;
        }
        for (long long c = a; c <= b; ++c) {
            const long long wraps = c >= 0 ? c / n : -((-c + n - 1) / n);
            out.push_back({c - wraps * n, static_cast<double>(wraps) * length});
        }
    } else {
        for (long long c = std::max(a, lowest_[d]); c <= std::min(b, highest_[d]); ++c) out.push_back({c, 0.0});
    }
}

template <int D>
template <typename NeighbourSearch<D>::Mode mode>
void NeighbourSearch<D>::gather(int s, const Box<D>& box) {
    const Vec<D>& xi = sorted_x_[s];
    const double hi = sorted_h_[s];
    const Vec<D> length = box.length();
    const double reach = mode == Mode::small ? hi + h_cut_ : mode == Mode::active ? active_reach(hi) : 2.0 * hi;
    for (int d = 0; d < D; ++d) {
        cells_along(d, xi[d], reach, box.periodic[d], length[d], along_[d]);
    }
    // Odometer over the axes 1..D-1; along axis 0, consecutive cells with the same
    // image shift are one contiguous block of particles.
    for (int d = 0; d < D; ++d) {
        if (along_[d].empty()) return;  // the sphere misses every occupied cell
    }
    std::array<std::size_t, D> k{};
    Vec<D> shift;
    CellKey row;
    for (;;) {
        for (int d = 1; d < D; ++d) {
            row[D - 1 - d] = along_[d][k[d]].index;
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
            row[D - 1] = run[r].index;
            auto [begin, end] = run_block(row, run[e].index);
            if constexpr (mode == Mode::small) begin = std::max(begin, s + 1);  // later in cell order only
            if constexpr (mode == Mode::large_inactive) {  // no active partner in the block
                if (active_before_[end] == active_before_[begin]) begin = end;
            }
            if (begin < end) scan<mode>(begin, end, s, xi - shift, hi);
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
template <int D>
template <typename NeighbourSearch<D>::Mode mode>
void NeighbourSearch<D>::scan(int begin, int end, int s, const Vec<D>& xi_image, double hi) {
    if (pair_count_ + (end - begin) > pairs_.size()) {
        pairs_.resize(2 * (pair_count_ + (end - begin)) + 1024);
    }
    Pair* out = pairs_.data();
    std::size_t count = pair_count_;
    const int i = order_[s];
    const double reach_i = active_reach(hi);
    for (int t = begin; t < end; ++t) {
        const double hj = sorted_h_[t];
        const double reach = hi + hj;
        const double r2 = (xi_image - sorted_x_[t]).squaredNorm();
        bool this_side;
        if constexpr (mode == Mode::small) {  // only small partners (t > s already)
            this_side = hj <= h_cut_;
        } else if constexpr (mode == Mode::large) {  // small ones, and large ones with a smaller h
            this_side = hj <= h_cut_ || hj < hi || (hj == hi && t > s);
        } else {
            const bool t_active = active_before_[t + 1] != active_before_[t];
            const double reach_t = active_reach(hj);
            if constexpr (mode == Mode::active) {  // within my reach; a pair of two active ones once
                this_side = t != s && r2 < reach_i * reach_i &&
                            (!t_active || r2 >= reach_t * reach_t || t > s);
            } else {  // large_inactive: the active partners whose own reach misses me
                this_side = t_active && r2 >= reach_t * reach_t;
            }
        }
        out[count] = {i, order_[t]};
        count += (r2 < reach * reach) & this_side;
    }
    pair_count_ = count;
}

template class NeighbourSearch<1>;
template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

}  // namespace shatter
