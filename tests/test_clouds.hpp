// tests/test_clouds.hpp -- a random gas cloud (GSL mt19937, seeded) that several tests
// share: positions in the unit cube, random velocities, masses, densities, energies and
// smoothing lengths, with strong shocks and expansions among the pairs.
#pragma once

#include <gsl/gsl_rng.h>

#include <cmath>

#include "core/particles.hpp"
#include "core/scene.hpp"

namespace shatter {

// The cloud's particles are a gas: the default scene, hydrodynamics only.
template <int D>
Particles<D> random_cloud(int n, unsigned long seed) {
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    Particles<D> p;
    p.resize(n);
    const double spacing = std::pow(1.0 / n, 1.0 / D);
    for (int i = 0; i < n; ++i) {
        for (int d = 0; d < D; ++d) {
            p.x[i][d] = gsl_rng_uniform(rng);
            p.v[i][d] = gsl_rng_uniform(rng) - 0.5;
        }
        p.m[i] = (0.5 + gsl_rng_uniform(rng)) / n;
        p.rho[i] = 0.7 + 0.6 * gsl_rng_uniform(rng);
        p.u[i] = 0.5 + gsl_rng_uniform(rng);
        p.h[i] = 1.3 * spacing * (0.8 + 0.4 * gsl_rng_uniform(rng));
    }
    gsl_rng_free(rng);
    return p;
}

}  // namespace shatter
