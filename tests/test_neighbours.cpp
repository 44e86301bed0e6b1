// tests/test_neighbours.cpp -- the cell list finds exactly the brute-force pairs
// (r < h_i + h_j), each once, for random particles with varying h, in 1/2/3 D, in open
// and periodic boxes; and, for individual time steps, exactly those with an active
// particle in them.
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/neighbours.hpp"

using namespace shatter;

template <int D>
void compare_with_brute_force(int n, bool periodic, double h_lo, double h_hi, unsigned long seed) {
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    Box<D> box;
    box.periodic.fill(periodic);
    std::vector<Vec<D>> x(n);
    std::vector<double> h(n);
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < D; ++d) x[i][d] = gsl_rng_uniform(rng);
        h[i] = h_lo + (h_hi - h_lo) * gsl_rng_uniform(rng);
    }
    if (n > 10) h[3] = h[7];  // equal h: the tie-break must still record the pair once
    gsl_rng_free(rng);
    NeighbourSearch<D> search;
    search.build(x, h, box);
    std::set<std::pair<int, int>> found, expected;
    for (const Pair& p : search.pairs()) {
        EXPECT_NE(p.i, p.j);
        EXPECT_TRUE(found.insert(std::minmax(p.i, p.j)).second) << "pair found twice";
    }
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (box.separation(x[i], x[j]).norm() < h[i] + h[j]) expected.insert({i, j});
    EXPECT_EQ(found, expected) << "D=" << D << " periodic=" << periodic << " seed " << seed;
    EXPECT_GT(expected.size(), static_cast<std::size_t>(n));  // the test is not empty
}

TEST(Neighbours, MatchBruteForce1D) {
    compare_with_brute_force<1>(600, false, 0.002, 0.02, 1);
    compare_with_brute_force<1>(600, true, 0.002, 0.03, 2);
}
TEST(Neighbours, MatchBruteForce2D) {
    compare_with_brute_force<2>(1500, false, 0.005, 0.04, 3);
    compare_with_brute_force<2>(1500, true, 0.01, 0.05, 4);
}
TEST(Neighbours, MatchBruteForce3D) {
    compare_with_brute_force<3>(2500, false, 0.02, 0.08, 5);
    compare_with_brute_force<3>(2500, true, 0.02, 0.1, 6);
}
TEST(Neighbours, WidelyVaryingSmoothingLength) {
    compare_with_brute_force<2>(1500, false, 0.002, 0.12, 7);  // h_max / h_min = 60
}
// build_active(): exactly the brute-force pairs that have an active particle, each once,
// with active particles scattered (a fraction `share`) or clustered in a ball (a shock),
// h varying 20x so that large partners beyond an active particle's own reach occur.
template <int D>
void active_pairs_match_brute_force(int n, bool periodic, double share, bool clustered, unsigned long seed) {
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    Box<D> box;
    box.periodic.fill(periodic);
    std::vector<Vec<D>> x(n);
    std::vector<double> h(n);
    std::vector<char> active(n);
    const double h_lo = 0.1 * std::pow(1.0 / n, 1.0 / D), h_hi = 20.0 * h_lo;
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < D; ++d) x[i][d] = gsl_rng_uniform(rng);
        h[i] = h_lo + (h_hi - h_lo) * std::pow(gsl_rng_uniform(rng), 3.0);  // mostly small, a tail of large
        active[i] = clustered ? (x[i] - Vec<D>::Constant(0.5)).norm() < share : gsl_rng_uniform(rng) < share;
    }
    gsl_rng_free(rng);
    NeighbourSearch<D> search;
    search.build_active(x, h, box, active);
    std::set<std::pair<int, int>> found, expected;
    for (const Pair& p : search.pairs()) {
        EXPECT_NE(p.i, p.j);
        EXPECT_TRUE(found.insert(std::minmax(p.i, p.j)).second) << "pair found twice";
    }
    std::size_t beyond_reach = 0;  // pairs an active particle's own reach misses
    const double h_cut = [&] { std::vector<double> s(h); std::nth_element(s.begin(), s.begin() + (9 * n) / 10, s.end()); return s[(9 * n) / 10]; }();
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            const double r = box.separation(x[i], x[j]).norm();
            if (r < h[i] + h[j] && (active[i] || active[j])) {
                expected.insert({i, j});
                beyond_reach += (active[i] && r >= h[i] + std::max(h_cut, h[i])) ||
                                (active[j] && r >= h[j] + std::max(h_cut, h[j]));
            }
        }
    EXPECT_EQ(found, expected) << "D=" << D << " periodic=" << periodic << " seed " << seed;
    EXPECT_GT(expected.size(), static_cast<std::size_t>(n * share));  // the test is not empty
    EXPECT_GT(beyond_reach, 0u);  // and it has pairs only the large inactive particles' pass finds
}

