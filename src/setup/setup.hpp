// setup.hpp -- the initial conditions several problems share: lattices filling a box or a
// ball, their random perturbation, particles of uniform density placed on them, a
// periodic box, and energy deposited at a point.
//
// Lattice points are the centres of the cubes of side dx that tile the region, so a
// lattice of n^D points in a box of side n dx touches no wall and a periodic box closes
// on itself. A particle on a lattice of spacing dx and density rho carries m = rho dx^D.
// Box (box.hpp): lo and hi matter only on periodic axes; an open axis extends to
// infinity whatever lo and hi say, so a problem with open boundaries leaves the Box as it
// is constructed.
// Random numbers: GSL mt19937 with the seed given, and the seed is printed.
#pragma once

#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "core/kernels.hpp"
#include "core/neighbours.hpp"
#include "core/particles.hpp"
#include "core/vectors.hpp"

namespace shatter {

// Lattice points (cube centres, spacing dx) filling [lo, lo + n dx) along each axis.
template <int D>
std::vector<Vec<D>> cubic_lattice(const Vec<D>& lo, const std::array<long, D>& n, double dx) {
    long total = 1;
    for (int d = 0; d < D; ++d) total *= n[d];
    std::vector<Vec<D>> x(static_cast<std::size_t>(total));
    for (long k = 0; k < total; ++k) {
        long rest = k;
        for (int d = 0; d < D; ++d) {
            x[k][d] = lo[d] + (static_cast<double>(rest % n[d]) + 0.5) * dx;
            rest /= n[d];
        }
    }
    return x;
}

// The same lattice, n points per side of the cube [lo, lo + n dx)^D.
template <int D>
std::vector<Vec<D>> cubic_lattice(double lo, long n, double dx) {
    std::array<long, D> counts;
    counts.fill(n);
    return cubic_lattice<D>(Vec<D>::Constant(lo), counts, dx);
}

// Lattice points of spacing dx with r_in <= |x - centre| < r_out: a ball, or a shell.
template <int D>
std::vector<Vec<D>> lattice_ball(double r_out, double dx, double r_in = 0.0,
                                 const Vec<D>& centre = Vec<D>::Zero()) {
    const long n = 2 * static_cast<long>(std::ceil(r_out / dx));
    std::vector<Vec<D>> ball;
    for (const Vec<D>& x : cubic_lattice<D>(-0.5 * n * dx, n, dx)) {
        const double r = x.norm();
        if (r >= r_in && r < r_out) ball.push_back(centre + x);
    }
    return ball;
}

// Displaces every point by an independent uniform amount in [-amplitude dx, amplitude dx]
// per axis (GSL mt19937, seeded; the seed is printed with the problem's name).
template <int D>
void perturb_lattice(std::vector<Vec<D>>& x, double amplitude, double dx, unsigned long seed,
                     const char* problem) {
    if (!(amplitude > 0.0)) return;
    std::printf("%s: lattice perturbed by +-%g dx, GSL mt19937 seed %lu\n", problem, amplitude, seed);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, seed);
    for (Vec<D>& point : x) {
        for (int d = 0; d < D; ++d) point[d] += amplitude * dx * (2.0 * gsl_rng_uniform(rng) - 1.0);
    }
    gsl_rng_free(rng);
}

// Particles of a scene, of density rho and specific energy u on lattice points of spacing dx,
// at rest.
template <int D>
Particles<D> uniform_particles(const Scene& scene, const std::vector<Vec<D>>& x, double dx, double rho, double u) {
    Particles<D> p(scene);
    p.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        p.x[i] = x[i];
        p.m[i] = rho * std::pow(dx, D);
        p.rho[i] = rho;
        p.u[i] = u;
    }
    return p;
}

// A target and a projectile, both lattice balls: the target of radius R and spacing dx at
// the origin, at rest, density rho (flaw body 0); the projectile of radius r_p on a lattice
// of spacing projectile_dx if given, else min(dx, r_p/2) (at least two spacings to its
// radius), centred at `start`, its
// particles sharing the mass m_p at density rho_p, moving at v (flaw body -1: no flaws;
// material 1 in a scene of several). The projectile's particles follow the target's.
template <int D>
struct ImpactSetup {
    Particles<D> p;
    std::size_t n_target = 0;
    std::vector<int> body;  // for damage.hpp assign_weibull_flaws
};

template <int D>
ImpactSetup<D> impact_particles(const Scene& scene, double R, double dx, double rho, double r_p, double m_p,
                                double rho_p, const Vec<D>& start, const Vec<D>& v, double projectile_dx = 0.0) {
    ImpactSetup<D> s;
    std::vector<Vec<D>> x = lattice_ball<D>(R, dx);
    s.n_target = x.size();
    const std::vector<Vec<D>> projectile = lattice_ball<D>(r_p, projectile_dx > 0.0 ? projectile_dx : std::min(dx, 0.5 * r_p), 0.0, start);
    x.insert(x.end(), projectile.begin(), projectile.end());
    s.p = uniform_particles<D>(scene, x, dx, rho, 0.0);
    s.body.assign(s.p.size(), 0);
    for (std::size_t i = s.n_target; i < s.p.size(); ++i) {
        s.p.m[i] = m_p / static_cast<double>(projectile.size());
        s.p.rho[i] = rho_p;
        s.p.v[i] = v;
        if (scene.multi_material) s.p.material[i] = 1;
        s.body[i] = -1;
    }
    return s;
}

// The box [lo, hi]^D, periodic on every axis.
template <int D>
Box<D> periodic_box(double lo, double hi) {
    Box<D> box;
    box.lo.setConstant(lo);
    box.hi.setConstant(hi);
    box.periodic.fill(true);
    return box;
}

// Adds the energy E [J] (per length in 2-D) to the particles near `centre`, weighted by the
// cubic-spline kernel of smoothing length h (those within 2h): a point explosion
// resolved over the kernel, the usual SPH start of a blast.
template <int D>
void deposit_energy(Particles<D>& p, double E, double h, const Vec<D>& centre = Vec<D>::Zero()) {
    std::vector<double> weight(p.size());
    double weight_sum = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        weight[i] = CubicSpline<D>::W((p.x[i] - centre).norm(), h);
        weight_sum += weight[i];
    }
    for (std::size_t i = 0; i < p.size(); ++i) p.u[i] += E * weight[i] / (weight_sum * p.m[i]);
}

// The pressure at radius r inside a uniform self-gravitating sphere of radius R and
// density rho in hydrostatic equilibrium, dP/dr = -rho g(r), g = (4 pi/3) G rho r:
//   P(r) = (2 pi/3) G rho^2 (R^2 - r^2)   (0 outside)                                 (L1)
inline double lithostatic_pressure(double r, double R, double rho, double G) {
    return r >= R ? 0.0 : 2.0 * std::numbers::pi / 3.0 * G * rho * rho * (R * R - r * r);
}

// Where an oblique impact starts: the projectile (radius r_p) moves along +x towards a
// target of radius R at the origin, at the impact angle theta from the normal of the
// surface at the first contact (theta = 0: head-on; the convention of Benz & Asphaug 1999
// and Jutzi 2015), so its path passes b = (R + r_p) sin(theta) from the target's centre;
// its centre starts `gap` short of contact along the path.
inline Vec<3> oblique_impact_start(double R, double r_p, double theta, double gap) {
    const double b = (R + r_p) * std::sin(theta);
    return Vec<3>(-(R + r_p) * std::cos(theta) - gap, b, 0.0);
}

}  // namespace shatter
