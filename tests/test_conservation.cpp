// tests/test_conservation.cpp -- a random cloud of gas particles (open box, random
// velocities and energies, strong shocks and expansions): the pair sums conserve linear
// and angular momentum to round-off, and total energy to the integrator's accuracy,
// converging at second order in dt. Run for both kernel gradients.
#include <gsl/gsl_rng.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "run/diagnostics.hpp"
#include "eos/eos.hpp"
#include "sph/hydro.hpp"
#include "time/integrator.hpp"
#include "core/kernels.hpp"
#include "core/neighbours.hpp"
#include "core/scene.hpp"
#include "physics/gravity.hpp"
#include "setup/setup.hpp"
#include "physics/strength.hpp"
#include "test_clouds.hpp"
#include "test_drift.hpp"

using namespace shatter;

// Runs `steps` fixed steps of size dt; returns the largest drifts relative to the scales
// sum m|v|, sum m|x||v| and the initial total energy.
template <int D>
Drift run_cloud(double dt, int steps, bool normalised, bool alpha_switch = false) {
    auto p = random_cloud<D>(D == 2 ? 400 : 1000, 42);
    const IdealGas eos(5.0 / 3.0);
    Box<D> box;  // open
    HydroOptions hydro;
    hydro.gradient = normalised ? GradientForm::normalised : GradientForm::standard;
    hydro.viscosity.alpha_switch = alpha_switch;  // viscosity.hpp H13, from alpha_min = 0.1
    p.configure({.alpha_switch = alpha_switch, .alpha_min = hydro.viscosity.alpha_min, .alpha_max = 1.0,
                 .grad_norm = normalised, .evolve_h = true, .h_min = 1e-6, .h_max = 1e6});
    Leapfrog<D> leapfrog(1.3);
    NeighbourSearch<D> search;
    const auto rates = [&] {
        search.build(p.x, p.h, box);
        compute_hydro_rates<D, CubicSpline<D>>(p, search.pairs(), box, eos, hydro);
    };
    if (normalised) rates();  // warm-up: gathers c_i of gradients.hpp eq. H6 for the first evaluation
    return step_and_measure(p, rates, leapfrog, box, dt, steps, EnergyScale::total);
}

template <int D>
void check_conservation(bool normalised, bool alpha_switch = false) {
    const double T = 0.02;
    const Drift coarse = run_cloud<D>(T / 40, 40, normalised, alpha_switch);
    const Drift fine = run_cloud<D>(T / 80, 80, normalised, alpha_switch);
    EXPECT_LT(coarse.momentum, 1e-13) << "D=" << D;
    EXPECT_LT(coarse.angular, 1e-13) << "D=" << D;
    EXPECT_LT(coarse.energy, D == 2 ? 6e-5 : 6e-6) << "D=" << D << " energy " << coarse.energy;  // ~3x the measured
    // second order: halving dt divides the energy error by ~4 (>= 3 allowed)
    EXPECT_GT(coarse.energy / fine.energy, 3.0)
        << "D=" << D << " energy drift " << coarse.energy << " -> " << fine.energy;
    std::printf("gas cloud D=%d %s%s: energy %.3e -> %.3e\n", D, normalised ? "normalised" : "standard",
                alpha_switch ? ", viscosity switch" : "", coarse.energy, fine.energy);
}

TEST(Conservation, RandomCloud2DStandardGradient) { check_conservation<2>(false); }
TEST(Conservation, RandomCloud3DStandardGradient) { check_conservation<3>(false); }
TEST(Conservation, RandomCloud2DNormalisedGradient) { check_conservation<2>(true); }
TEST(Conservation, RandomCloud3DNormalisedGradient) { check_conservation<3>(true); }
// each pair's alpha the mean of its two particles' (viscosity.hpp H13): Pi_ij stays symmetric
TEST(Conservation, RandomCloud3DWithTheViscositySwitch) { check_conservation<3>(true, true); }

TEST(Diagnostics, GuardNamesParticleAndField) {
    auto p = random_cloud<2>(50, 3);
    p.u[17] = std::nan("");
    try {
        check_finite(p, 1.5, 7);
        FAIL() << "no error for a NaN";
    } catch (const NonFiniteError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("non-finite u of particle id 17"), std::string::npos) << message;
        EXPECT_NE(message.find("t = 1.5"), std::string::npos) << message;
    }
}

// --- the same with strength: a random solid cloud with random initial deviatoric stress.
// A wrong sign of the stress force or of the work term breaks energy conservation here.
const Scene solid{.strength = true};

struct SolidOptions {
    bool corrected = false;           // gradients.hpp eq. H12
    double stress_epsilon = 0.0;      // artificial stress (strength.hpp eqs. S7-S10)
    bool central = true;
    bool lattice = false;  // perturbed lattice (every K well-conditioned) instead of random points
};