TEST(Neighbours, ActivePairsMatchBruteForce) {
    active_pairs_match_brute_force<2>(3000, false, 0.05, false, 11);
    active_pairs_match_brute_force<2>(3000, true, 0.5, false, 12);
    active_pairs_match_brute_force<3>(3000, false, 0.2, true, 13);
    active_pairs_match_brute_force<3>(3000, true, 0.3, true, 14);
    active_pairs_match_brute_force<1>(800, false, 0.1, false, 15);
}

TEST(Neighbours, PeriodicBoxTooSmallIsAnError) {
    Box<1> box;
    box.periodic.fill(true);
    std::vector<Vec<1>> x = {Vec<1>(0.1), Vec<1>(0.5)};
    NeighbourSearch<1> search;
    EXPECT_THROW(search.build(x, {0.3, 0.3}, box), std::runtime_error);
}

// Far ejecta: a cloud of 1e4 particles in a unit sphere, with 1% of them -- two fragments
// of 50 neighbouring particles each -- carried to 100 and 1e4 cloud radii, and a third to
// 1e8 (beyond the 2^20 cells a sparse axis can count: there cells merge). The cells stay
// set by h (the grid turns sparse) and the pairs are exactly the brute-force ones, the
// fragments' own pairs included; again with a smaller cloud in the same search object; also
// with a periodic axis beside the open ones, in 2-D.
template <int D>
void far_fragments_match_brute_force(int n, bool first_axis_periodic, NeighbourSearch<D>& search) {
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 21);
    Box<D> box;
    box.lo = Vec<D>::Constant(-1.0);
    box.hi = Vec<D>::Constant(1.0);
    box.periodic[0] = first_axis_periodic;
    std::vector<Vec<D>> x;
    while (static_cast<int>(x.size()) < n) {
        Vec<D> p;
        for (int d = 0; d < D; ++d) p[d] = 2.0 * gsl_rng_uniform(rng) - 1.0;
        if (p.norm() < 1.0) x.push_back(p);
    }
    const double spacing = std::pow(1.0 / n, 1.0 / D);
    std::vector<double> h(n);
    for (double& hi : h) hi = spacing * (1.0 + 0.6 * gsl_rng_uniform(rng));
    gsl_rng_free(rng);
    // the fragments: the 50 particles nearest to two points, moved along the open axes
    for (double distance : {100.0, 1e4, 1e8}) {
        const Vec<D> centre = Vec<D>::Constant(distance == 100.0 ? 0.5 : distance == 1e4 ? -0.5 : 0.0) / std::sqrt(double(D));
        std::vector<int> nearest(n);
        for (int i = 0; i < n; ++i) nearest[i] = i;
        std::partial_sort(nearest.begin(), nearest.begin() + 50, nearest.end(),
                          [&](int a, int b) { return (x[a] - centre).norm() < (x[b] - centre).norm(); });
        Vec<D> shift = Vec<D>::Constant(distance / std::sqrt(double(D - first_axis_periodic)));
        if (first_axis_periodic) shift[0] = 0.0;
        for (int k = 0; k < 50; ++k) x[nearest[k]] += shift;
    }
    search.build(x, h, box);
    std::set<std::pair<int, int>> found, expected;
    for (const Pair& p : search.pairs()) EXPECT_TRUE(found.insert(std::minmax(p.i, p.j)).second) << "pair found twice";
    std::size_t far_pairs = 0;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
            if (box.separation(x[i], x[j]).norm() < h[i] + h[j]) {
                expected.insert({i, j});
                far_pairs += x[i].norm() > 50.0;
            }
    EXPECT_EQ(found, expected) << "D=" << D;
    EXPECT_GT(far_pairs, 100u);  // the fragments keep their own pairs
    EXPECT_GT(expected.size(), static_cast<std::size_t>(2 * n));
}

TEST(Neighbours, FarFragmentsMatchBruteForce) {
    NeighbourSearch<3> search;  // used again on a smaller cloud: nothing of the first build may remain
    far_fragments_match_brute_force<3>(10000, false, search);
    far_fragments_match_brute_force<3>(3000, false, search);
    NeighbourSearch<2> plane;
    far_fragments_match_brute_force<2>(4000, true, plane);
}
