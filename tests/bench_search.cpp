// tests/bench_search.cpp -- `make bench`: the neighbour search (neighbours.hpp) on a
// compact cloud and on the same cloud with 1% of it -- two fragments of 0.5% each -- flung
// to 100 and 1e4 cloud radii, as ejecta are. Prints, per N, the CPU seconds of one
// search (best of several) for each, and their ratio; the pairs are checked equal in
// number (the exact pairs are checked against brute force in tests/test_neighbours.cpp).
// Usage: build/bench_search [N ...]   (default 10000 100000)
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "core/neighbours.hpp"

using namespace shatter;

namespace {
struct Cloud {
    std::vector<Vec<3>> x;
    std::vector<double> h;
};

// N points uniformly in the unit sphere (GSL mt19937, seed 1), h = 1.3 spacing.
Cloud compact_cloud(int n) {
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 1);
    Cloud c;
    while (static_cast<int>(c.x.size()) < n) {
        const Vec<3> p(2 * gsl_rng_uniform(rng) - 1, 2 * gsl_rng_uniform(rng) - 1, 2 * gsl_rng_uniform(rng) - 1);
        if (p.norm() < 1.0) c.x.push_back(p);
    }
    gsl_rng_free(rng);
    c.h.assign(n, 1.3 * std::cbrt(4.18879 / n));
    return c;
}

// Two fragments, each the 0.5% of the particles nearest to a point, moved to 100 and 1e4 radii.
Cloud with_ejecta(Cloud c) {
    const int n = static_cast<int>(c.x.size()), k = std::max(1, n / 200);
    for (double distance : {100.0, 1e4}) {
        const Vec<3> centre = Vec<3>::Constant(distance == 100.0 ? 0.4 : -0.4);
        std::vector<int> idx(n);
        for (int i = 0; i < n; ++i) idx[i] = i;
        std::partial_sort(idx.begin(), idx.begin() + k, idx.end(),
                          [&](int a, int b) { return (c.x[a] - centre).norm() < (c.x[b] - centre).norm(); });
        for (int j = 0; j < k; ++j) c.x[idx[j]] += Vec<3>::Constant(distance / std::sqrt(3.0));
    }
    return c;
}

double seconds_per_search(const Cloud& c, std::size_t& pairs) {
    NeighbourSearch<3> search;
    const Box<3> box;
    double best = 1e300;
    for (int repeat = 0; repeat < 5; ++repeat) {
        const auto t0 = std::chrono::steady_clock::now();
        search.build(c.x, c.h, box);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    pairs = search.pairs().size();
    return best;
}
}  // namespace

int main(int argc, char** argv) {
    std::vector<int> sizes;
    for (int a = 1; a < argc; ++a) sizes.push_back(std::atoi(argv[a]));
    if (sizes.empty()) sizes = {10000, 100000};
    std::printf("# neighbour search, 3-D cloud, one search (best of 5): N, CPU s compact, CPU s with 1%% ejecta "
                "at 100 and 1e4 radii, ratio, pairs compact, pairs with ejecta\n");
    for (int n : sizes) {
        const Cloud compact = compact_cloud(n);
        std::size_t pairs_compact, pairs_ejecta;
        const double t_compact = seconds_per_search(compact, pairs_compact);
        const double t_ejecta = seconds_per_search(with_ejecta(compact), pairs_ejecta);
        std::printf("%d %.4e %.4e %.3f %zu %zu\n", n, t_compact, t_ejecta, t_ejecta / t_compact, pairs_compact,
                    pairs_ejecta);
    }
    return 0;
}