template <int D>
Drift run_solid_cloud(double dt, int steps, double& angular_drift, const SolidOptions& o = {}) {
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 7);
    const int n = D == 2 ? 400 : 1000;
    Particles<D> p(solid);
    p.resize(n);
    const double spacing = std::pow(1.0 / n, 1.0 / D);
    const StrengthParameters strength{2e4, 1e300, 1e300,  // G [Pa]; no yield: pure elastic
                                      {o.stress_epsilon, 4.0, spacing, o.central}};
    for (int i = 0; i < n; ++i) {
        const int side = static_cast<int>(std::lround(1.0 / spacing));
        for (int d = 0, index = i; d < D; ++d, index /= side) {
            p.x[i][d] = o.lattice ? (index % side + 0.5 + 0.3 * (gsl_rng_uniform(rng) - 0.5)) * spacing
                                  : gsl_rng_uniform(rng);
            p.v[i][d] = 0.2 * (gsl_rng_uniform(rng) - 0.5);
        }
        p.m[i] = 1000.0 / n;
        p.rho[i] = 1000.0 * (0.98 + 0.04 * gsl_rng_uniform(rng));
        p.u[i] = 1.0;
        p.h[i] = 1.3 * spacing;
        Tensor3 A = Tensor3::Random() * 1e3;
        if constexpr (D == 2) A.row(2).setZero(), A.col(2).setZero();
        const Tensor3 sym = 0.5 * (A + A.transpose());
        p.S[i] = sym - sym.trace() / 3.0 * Tensor3::Identity();
    }
    gsl_rng_free(rng);
    const Murnaghan eos(1000.0, 5e4);
    Box<D> box;
    HydroOptions hydro;
    hydro.gradient = o.corrected ? GradientForm::corrected : GradientForm::standard;
    p.configure({.evolve_h = true, .h_min = 1e-6, .h_max = 1e6});
    Leapfrog<D> leapfrog(1.3);
    NeighbourSearch<D> search;
    const auto rates = [&] {
        search.build(p.x, p.h, box);
        compute_hydro_rates<D, CubicSpline<D>>(p, search.pairs(), box, eos, hydro, strength);
    };
    const Drift drift = step_and_measure(p, rates, leapfrog, box, dt, steps, EnergyScale::kinetic);
    angular_drift = drift.angular;
    return drift;
}

template <int D>
void check_solid_conservation() {
    const double T = 0.05;  // ~ 3 sound-crossing times of a smoothing length
    double l_coarse, l_fine;
    const Drift coarse = run_solid_cloud<D>(T / 50, 50, l_coarse);
    const Drift fine = run_solid_cloud<D>(T / 100, 100, l_fine);
    EXPECT_LT(coarse.momentum, 1e-13) << "D=" << D;
    // Energy relative to the kinetic energy: the work term (H11) must balance the stress force
    // (H9). Bounds ~3x the measured (printed below).
    EXPECT_LT(coarse.energy, D == 2 ? 1.5e-2 : 2.5e-3) << "D=" << D;
    EXPECT_GT(coarse.energy / fine.energy, 3.0)
        << "D=" << D << " energy drift " << coarse.energy << " -> " << fine.energy;
    // Angular momentum: the stress force (S_i/rho_i^2 + S_j/rho_j^2) . grad W is not along
    // r_ij, so this form conserves it only to the spatial truncation error (~1e-3 of the
    // scale here, independent of dt). Reported, not bounded (lecture note 04).
    std::printf("solid cloud D=%d: angular momentum drift %.3e (dt) %.3e (dt/2); energy %.3e -> %.3e\n",
                D, l_coarse, l_fine, coarse.energy, fine.energy);
}

TEST(Conservation, SolidCloud2DWithStrength) { check_solid_conservation<2>(); }
TEST(Conservation, SolidCloud3DWithStrength) { check_solid_conservation<3>(); }

