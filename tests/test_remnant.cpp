// tests/test_remnant.cpp -- the largest remnant by the energy iteration (src/compare/remnant.hpp) on
// constructed cases whose answer is known, the impact energies, and the disruption problem
// (problems/disruption.cpp): a target alone stays at rest, a tiny disruption conserves,
// bad input is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "setup/graded_ball.hpp"
#include "core/kernels.hpp"
#include "compare/remnant.hpp"
#include "setup/setup.hpp"
#include "test_support.hpp"

using namespace shatter;

namespace {

// Particles of a cold lattice ball (G = 1 units): radius R, mass M, at `centre`, moving at v.
struct Cloud {
    std::vector<Vec<3>> x, v;
    std::vector<double> m, h;
    void add_ball(double R, double M, double dx, const Vec<3>& centre, const Vec<3>& velocity) {
        const auto points = lattice_ball<3>(R, dx, 0.0, centre);
        for (const Vec<3>& point : points) {
            x.push_back(point), v.push_back(velocity);
            m.push_back(M / static_cast<double>(points.size())), h.push_back(1.2 * dx);
        }
    }
    void add_particle(const Vec<3>& position, const Vec<3>& velocity, double mass, double h_j) {
        x.push_back(position), v.push_back(velocity), m.push_back(mass), h.push_back(h_j);
    }
    double mass(const std::vector<char>& member) const {
        double M = 0.0;
        for (std::size_t j = 0; j < m.size(); ++j) M += member[j] ? m[j] : 0.0;
        return M;
    }
};

GravityOptions unit_gravity() {
    GravityOptions o;
    o.G = 1.0;
    return o;
}

}  // namespace

// A ball at rest and test particles at 3 radii, each given a speed relative to the ball of
// 0.8 or 1.25 times the escape speed sqrt(2 G M / r) there: the slower are bound (in the
// remnant), the faster not, and the ball is whole. The system moves as a whole at 5 escape
// speeds, so a binding energy not taken in the remnant's frame fails.
TEST(Remnant, ABallKeepsItsSlowParticlesAndLosesItsFastOnes) {
    const double R = 1.0, M = 1.0, dx = 0.2;
    const Vec<3> drift(5.0 * std::sqrt(2.0), 0.0, 0.0);  // 5 escape speeds at the surface
    Cloud c;
    c.add_ball(R, M, dx, Vec<3>::Zero(), drift);
    const std::size_t n_ball = c.m.size();
    std::vector<bool> slow;
    for (double r : {2.0, 3.0, 4.0}) {
        for (double factor : {0.8, 1.25}) {
            const double v_esc = std::sqrt(2.0 * M / r);  // the test particles' mass is negligible
            c.add_particle(Vec<3>(0.0, r, 0.0) * (factor > 1.0 ? 1.0 : -1.0), drift + Vec<3>(0.0, 0.0, factor * v_esc),
                           1e-9, 0.2);
            slow.push_back(factor < 1.0);
        }
    }
    for (const auto& seed : {largest_body_seed<3>(c.x, c.m, 1.5 * dx), std::vector<char>(c.m.size(), 1)}) {
        const Remnant<3> r = largest_remnant<3>(c.x, c.v, c.m, c.h, unit_gravity(), seed);
        EXPECT_TRUE(r.converged);
        for (std::size_t j = 0; j < n_ball; ++j) EXPECT_TRUE(r.member[j]) << "ball particle " << j;
        for (std::size_t k = 0; k < slow.size(); ++k) {
            EXPECT_EQ(r.member[n_ball + k] != 0, slow[k]) << "test particle " << k << (slow[k] ? " (slow)" : " (fast)");
        }
        EXPECT_NEAR(r.velocity[0], drift[0], 1e-9);
    }
}

