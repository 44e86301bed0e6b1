// tests/test_core.cpp -- the core that new modules plug into: the field declarations of
// particles.hpp (what a scene allocates, so that physics left off costs no memory; the
// snapshot columns; the check of the initial state), the signal speed of a solid in the
// Courant step, and rates that do not depend on the order of the particles.
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "run/diagnostics.hpp"
#include "eos/eos.hpp"
#include "sph/hydro.hpp"
#include "time/integrator.hpp"
#include "core/kernels.hpp"
#include "compare/compare.hpp"
#include "setup/setup.hpp"
#include "run/run_checks.hpp"
#include "test_clouds.hpp"

using namespace shatter;

namespace {
const Scene gas;  // hydrodynamics only
const Scene solid{.strength = true};
const Scene granular{.strength = true, .friction = true};
const Scene gravitating{.gravity = GravityModel::tree};
}  // namespace

// Bytes per particle, counted by hand from the declarations: a field of physics that a
// scene leaves off must cost nothing. 3-D gas: id (8), x, v, dv_dt (3 x 24), m, rho,
// drho_dt, u, du_dt, h, P, cs, mu_max (9 x 8) = 152; the normalised gradient adds c_i (8),
// an evolved h its rate (8), the Balsara switch its factor (8).
TEST(Fields, AScenePaysOnlyForWhatItUses) {
    Particles<3> gas;
    gas.resize(10);
    EXPECT_EQ(gas.bytes_per_particle(), 152.0);
    EXPECT_TRUE(gas.S.empty() && gas.damage.empty() && gas.phi.empty() && gas.c_signal.empty());
    EXPECT_TRUE(gas.dh_dt.empty() && gas.grad_norm.empty() && gas.balsara.empty());
    gas.configure({.grad_norm = true});
    EXPECT_EQ(gas.bytes_per_particle(), 160.0);
    gas.configure({.balsara = true, .grad_norm = true, .evolve_h = true});
    EXPECT_EQ(gas.bytes_per_particle(), 176.0);
    gas.configure({});  // and off again: the option fields are freed
    EXPECT_EQ(gas.bytes_per_particle(), 152.0);
    // 2-D solid: 8 + 3 x 16 + 9 x 8 = 128, with S and dS_dt (2 x 72) and c_signal (8) = 280
    Particles<2> solid_2d(solid);
    solid_2d.resize(10);
    EXPECT_EQ(solid_2d.bytes_per_particle(), 280.0);
    Particles<2> granular_2d(granular);  // + damage
    granular_2d.resize(10);
    EXPECT_EQ(granular_2d.bytes_per_particle(), 288.0);
    Particles<3> self_gravitating(gravitating);  // + phi (8) and a_grav (24)
    self_gravitating.resize(10);
    EXPECT_EQ(self_gravitating.bytes_per_particle(), 184.0);
    self_gravitating.configure({.gravity_h_terms = true});  // + zeta of the h-terms
    EXPECT_EQ(self_gravitating.bytes_per_particle(), 192.0);
    gas.configure({.gravity_h_terms = true});  // a scene without gravity has none
    EXPECT_EQ(gas.bytes_per_particle(), 152.0);
}

TEST(Fields, SnapshotColumnsFollowTheDeclarations) {
    Particles<1> gas;
    gas.resize(2);
    const std::vector<std::string> columns = snapshot_columns(gas);
    const std::vector<std::string> expected = {"id", "x [m]", "v_x [m/s]", "m [kg]", "rho [kg/m^3]",
                                               "u [J/kg]", "P [Pa]", "cs [m/s]", "h [m]"};
    EXPECT_EQ(columns, expected);
    Particles<2> granular_2d(granular);
    granular_2d.resize(2);
    const std::vector<std::string> solid = snapshot_columns(granular_2d);
    ASSERT_EQ(solid.size(), 11u + 1u + 7u);
    EXPECT_EQ(solid[11], "damage [1]");
    EXPECT_EQ(solid[12], "S_xx [Pa]");
    EXPECT_EQ(solid.back(), "sqrt_J2 [Pa]");
}

