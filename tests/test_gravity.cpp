// tests/test_gravity.cpp -- self-gravity (gravity.hpp): the softening kernels, direct
// summation against the analytic uniform sphere, momentum conservation, and the tree
// against direct summation (error falls with theta, quadrupole beats monopole, theta -> 0
// is direct summation).
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "physics/gravity.hpp"

using namespace shatter;

namespace {
// N points uniformly in a sphere of radius R (rejection sampling, GSL mt19937, seed 3).
struct Cloud {
    std::vector<Vec<3>> x;
    std::vector<double> m, h;
};

Cloud uniform_sphere(int n, double R, double M, double h) {
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 3);
    Cloud c;
    while (static_cast<int>(c.x.size()) < n) {
        const Vec<3> p(2 * gsl_rng_uniform(rng) - 1, 2 * gsl_rng_uniform(rng) - 1, 2 * gsl_rng_uniform(rng) - 1);
        if (p.squaredNorm() <= 1.0) c.x.push_back(R * p);
    }
    gsl_rng_free(rng);
    c.m.assign(n, M / n);
    c.h.assign(n, h);
    return c;
}

double rms_relative_error(const std::vector<Vec<3>>& a, const std::vector<Vec<3>>& reference) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        sum += (a[i] - reference[i]).squaredNorm() / reference[i].squaredNorm();
    }
    return std::sqrt(sum / static_cast<double>(a.size()));
}
}  // namespace

// The kernel-softened force is minus the derivative of its potential, both continuous,
// and Newtonian from r = 2 eps on.
TEST(Gravity, KernelSofteningIsConsistentAndNewtonianBeyondTwoEps) {
    const double eps = 0.7;
    for (double r = 0.05; r < 2.5; r += 0.05) {
        double f, phi, f1, phi_plus, f2, phi_minus;
        kernel_softened(r, eps, f, phi);
        kernel_softened(r + 1e-6, eps, f1, phi_plus);
        kernel_softened(r - 1e-6, eps, f2, phi_minus);
        EXPECT_NEAR(f, (phi_plus - phi_minus) / 2e-6, 1e-6 * (1.0 + std::abs(f))) << "r = " << r;
        if (r >= 2.0 * eps) {
            EXPECT_NEAR(f, 1.0 / (r * r), 1e-13);
            EXPECT_NEAR(phi, -1.0 / r, 1e-13);
        }
    }
    double f, phi;
    kernel_softened(1e-9, eps, f, phi);
    EXPECT_NEAR(phi, -1.4 / eps, 1e-9);  // finite at the centre
}

// A cubic lattice of spacing dx cut to a sphere of radius R, h = 1.2 dx (as SPH would
// smooth it): random points would add Poisson noise of ~30% to the force at N = 4000.
Cloud lattice_sphere(double dx, double R, double M) {
    Cloud c;
    const int n = static_cast<int>(R / dx) + 1;
    for (int i = -n; i <= n; ++i)
        for (int j = -n; j <= n; ++j)
            for (int k = -n; k <= n; ++k) {
                const Vec<3> p((i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx);
                if (p.norm() <= R) c.x.push_back(p);
            }
    c.m.assign(c.x.size(), M / c.x.size());
    c.h.assign(c.x.size(), 1.2 * dx);
    return c;
}

// Direct summation against the uniform sphere: a = -G M r/R^3 inside, -G M/r^2 outside;
// phi = -G M (3 R^2 - r^2)/(2 R^3) inside, -G M/r outside. Away from the softening scale
// and the lattice surface. Momentum: sum m a = 0 to round-off.
TEST(Gravity, DirectSummationMatchesTheUniformSphere) {
    const double R = 1.0, M = 1.0, G = 1.0;
    const Cloud c = lattice_sphere(0.1, R, M);
    // the radius of the sphere the lattice fills: N dx^3 = (4/3) pi R^3
    const double R_lattice = std::cbrt(3.0 * c.x.size() * 1e-3 / (4.0 * M_PI));
    GravityOptions o;
    o.G = G;
    std::vector<Vec<3>> a;
    std::vector<double> phi;
    direct_gravity<3>(c.x, c.m, c.h, o, a, phi);
    double sum_a = 0.0, sum_phi = 0.0, scale = 0.0;
    int count = 0;
    Vec<3> momentum = Vec<3>::Zero();
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        momentum += c.m[i] * a[i];
        scale += c.m[i] * a[i].norm();
        const double r = c.x[i].norm();
        if (r < 0.3 || r > 0.8) continue;
        const Vec<3> exact = -G * M / std::pow(R_lattice, 3) * c.x[i];
        sum_a += (a[i] - exact).squaredNorm() / exact.squaredNorm();
        const double phi_exact = -G * M * (3 * R_lattice * R_lattice - r * r) / (2 * std::pow(R_lattice, 3));
        sum_phi += std::pow((phi[i] - phi_exact) / phi_exact, 2);
        ++count;
    }
    const double err_a = std::sqrt(sum_a / count), err_phi = std::sqrt(sum_phi / count);
    std::printf("uniform sphere N=%zu: rms relative error a %.3e, phi %.3e (0.3 < r/R < 0.8)\n", c.x.size(),
                err_a, err_phi);
    EXPECT_LT(err_a, 0.01);     // ~3x the measured (make gravity prints it)
    EXPECT_LT(err_phi, 0.01);   // the softening shifts phi by ~ (h/R)^2 / 2
    EXPECT_LT(momentum.norm() / scale, 1e-14);
    // outside: a test mass far away sees a point mass
    Cloud probe = c;
    probe.x.push_back(Vec<3>(3.0, 1.0, -2.0));
    probe.m.push_back(0.0);
    probe.h.push_back(0.12);
    direct_gravity<3>(probe.x, probe.m, probe.h, o, a, phi);
    const double r = probe.x.back().norm();
    EXPECT_NEAR(phi.back(), -G * M / r, 1e-4 * G * M / r);
    EXPECT_NEAR(a.back().norm(), G * M / (r * r), 1e-3 * G * M / (r * r));
}