// Two cold balls (masses 1 and 0.5, radius 1) 6 radii apart, moving apart along their line
// of centres at 1.5 times the escape speed of the pair, sqrt(2 G (M_1 + M_2) / d): the
// remnant is the larger ball alone, from either seed. At 0.5 times the escape speed they are
// bound: the remnant is both.
TEST(Remnant, TwoBallsFlyingApartFasterThanEscapeAreTwoRemnants) {
    const double R = 1.0, dx = 0.25, d = 6.0, M_1 = 1.0, M_2 = 0.5;
    for (double factor : {1.5, 0.5}) {
        const double v_rel = factor * std::sqrt(2.0 * (M_1 + M_2) / d);
        Cloud c;  // each ball moves away from the other; the pair's centre of mass is at rest
        c.add_ball(R, M_1, dx, Vec<3>::Zero(), Vec<3>(-v_rel * M_2 / (M_1 + M_2), 0.0, 0.0));
        const std::size_t n_1 = c.m.size();
        c.add_ball(R, M_2, dx, Vec<3>(d, 0.0, 0.0), Vec<3>(v_rel * M_1 / (M_1 + M_2), 0.0, 0.0));
        std::vector<double> phi_all, remnant_mass = c.m;
        std::vector<Vec<3>> a;
        GravityTree<3> tree;
        tree_gravity<3>(c.x, c.m, c.h, unit_gravity(), a, phi_all, tree);
        for (const auto& seed : {largest_body_seed<3>(c.x, c.m, 1.5 * dx), potential_minimum_seed(phi_all)}) {
            const Remnant<3> r = largest_remnant<3>(c.x, c.v, c.m, c.h, unit_gravity(), seed);
            EXPECT_TRUE(r.converged);
            const double expected = factor > 1.0 ? M_1 : M_1 + M_2;
            EXPECT_NEAR(r.mass, expected, 1e-12) << "v_rel / v_esc = " << factor;
            for (std::size_t j = 0; j < n_1; ++j) ASSERT_TRUE(r.member[j]);
        }
    }
}

// A ball flying apart homologously at 3 escape speeds (v = 3 sqrt(2 G M / R) r / R): no
// particle is bound to another, and the remnant grown from the particle at the potential
// minimum is that particle alone (Benz & Asphaug 1999 keep their seed), not nothing: a
// one-particle seed's own phi_R excludes its mass, so (R1) alone would drop it at once.
TEST(Remnant, TheSeedParticleKeepsItselfWhenNothingIsBound) {
    const double R = 1.0, M = 1.0, dx = 0.2, expansion = 3.0 * std::sqrt(2.0 * M / R) / R;
    Cloud c;
    c.add_ball(R, M, dx, Vec<3>::Zero(), Vec<3>::Zero());
    for (std::size_t j = 0; j < c.x.size(); ++j) c.v[j] = expansion * c.x[j];
    std::vector<double> phi_all;
    std::vector<Vec<3>> a;
    GravityTree<3> tree;
    tree_gravity<3>(c.x, c.m, c.h, unit_gravity(), a, phi_all, tree);
    const std::vector<char> seed = potential_minimum_seed(phi_all);
    const std::size_t seed_particle = static_cast<std::size_t>(std::find(seed.begin(), seed.end(), 1) - seed.begin());
    const Remnant<3> r = largest_remnant<3>(c.x, c.v, c.m, c.h, unit_gravity(), seed);
    EXPECT_TRUE(r.converged);
    EXPECT_TRUE(r.member[seed_particle]);
    EXPECT_EQ(r.particles, 1);
    EXPECT_DOUBLE_EQ(r.mass, c.m[seed_particle]);
}

// (R3)-(R6) on numbers worked by hand: m_p = 1, M_t = 3, v = 2: Q = 2/3, mu = 3/4,
// Q_R = 0.5 * 0.75 * 4 / 4 = 0.375; M_tot = 4000 pi/3 kg at 1000 kg/m^3 is a ball of 1 m.
TEST(Remnant, ImpactEnergiesAndTheUniversalLaw) {
    EXPECT_DOUBLE_EQ(specific_impact_energy(1.0, 3.0, 2.0), 2.0 / 3.0);
    EXPECT_DOUBLE_EQ(reduced_impact_energy(1.0, 3.0, 2.0), 0.375);
    EXPECT_NEAR(combined_radius(4000.0 * std::numbers::pi / 3.0), 1.0, 1e-15);
    EXPECT_DOUBLE_EQ(universal_law_threshold(1.0, 0.5), 1.0);   // M_lr = M_tot/2 at Q_R = Q*_RD
    EXPECT_DOUBLE_EQ(universal_law_threshold(1.0, 0.75), 2.0);
}