// The initial state is checked against the declared bounds, with the field named.
TEST(Fields, InitialStateOutsideItsBoundsIsRefusedByName) {
    Particles<2> p(granular);
    p.resize(3);
    for (int i = 0; i < 3; ++i) p.m[i] = p.rho[i] = 1.0;
    EXPECT_NO_THROW(check_initial_state(p));
    p.damage[1] = 1.5;
    try {
        check_initial_state(p);
        FAIL() << "damage 1.5 accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("initial damage = 1.5 [1]; allowed: finite, >= 0 and <= 1"),
                  std::string::npos) << e.what();
    }
    p.damage[1] = 0.0;
    p.rho[2] = 0.0;
    EXPECT_THROW(check_initial_state(p), InputError);
    p.rho[2] = 1.0;
    p.u[0] = std::nan("");
    EXPECT_THROW(check_initial_state(p), InputError);
}

// The Courant step of a solid uses the longitudinal speed c_L^2 = K/rho + 4G/(3 rho)
// (Benz & Asphaug 1994 sec. 2.5): for one particle at rest, dt = C h / (c_L (1 + 1.2 alpha)).
TEST(Fields, SolidCourantStepUsesTheLongitudinalSpeed) {
    const double rho0 = 2000.0, K = 8e9, G = 3e9;
    Particles<2> p(solid);
    p.resize(1);
    p.m[0] = 1.0, p.rho[0] = rho0, p.h[0] = 0.01;
    HydroOptions hydro;
    hydro.gradient = GradientForm::standard;
    StrengthParameters strength;
    strength.shear_modulus = G;
    compute_hydro_rates<2, CubicSpline<2>>(p, PairList{}, Box<2>(), Murnaghan(rho0, K), hydro, strength);
    const double c_L = std::sqrt((K + 4.0 * G / 3.0) / rho0);
    EXPECT_NEAR(p.c_signal[0], c_L, 1e-9 * c_L);
    EXPECT_NEAR(p.cs[0], std::sqrt(K / rho0), 1e-9 * c_L);  // cs stays the bulk speed
    StepControl control;
    const TimeStep step = choose_time_step(p, control, hydro.viscosity);
    EXPECT_NEAR(step.dt, control.courant * 0.01 / (c_L * (1.0 + 1.2 * hydro.viscosity.alpha)), 1e-15);
    EXPECT_STREQ(step.limited_by, "courant");
}

// The rates of a particle are the same, to round-off, whatever the order of the particles
// (the pair loop's order and the cell sort must not matter): a shuffled copy of a random
// gas cloud, with the normalised gradient, Balsara, conductivity and the viscosity switch
// on (alpha different for every particle: a pair's alpha is the mean of its two).
TEST(Fields, RatesDoNotDependOnTheParticleOrder) {
    const int n = 800;
    Particles<3> p = random_cloud<3>(n, 11);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 12);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    for (int i = n - 1; i > 0; --i) std::swap(order[i], order[gsl_rng_uniform_int(rng, i + 1)]);
    gsl_rng_free(rng);
    Particles<3> q = p;
    q.reorder(order);  // slot k of q holds particle order[k] of p
    HydroOptions hydro;
    hydro.viscosity.balsara = true;
    hydro.viscosity.alpha_u = 1.0;
    hydro.viscosity.alpha_switch = true;
    const IdealGas eos(1.4);
    const auto rates = [&](Particles<3>& s) {
        s.configure({.balsara = true, .alpha_switch = true, .alpha_min = 0.1, .grad_norm = true});
        for (std::size_t k = 0; k < s.size(); ++k) s.alpha_visc[k] = 0.1 + 0.1 * static_cast<double>(s.id[k] % 9);
        NeighbourSearch<3> search;
        search.build(s.x, s.h, Box<3>());
        compute_hydro_rates<3, CubicSpline<3>>(s, search.pairs(), Box<3>(), eos, hydro);  // c_i
        compute_hydro_rates<3, CubicSpline<3>>(s, search.pairs(), Box<3>(), eos, hydro);
    };
    rates(p);
    rates(q);
    double worst = 0.0;
    for (int k = 0; k < n; ++k) {
        const int i = order[k];
        EXPECT_EQ(q.id[k], p.id[i]);
        worst = std::max({worst, (q.dv_dt[k] - p.dv_dt[i]).norm() / p.dv_dt[i].norm(),
                          std::abs(q.du_dt[k] - p.du_dt[i]) / (std::abs(p.du_dt[i]) + 1e-3),
                          std::abs(q.drho_dt[k] - p.drho_dt[i]) / (std::abs(p.drho_dt[i]) + 1e-3),
                          std::abs(q.dalpha_visc_dt[k] - p.dalpha_visc_dt[i]) / (std::abs(p.dalpha_visc_dt[i]) + 1e-3)});
    }
    EXPECT_LT(worst, 1e-11);
}