// With the corrected gradient (gradients.hpp eq. H12) the torque of every particle's stress
// vanishes (eps : sigma_i L_i K_i = eps : sigma_i = 0), so angular momentum is conserved
// to round-off, as momentum is; so it is with the central artificial stress (strength.hpp eq. S10),
// and not with Gray's form (eq. S8), which is the negative control. On a perturbed lattice:
// in a random cloud some particles have too few neighbours for an invertible K, fall back
// to L = I, and their torque is not cancelled (drift ~5e-4 there).
template <int D>
void check_corrected_solid(double stress_epsilon, bool central, bool expect_round_off) {
    const double T = 0.05;
    double l_coarse, l_fine;
    const SolidOptions o{true, stress_epsilon, central, true};
    const Drift coarse = run_solid_cloud<D>(T / 100, 100, l_coarse, o);
    const Drift fine = run_solid_cloud<D>(T / 200, 200, l_fine, o);
    EXPECT_LT(coarse.momentum, 1e-13) << "D=" << D;
    EXPECT_LT(coarse.energy, D == 2 ? 3e-3 : 1e-3) << "D=" << D;  // ~3x the measured (printed below)
    EXPECT_GT(coarse.energy / fine.energy, 3.0) << "D=" << D << " " << coarse.energy << " -> " << fine.energy;
    if (expect_round_off) {
        EXPECT_LT(l_coarse, 1e-12) << "D=" << D;
    } else {
        EXPECT_GT(l_coarse, 1e-8) << "D=" << D;
    }
    std::printf("corrected solid cloud D=%d eps=%.1f %s: angular drift %.3e, energy %.3e -> %.3e\n", D,
                stress_epsilon, central ? "central" : "gray", l_coarse, coarse.energy, fine.energy);
}

TEST(Conservation, CorrectedGradientConservesAngularMomentum2D) { check_corrected_solid<2>(0.0, true, true); }
TEST(Conservation, CorrectedGradientConservesAngularMomentum3D) { check_corrected_solid<3>(0.0, true, true); }
TEST(Conservation, CentralArtificialStressConservesAngularMomentum) { check_corrected_solid<2>(0.3, true, true); }
TEST(Conservation, GrayArtificialStressDoesNotConserveAngularMomentum) {
    check_corrected_solid<2>(0.3, false, false);
}

TEST(Diagnostics, SolidSnapshotCarriesTheStress) {
    Particles<2> p(solid);
    p.resize(3);
    for (int i = 0; i < 3; ++i) {
        p.m[i] = 1.0;
        p.rho[i] = 1.0;
        p.h[i] = 0.1;
        p.S[i](0, 1) = p.S[i](1, 0) = 3.0 * (i + 1);
    }
    const std::string path = testing::TempDir() + "/solid_snapshot.dat";
    write_snapshot(path, p, 0.5, "test");
    std::ifstream in(path);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("[18 sqrt_J2 [Pa]]"), std::string::npos) << text;
    EXPECT_NE(text.find("9.0000000000e+00"), std::string::npos) << text;  // S_xy of particle 2
    Particles<2> gas;
    gas.resize(3);
    EXPECT_EQ(gas.S.size(), 0u);  // a hydro scene carries no stress
    EXPECT_EQ(p.S.size(), 3u);
}

// Self-gravity together with strength: a solid ball (lattice, radius 1, random velocities
// and deviatoric stresses) under its own gravity by direct summation, Plummer-softened
// (fixed eps, so that the softened force is the gradient of a fixed potential). Momentum
// to round-off; E_kin + E_int + W conserved to the integrator's accuracy, second order in
// dt, relative to |W|.
const Scene self_gravitating_solid{.strength = true, .gravity = GravityModel::direct};

// The ball: a perturbed lattice of radius 1 with random velocities and deviatoric stresses
// (GSL mt19937, seed 9).
Particles<3> gravitating_solid_ball(double dx, double rho0) {
    auto lattice = lattice_ball<3>(1.0, dx);
    perturb_lattice(lattice, 0.2, dx, 5, "test");
    Particles<3> p = uniform_particles<3>(self_gravitating_solid, lattice, dx, rho0, 0.1);
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, 9);
    for (std::size_t i = 0; i < p.size(); ++i) {
        for (int d = 0; d < 3; ++d) p.v[i][d] = 0.3 * (gsl_rng_uniform(rng) - 0.5);
        const Tensor3 A = Tensor3::Random() * 0.05;
        const Tensor3 sym = 0.5 * (A + A.transpose());
        p.S[i] = sym - sym.trace() / 3.0 * Tensor3::Identity();
        p.h[i] = 1.3 * dx;
    }
    gsl_rng_free(rng);
    return p;
}

Drift run_gravitating_solid(double dt, int steps) {
    const double dx = 0.25, rho0 = 1.0;
    Particles<3> p = gravitating_solid_ball(dx, rho0);
    const Murnaghan eos(rho0, 2.0);
    const StrengthParameters strength{1.0, 1e300, 1e300, {}};
    GravityOptions gravity;
    gravity.G = 1.0;
    gravity.softening = Softening::plummer;
    gravity.epsilon = 0.2;
    HydroOptions hydro;
    hydro.gradient = GradientForm::standard;
    p.configure({.evolve_h = true, .h_min = 1e-6, .h_max = 1e6});
    Leapfrog<3> leapfrog(1.3);
    NeighbourSearch<3> search;
    std::vector<Vec<3>> a;
    const Box<3> box;
    const auto rates = [&] {
        search.build(p.x, p.h, box);
        compute_hydro_rates<3, CubicSpline<3>>(p, search.pairs(), box, eos, hydro, strength);
        direct_gravity<3>(p.x, p.m, p.h, gravity, a, p.phi);
        for (std::size_t i = 0; i < p.size(); ++i) p.dv_dt[i] += a[i];
    };
    return step_and_measure(p, rates, leapfrog, box, dt, steps, EnergyScale::gravitational);
}