// (L1) and the impact geometry: the centre pressure (2 pi/3) G rho^2 R^2, zero at the
// surface; the projectile touches the target at the angle asked for.
TEST(Remnant, LithostaticPressureAndObliqueStart) {
    EXPECT_DOUBLE_EQ(lithostatic_pressure(0.0, 2.0, 3.0, 0.5), 2.0 * std::numbers::pi / 3.0 * 0.5 * 9.0 * 4.0);
    EXPECT_EQ(lithostatic_pressure(2.0, 2.0, 3.0, 0.5), 0.0);
    const double R = 10.0, r_p = 3.0, theta = 45.0 * std::numbers::pi / 180.0;
    const Vec<3> start = oblique_impact_start(R, r_p, theta, 0.0);
    EXPECT_NEAR(start.norm(), R + r_p, 1e-12);  // in contact
    // the normal at contact is along -start; the path along +x: the angle between them
    EXPECT_NEAR(std::acos(-start[0] / start.norm()), theta, 1e-12);
    EXPECT_NEAR(oblique_impact_start(R, r_p, theta, 1.0)[0], start[0] - 1.0, 1e-12);
}

// The graded ball (graded_ball.hpp G1-G3), off centre and towards an oblique surface point,
// at two gradings and two refinements: its volumes add up to the ball's exactly, every point
// lies inside it, the finest and coarsest volumes are the spacings asked for, no two points
// are much closer than their spacing, neighbouring spacings differ by about the grading,
// and the SPH density sum over the interior (cubic spline, h = 1.3 V^(1/3)) is the density
// to its second-order bias where the spacing grows (graded_ball.hpp). Measured: nearest
// neighbours >= 0.72 of the spacing, spacings within 1 + 1.3 kappa of the neighbours',
// density rms 1.6% (kappa 0.15) and 0.7% (0.1).
TEST(Setup, GradedBallCarriesTheBallsVolumeExactly) {
    struct Variant {
        double dx_fine, kappa, density_rms;
    };
    const double R = 1.0, dx_coarse = 0.125;
    const Vec<3> centre(0.3, -0.2, 0.1), direction(-1.0, 1.0, 0.5);
    for (const Variant& v : {Variant{0.0125, 0.15, 0.04}, Variant{0.04, 0.1, 0.02}}) {
        const GradedBall b = graded_ball(R, centre, direction, v.dx_fine, dx_coarse, v.kappa);
        const std::size_t n = b.x.size();
        double V = 0.0, v_min = 1e300, v_max = 0.0, r_max = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            V += b.volume[i], v_min = std::min(v_min, b.volume[i]), v_max = std::max(v_max, b.volume[i]);
            r_max = std::max(r_max, (b.x[i] - centre).norm());
        }
        EXPECT_NEAR(V / (4.0 / 3.0 * std::numbers::pi * R * R * R), 1.0, 1e-12) << v.dx_fine;
        EXPECT_LT(r_max, R) << v.dx_fine;
        EXPECT_NEAR(v_min / std::pow(v.dx_fine, 3), 1.0, 0.03) << v.dx_fine;
        EXPECT_NEAR(v_max / std::pow(dx_coarse, 3), 1.0, 0.03) << v.dx_fine;
        double closest = 1e300, jump = 0.0, error2 = 0.0, count = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            const double s_i = std::cbrt(b.volume[i]), h_i = 1.3 * s_i;
            double rho = 0.0;
            for (std::size_t j = 0; j < n; ++j) {
                const double r = (b.x[i] - b.x[j]).norm(), s_j = std::cbrt(b.volume[j]);
                if (j != i) closest = std::min(closest, r / s_i);
                if (j != i && r < 1.2 * s_i) jump = std::max(jump, s_j / s_i);
                rho += b.volume[j] * 0.5 * (CubicSpline<3>::W(r, h_i) + CubicSpline<3>::W(r, 1.3 * s_j));
            }
            if ((b.x[i] - centre).norm() < R - 2.5 * h_i) error2 += (rho - 1.0) * (rho - 1.0), count += 1.0;
        }
        EXPECT_GT(closest, 0.6) << v.dx_fine;
        EXPECT_LT(jump, 1.0 + 2.0 * v.kappa) << v.dx_fine;
        EXPECT_LT(std::sqrt(error2 / count), v.density_rms) << v.dx_fine;
        std::printf("graded ball dx_fine %g kappa %g: %zu points, closest %.3f, jump %.3f, density rms %.4f\n",
                    v.dx_fine, v.kappa, n, closest, jump, std::sqrt(error2 / count));
    }
    EXPECT_THROW(graded_ball(R, centre, direction, 0.01, dx_coarse, 0.0), InputError);
}