TEST(Gravity, TreeConvergesToDirectSummation) {
    const Cloud c = uniform_sphere(3000, 1.0, 1.0, 0.02);
    GravityOptions o;
    o.G = 1.0;
    std::vector<Vec<3>> a_direct, a;
    std::vector<double> phi_direct, phi;
    direct_gravity<3>(c.x, c.m, c.h, o, a_direct, phi_direct);
    GravityTree<3> tree;
    double previous = 1.0;
    for (double theta : {1.0, 0.7, 0.5, 0.3}) {
        o.theta = theta;
        o.quadrupole = false;
        tree_gravity<3>(c.x, c.m, c.h, o, a, phi, tree);
        const double mono = rms_relative_error(a, a_direct);
        o.quadrupole = true;
        tree_gravity<3>(c.x, c.m, c.h, o, a, phi, tree);
        const double quad = rms_relative_error(a, a_direct);
        std::printf("tree theta=%.1f: rms relative force error monopole %.3e, quadrupole %.3e\n", theta, mono, quad);
        EXPECT_LT(quad, mono) << "theta " << theta;
        EXPECT_LT(quad, previous) << "theta " << theta;
        previous = quad;
    }
    EXPECT_LT(previous, 1e-3);  // theta = 0.3 with quadrupoles
    o.theta = 1e-6;             // every cell opened: direct summation in another order
    tree_gravity<3>(c.x, c.m, c.h, o, a, phi, tree);
    EXPECT_LT(rms_relative_error(a, a_direct), 1e-13);
    for (std::size_t i = 0; i < phi.size(); ++i) EXPECT_NEAR(phi[i], phi_direct[i], 1e-12 * std::abs(phi_direct[i]));
}

TEST(Gravity, PlummerSofteningAndTwoDimensionalTree) {
    // Plummer: the pair law
    GravityOptions o;
    o.G = 1.0;
    o.softening = Softening::plummer;
    o.epsilon = 0.1;
    const SoftenedPair s = softened_pair(0.3, 0.0, o);
    EXPECT_NEAR(s.force_over_r, 1.0 / std::pow(0.09 + 0.01, 1.5), 1e-12);
    EXPECT_NEAR(s.potential, -1.0 / std::sqrt(0.1), 1e-12);
    // a quadtree on points in a plane agrees with direct summation at theta -> 0
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 5);
    std::vector<Vec<2>> x(500);
    for (auto& p : x) p = Vec<2>(gsl_rng_uniform(rng), gsl_rng_uniform(rng));
    gsl_rng_free(rng);
    const std::vector<double> m(500, 1e-3), h(500, 0.01);
    o.softening = Softening::kernel;
    std::vector<Vec<2>> a_direct, a;
    std::vector<double> phi_direct, phi;
    direct_gravity<2>(x, m, h, o, a_direct, phi_direct);
    GravityTree<2> tree;
    o.theta = 1e-6;
    tree_gravity<2>(x, m, h, o, a, phi, tree);
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, (a[i] - a_direct[i]).norm() / a_direct[i].norm());
    EXPECT_LT(worst, 1e-12);
    o.theta = 0.5;
    tree_gravity<2>(x, m, h, o, a, phi, tree);
    double sum = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) sum += (a[i] - a_direct[i]).squaredNorm() / a_direct[i].squaredNorm();
    std::printf("quadtree theta=0.5: rms relative force error %.3e\n", std::sqrt(sum / x.size()));
    EXPECT_LT(std::sqrt(sum / x.size()), 1e-2);
}