// The Balsara factor (viscosity.hpp H5) on a 2-D lattice, for v = spin (-y, x) - squeeze (x, y):
// div v = -2 squeeze, |curl v| = 2 spin, so f = |div| / (|div| + |curl| + 1e-4 c/h). Pure
// compression gives ~1, a rotation with a little compression ~ squeeze / (squeeze + spin).
TEST(Fields, BalsaraFactorTellsShearFromCompression) {
    const double dx = 0.05, h = 1.2 * dx;
    auto p = uniform_particles<2>(gas, cubic_lattice<2>(-0.5, 20, dx), dx, 1.0, 1.0);
    p.configure({.balsara = true});
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.h[i] = h;
        p.cs[i] = 1.0;
    }
    const auto worst_error = [&](double spin, double squeeze) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            p.v[i] = spin * Vec<2>(-p.x[i][1], p.x[i][0]) - squeeze * p.x[i];
        }
        NeighbourSearch<2> search;
        search.build(p.x, p.h, Box<2>());
        update_balsara<2, CubicSpline<2>>(p, search.pairs(), Box<2>());
        const double div = 2.0 * squeeze, curl = 2.0 * spin;
        const double expected = div / (div + curl + 1e-4 / h);
        double worst = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.x[i].norm() < 0.25) worst = std::max(worst, std::abs(p.balsara[i] - expected));  // inside
        }
        return worst;
    };
    EXPECT_LT(worst_error(0.0, 1.0), 1e-3);   // compression: f = 1
    EXPECT_LT(worst_error(1.0, 0.1), 1e-2);   // f = 0.2 / 2.2 = 0.09
    EXPECT_LT(worst_error(1.0, 0.0), 1e-3);   // rotation: f = 0
}

// The viscosity switch (viscosity.hpp H13) on a 2-D gas lattice for v = spin (-y, x) -
// squeeze (x, y) + drift: uniform flow and rigid rotation leave every particle's dalpha/dt
// at zero when alpha = alpha_min (v_ij . grad W_ij = 0 pair by pair, edges included); at
// alpha_max a rotating gas decays at (alpha_max - alpha_min) l c/h; a homologous
// compression, div v = -2 squeeze, sources (alpha_max - alpha) 2 squeeze inside.
TEST(Fields, ViscositySwitchSeesOnlyCompression) {
    const double dx = 0.05, h = 1.2 * dx, rho = 1.0, u = 1.0;
    const IdealGas eos(5.0 / 3.0);
    auto p = uniform_particles<2>(gas, cubic_lattice<2>(-0.5, 20, dx), dx, rho, u);
    HydroOptions hydro;
    hydro.gradient = GradientForm::standard;
    ViscosityOptions& visc = hydro.viscosity;
    visc.alpha_switch = true;
    visc.alpha = 1.5, visc.alpha_min = 0.05, visc.alpha_decay = 0.1;
    p.configure({.alpha_switch = true, .alpha_min = visc.alpha_min, .alpha_max = visc.alpha});
    for (double& a : p.alpha_visc) EXPECT_EQ(a, visc.alpha_min);  // the field starts at alpha_min
    for (double& hi : p.h) hi = h;
    const double c = std::sqrt(eos.gamma() * (eos.gamma() - 1.0) * u);
    // the largest |dalpha/dt - expected| over the particles (inside: |x| < 0.25) per c/h
    const auto worst = [&](double spin, double squeeze, double alpha, bool inside) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            p.v[i] = spin * Vec<2>(-p.x[i][1], p.x[i][0]) - squeeze * p.x[i] + Vec<2>(0.3, -0.2);
            p.alpha_visc[i] = alpha;
        }
        NeighbourSearch<2> search;
        search.build(p.x, p.h, Box<2>());
        compute_hydro_rates<2, CubicSpline<2>>(p, search.pairs(), Box<2>(), eos, hydro);
        const double expected = -(alpha - visc.alpha_min) * visc.alpha_decay * c / h +
                                2.0 * squeeze * (visc.alpha - alpha);
        double e = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!inside || p.x[i].norm() < 0.25) e = std::max(e, std::abs(p.dalpha_visc_dt[i] - expected));
        }
        return e / (c / h);
    };
    EXPECT_LT(worst(0.0, 0.0, visc.alpha_min, false), 1e-12);  // uniform flow, every particle
    EXPECT_LT(worst(3.0, 0.0, visc.alpha_min, false), 1e-12);  // rigid rotation, every particle
    EXPECT_LT(worst(3.0, 0.0, visc.alpha, false), 1e-12);      // the decay alone
    EXPECT_LT(worst(0.0, 2.0, 0.5, true), 5e-3);  // compression: 4 (1.5 - 0.5) = 0.23 c/h, to 1% of it
}