// The target alone (impact=off) under its own gravity, in the lithostatic state it starts in
// (setup.hpp L1): it stays at rest over 400 s (10 sound crossings), radius and central density
// far inside the 1%: the fluid (case 1) and the porous solid on its crush curve
// (case 3), with gravity at every step, on its own step (the default, gravity_split.hpp) and
// with individual steps inside it. Bands a few times the measured (docs/validation.md); without the
// lithostatic start the fluid's centre is compressed by ~P_c/K ~ 1e-3. The split's impulses
// set the body breathing by Delta^2 g / 8, and the viscosity turns that motion into heat
// every gravity step: its energy drift is that heat, not the single step's round-off.
TEST(Problems, DisruptionTargetAloneStaysAtRest) {
    struct Variant {
        const char* args;
        double energy;  // |energy_drift| bound, of |W|
    };
    for (const char* c : {"1", "3"}) {
        for (const Variant& v : {Variant{"gravity_step=0", 1e-6}, Variant{"", 1.5e-4},
                                 Variant{"timestep=individual", 2e-5}}) {
            const auto r = run_ok("disruption", std::string("case=") + c + " " + v.args +
                                                    " impact=off resolution=6 t_end=400 dt_out=100 out=" +
                                                    fresh_dir("disruption-rest"));
            EXPECT_LT(r.value("radius_change"), 2e-4) << "case " << c << " " << v.args;
            EXPECT_LT(r.value("central_density_change"), c[0] == '1' ? 1e-4 : 1e-3) << "case " << c << " " << v.args;
            EXPECT_LT(std::abs(r.value("energy_drift")), v.energy) << "case " << c << " " << v.args;
        }
    }
}

// The graded target (refine=3 with R_p = 10 km at R_t/dx = 6: spacing 3.3 km at the impact
// site, 16.7 km far from it) at rest under its own gravity, the fluid and the porous solid, as
// the lattice's above: radius, central density and the density at the impact site, over
// 400 s (10 sound crossings). Measured (gravity on its own step): radius 5e-5, centre
// 3.5e-5 / 1.8e-4, site 1.4e-5, energy 3e-7 of |W|.
TEST(Problems, DisruptionGradedTargetStaysAtRest) {
    for (const char* c : {"1", "3"}) {
        const auto r = run_ok("disruption", std::string("case=") + c +
                                                " impact=off refine=3 R_p=1e4 resolution=6 t_end=400 dt_out=100 out=" +
                                                fresh_dir("disruption-graded-rest"));
        EXPECT_LT(r.value("radius_change"), 2e-4) << "case " << c;
        EXPECT_LT(r.value("central_density_change"), c[0] == '1' ? 1e-4 : 1e-3) << "case " << c;
        EXPECT_LT(r.value("site_density_change"), 1e-4) << "case " << c;
        EXPECT_LT(std::abs(r.value("energy_drift")), 2e-6) << "case " << c;
    }
}

// Every particle carries its exact share of the ball's volume (graded_ball.hpp, and the
// stretched lattice): without gravity's compression (G = 1e-20) the target's mass is
// rho_bulk (4 pi/3) R_t^3 to round-off, on the lattice and graded, fluid and porous.
TEST(Problems, DisruptionTargetMassIsTheBallsWithoutCompression) {
    for (const char* c : {"1", "3"}) {
        for (const char* refine : {"refine=0", "refine=3"}) {
            const auto r = run_ok("disruption", std::string("case=") + c + " " + refine +
                                                    " impact=off R_p=1e4 resolution=6 G_newton=1e-20 t_end=1 "
                                                    "dt_out=1 out=" + fresh_dir("disruption-mass"));
            EXPECT_LT(std::abs(r.value("mass_excess")), 1e-12) << "case " << c << " " << refine;
        }
    }
}