// The group walk (a shared interaction list per group of up to group_size particles, the
// opening test at the group's nearest point) against the walk per particle at the same
// theta: as accurate or more (its test is stricter for every particle), the same sum as
// direct summation when every cell is opened, with Plummer softening and monopoles too.
TEST(Gravity, GroupWalkIsAtLeastAsAccurateAsTheWalkPerParticle) {
    const Cloud c = uniform_sphere(4000, 1.0, 1.0, 0.06);
    GravityOptions o;
    o.G = 1.0;
    std::vector<Vec<3>> a_direct, a;
    std::vector<double> phi_direct, phi;
    GravityTree<3> tree;
    for (Softening softening : {Softening::kernel, Softening::plummer}) {
        o.softening = softening;
        o.epsilon = 0.05;
        direct_gravity<3>(c.x, c.m, c.h, o, a_direct, phi_direct);
        for (bool quadrupole : {true, false}) {
            o.quadrupole = quadrupole;
            for (double theta : {0.5, 0.8}) {
                o.theta = theta;
                o.group_size = 0;
                tree_gravity<3>(c.x, c.m, c.h, o, a, phi, tree);
                const double per_particle = rms_relative_error(a, a_direct);
                o.group_size = 64;
                tree_gravity<3>(c.x, c.m, c.h, o, a, phi, tree);
                const double group = rms_relative_error(a, a_direct);
                std::printf("%s %s theta=%.1f: rms force error per particle %.3e, group walk %.3e\n",
                            softening == Softening::kernel ? "kernel" : "plummer",
                            quadrupole ? "quadrupole" : "monopole", theta, per_particle, group);
                EXPECT_LT(group, per_particle);
                EXPECT_GT(group, 0.2 * per_particle);  // still an approximation, not direct summation
            }
        }
        o.quadrupole = true;
        o.theta = 1e-6;
        tree_gravity<3>(c.x, c.m, c.h, o, a, phi, tree);
        EXPECT_LT(rms_relative_error(a, a_direct), 1e-13);
        for (std::size_t i = 0; i < phi.size(); ++i) EXPECT_NEAR(phi[i], phi_direct[i], 1e-12 * std::abs(phi_direct[i]));
    }
}

// (G5)-(G6): zeta_i = (1/m_i) dW/dh_i, against a central difference of W = (1/2) sum m phi
// in h_i, by direct summation and the tree (whose softened pairs are all summed directly).
TEST(Gravity, ZetaIsTheDerivativeOfWWithRespectToH) {
    Cloud c = uniform_sphere(600, 1.0, 1.0, 0.0);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 8);
    for (double& h : c.h) h = 0.1 + 0.1 * gsl_rng_uniform(rng);  // unequal: eps_ij = (h_i + h_j)/2
    gsl_rng_free(rng);
    GravityOptions o;
    o.G = 1.0;
    std::vector<Vec<3>> a;
    std::vector<double> phi, zeta, zeta_tree;
    const auto W = [&](const Cloud& cloud) {
        direct_gravity<3>(cloud.x, cloud.m, cloud.h, o, a, phi);
        double sum = 0.0;
        for (std::size_t i = 0; i < phi.size(); ++i) sum += 0.5 * cloud.m[i] * phi[i];
        return sum;
    };
    direct_gravity<3>(c.x, c.m, c.h, o, a, phi, &zeta);
    GravityTree<3> tree;
    tree_gravity<3>(c.x, c.m, c.h, o, a, phi, tree, &zeta_tree);
    double largest = 0.0;
    for (int i : {0, 17, 123, 599}) {
        const double dh = 1e-5;
        Cloud plus = c, minus = c;
        plus.h[i] += dh;
        minus.h[i] -= dh;
        const double dW_dh = (W(plus) - W(minus)) / (2.0 * dh);
        EXPECT_NEAR(c.m[i] * zeta[i], dW_dh, 1e-6 * std::abs(dW_dh)) << "particle " << i;
        EXPECT_NEAR(zeta_tree[i], zeta[i], 1e-12 * std::abs(zeta[i])) << "particle " << i;
        largest = std::max(largest, std::abs(dW_dh));
    }
    EXPECT_GT(largest, 0.0);
    o.softening = Softening::plummer;  // a fixed softening has no h-terms
    o.epsilon = 0.1;
    direct_gravity<3>(c.x, c.m, c.h, o, a, phi, &zeta);
    for (double z : zeta) EXPECT_EQ(z, 0.0);
}