// The rate limiter (integrator.hpp): a particle whose density changes fast sets the step,
// C_rate (rho + rho_min)/|drho/dt|, and says so.
TEST(Fields, RateLimiterOnTheDensitySetsTheStep) {
    Particles<1> p;
    p.resize(2);
    p.configure({.rho_floor = 0.01});
    for (int i = 0; i < 2; ++i) p.m[i] = p.rho[i] = 1.0, p.h[i] = 0.1, p.cs[i] = 1.0;
    p.drho_dt[1] = -1e4;
    StepControl control;
    const TimeStep step = choose_time_step(p, control, ViscosityOptions{});
    EXPECT_STREQ(step.limited_by, "rate:rho");
    EXPECT_EQ(step.particle, 1u);
    EXPECT_NEAR(step.dt, control.rate * (1.0 + 0.01) / 1e4, 1e-15);
}

// The shared comparison helpers (compare.hpp) and lattices (setup.hpp), by hand.
TEST(Fields, ComparisonAndSetUpHelpers) {
    EXPECT_DOUBLE_EQ(particle_l1({1.0, 3.0}, {2.0, 2.0}, 2.0), 0.5);  // (1 + 1) / (2 x 2)
    EXPECT_DOUBLE_EQ(median({5.0, 1.0, 3.0}), 3.0);
    EXPECT_DOUBLE_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);
    const RadialProfile profile = radial_profile({0.05, 0.15, 0.16, 0.35}, {2.0, 4.0, 6.0, 1.0}, 4, 0.4);
    EXPECT_DOUBLE_EQ(profile.mean[0], 2.0);
    EXPECT_DOUBLE_EQ(profile.mean[1], 5.0);
    EXPECT_EQ(profile.count[2], 0);
    // the front: the outermost fall through (peak 5 + ambient 1)/2 = 3, between bins 1 and 2
    EXPECT_NEAR(front_radius(profile, 1.0), (1.5 + (5.0 - 3.0) / (5.0 - 0.0)) * 0.1, 1e-12);
    EXPECT_NEAR(shell_l1(profile, [](double) { return 2.0; }, 0.2, 1), (0.0 * 1 + 3.0 * 1) / 2.0, 1e-12);
    const auto lattice = cubic_lattice<2>(-1.0, 4, 0.5);  // cell centres of [-1, 1]^2
    ASSERT_EQ(lattice.size(), 16u);
    EXPECT_DOUBLE_EQ(lattice.front()[0], -0.75);
    EXPECT_DOUBLE_EQ(lattice.back()[1], 0.75);
    EXPECT_EQ(lattice_ball<3>(1.0, 0.5).size(), 32u);  // the 4^3 cell centres with |x| < 1
}

// An evolved h follows h ~ rho^(-1/D) (hydro.hpp H8): under compression it shrinks, at the
// rate -(h/(D rho)) drho/dt.
TEST(Fields, EvolvedSmoothingLengthShrinksUnderCompression) {
    const double dx = 0.1;
    auto p = uniform_particles<3>(gas, cubic_lattice<3>(-0.5, 10, dx), dx, 1.0, 1.0);
    p.configure({.evolve_h = true});
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.h[i] = 1.2 * dx;
        p.v[i] = -p.x[i];  // div v = -3: drho/dt = 3 rho
    }
    NeighbourSearch<3> search;
    search.build(p.x, p.h, Box<3>());
    HydroOptions hydro;
    hydro.gradient = GradientForm::standard;
    compute_hydro_rates<3, CubicSpline<3>>(p, search.pairs(), Box<3>(), IdealGas(5.0 / 3.0), hydro);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.x[i].norm() > 0.2) continue;
        EXPECT_GT(p.drho_dt[i], 2.5);  // ~3 rho, the plain gradient's lattice bias aside
        EXPECT_NEAR(p.dh_dt[i] * 3.0 * p.rho[i] / (p.h[i] * p.drho_dt[i]), -1.0, 1e-12);
    }
}