// A tiny disruption (2208 particles, 20 s) prints its result line; momentum is conserved to
// round-off (theta = 0: the tree sums every pair, so gravity is antisymmetric; Barnes-Hut at
// theta > 0 is not), the energy, with the gravitational energy, to the integrator's accuracy:
// its drift falls by ~5 (second order: 4) when the Courant factor is halved.
TEST(Problems, TinyDisruptionConserves) {
    double drift[2] = {0.0, 0.0};
    for (const char* c : {"2", "4"}) {
        const auto r = run_ok("disruption", std::string("case=") + c +
                                                " resolution=8 t_end=20 dt_out=10 theta=0 out=" +
                                                fresh_dir("disruption-tiny"));
        EXPECT_LT(r.value("momentum_drift"), 1e-14) << "case " << c;
        EXPECT_LT(std::abs(r.value("energy_drift")), 4e-4) << "case " << c;
        EXPECT_GT(r.value("largest_remnant"), 0.8) << "case " << c;
        // the intact target is one body at either bond: both seeds find the same remnant
        EXPECT_LT(r.value("remnant_seed_spread"), 1e-3) << "case " << c;
        EXPECT_NEAR(r.value("largest_remnant_check"), r.value("largest_remnant"), 1e-3) << "case " << c;
        EXPECT_NEAR(r.value("Q"), 8.86e4, 0.03 * 8.86e4) << "case " << c;  // (27/100)^3 (3 km/s)^2 / 2
        if (c[0] == '2') drift[0] = r.value("energy_drift");
    }
    drift[1] = run_ok("disruption", "case=2 resolution=8 t_end=20 dt_out=10 theta=0 courant=0.15 out=" +
                                        fresh_dir("disruption-tiny")).value("energy_drift");
    EXPECT_GT(std::abs(drift[0] / drift[1]), 3.0);
}

// The intact basalt of Benz & Asphaug 1999 (case 5), with its two yields, on the graded
// target (refine=3, R_p = 10 km at R_t/dx = 8: 3.3 km at the impact site, 4771 particles): a
// tiny disruption conserves momentum to round-off (theta = 0) and energy to the integrator
// (measured 0.9e-5 / 2.2e-5 of E_kin, pressure-dependent / von Mises); Q = (R_p/R_t)^3 v^2/2
// (the projectile carries its exact volume too) to the target's lithostatic compression,
// which is larger than the projectile's (measured -1.5e-4).
TEST(Problems, TinyDisruptionOfBasaltConserves) {
    for (const char* yield : {"pressure", "von_mises"}) {
        const auto r = run_ok("disruption", std::string("case=5 yield=") + yield +
                                                " refine=3 R_p=1e4 resolution=8 t_end=20 dt_out=10 theta=0 out=" +
                                                fresh_dir("disruption-basalt"));
        EXPECT_LT(r.value("momentum_drift"), 1e-14) << yield;
        EXPECT_LT(std::abs(r.value("energy_drift")), 1e-4) << yield;
        EXPECT_NEAR(r.value("Q"), 4500.0, 5e-4 * 4500.0) << yield;
        EXPECT_GT(r.value("largest_remnant"), 0.9) << yield;
    }
}

TEST(Hostile, DisruptionRefusesImpossibleImpacts) {
    expect_rejected("disruption", "R_p=2e5", "R_p < R_t");
    expect_rejected("disruption", "v_impact=0", "impact speed");
    expect_rejected("disruption", "case=5 rho_bulk=2000", "matrix's density");
    expect_rejected("disruption", "refine=3 grading=0", "grading");
    expect_rejected("disruption", "v_impact=-3000", "impact speed");
    expect_rejected("disruption", "angle=90", "[0, 90)");
    expect_rejected("disruption", "angle=-1", "[0, 90)");
    expect_rejected("disruption", "case=6", "case");
    expect_rejected("disruption", "case=rubble", "case");
    // a body whose own gravity would crush it beyond twice its density (a fuzz case once
    // ended in an unbracketed root, exit 1)
    expect_rejected("disruption", "resolution=4 G_newton=0.6", "lithostatic");
    // individual time steps with self-gravity need gravity on its own step (engine.hpp, run())
    expect_rejected("disruption", "resolution=4 timestep=individual gravity_step=0", "gravity on its own step");
}