// The same ball with gravity on its own step (gravity_split.hpp), stepped as the run loop
// does (run_loop.hpp): hydrodynamic substeps of a fixed dt inside gravity steps of Delta =
// 2^levels dt, the field evaluated once per gravity step. The energy drift, at the gravity
// steps' ends, relative to |W|.
Drift run_gravitating_solid_split(double dt, int levels, int gravity_steps, GravityKick kick) {
    const double dx = 0.25, rho0 = 1.0;
    Particles<3> p = gravitating_solid_ball(dx, rho0);
    const Murnaghan eos(rho0, 2.0);
    const StrengthParameters strength{1.0, 1e300, 1e300, {}};
    const GravityOptions gravity{.G = 1.0, .softening = Softening::plummer, .epsilon = 0.2};
    HydroOptions hydro;
    hydro.gradient = GradientForm::standard;
    p.configure({.evolve_h = true, .gravity_split = true, .h_min = 1e-6, .h_max = 1e6});
    Leapfrog<3> leapfrog(1.3);
    NeighbourSearch<3> search;
    const Box<3> box;
    const auto fast_rates = [&] {
        search.build(p.x, p.h, box);
        compute_hydro_rates<3, CubicSpline<3>>(p, search.pairs(), box, eos, hydro, strength);
    };
    const auto field = [&] { direct_gravity<3>(p.x, p.m, p.h, gravity, p.a_grav, p.phi); };
    fast_rates();
    field();
    const Conserved c0 = conserved_quantities(p, 0.0);
    const double Delta = std::ldexp(dt, levels);
    Drift drift{0, 0, 0};
    for (int g = 0; g < gravity_steps; ++g) {
        for (double left = Delta, step = 0.0; left > 0.0; left = step == left ? 0.0 : left - step) {
            step = gravity_substep(left, dt);
            const GravityKickWeights w = gravity_kick_weights(kick, Delta, step, left == Delta, step == left);
            leapfrog.kick_drift_predict(p, step, box, &w);
            fast_rates();
            if (step == left) field();
            leapfrog.kick(p, step, &w);
        }
        const Conserved c = conserved_quantities(p, (g + 1) * Delta);
        drift.energy = std::max(drift.energy, std::abs(c.total() - c0.total()) / std::abs(c0.potential));
        drift.momentum = std::max(drift.momentum, (c.momentum - c0.momentum).norm());
    }
    return drift;
}

// The split is second order in the gravity step: halving Delta (at the same hydrodynamic
// substep) cuts the energy error ~4x; the stale field (OpenSPH's) is first order.
TEST(Conservation, GravityOnItsOwnStepIsSecondOrderInItsStep) {
    const double T = 0.4, dt = T / 320;
    const Drift coarse = run_gravitating_solid_split(dt, 3, 40, GravityKick::impulse);  // Delta = T / 40
    const Drift fine = run_gravitating_solid_split(dt, 2, 80, GravityKick::impulse);    // Delta = T / 80
    const Drift stale = run_gravitating_solid_split(dt, 3, 40, GravityKick::stale);
    const Drift stale_fine = run_gravitating_solid_split(dt, 2, 80, GravityKick::stale);
    std::printf("gravity split: energy %.3e -> %.3e (impulse), %.3e -> %.3e (stale), momentum %.2e\n", coarse.energy,
                fine.energy, stale.energy, stale_fine.energy, coarse.momentum);
    EXPECT_LT(coarse.momentum, 1e-13);
    EXPECT_GT(coarse.energy / fine.energy, 3.0);
}

TEST(Conservation, SelfGravitatingSolidBall) {
    const double T = 0.4;  // a fraction of the free-fall time sqrt(R^3/(G M)) ~ 0.5
    const Drift coarse = run_gravitating_solid(T / 40, 40);
    const Drift fine = run_gravitating_solid(T / 80, 80);
    std::printf("self-gravitating solid: momentum %.2e, energy %.3e -> %.3e (of |W|)\n", coarse.momentum,
                coarse.energy, fine.energy);
    EXPECT_LT(coarse.momentum, 1e-13);
    EXPECT_LT(coarse.energy, 3e-4);
    EXPECT_GT(coarse.energy / fine.energy, 3.0);
}
