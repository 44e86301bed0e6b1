// tests/test_porosity.cpp -- the P-alpha model (src/physics/porosity.hpp): crush curves and their
// slopes, a particle driven along a loading path, a porous block at rest, conservation
// while crushing, the compaction problem against its exact solution, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "eos/eos.hpp"
#include "compare/hugoniot.hpp"
#include "time/integrator.hpp"
#include "physics/porosity.hpp"
#include "setup/setup.hpp"
#include "sph/hydro.hpp"
#include "physics/material.hpp"
#include "physics/modules.hpp"
#include "test_drift.hpp"
#include "test_support.hpp"

using namespace shatter;

namespace {

// Porous aluminium of the compaction problem (Jutzi et al. 2008 sec. 5.1).
PorosityParameters aluminium_pores() {
    return {.alpha_0 = 1.275, .P_e = 8e7, .P_s = 7e8, .c_solid = 5350.0, .c_elastic = 4110.0, .rho_solid = 2700.0};
}

// The pumice fit of tests/reference/05_palpha_crush_curves.dat (steep form), alpha_0 = 3, with
// c_e = c_s so that the elastic branch is flat and alpha_e = alpha_0, as the table assumes.
PorosityParameters pumice_pores() {
    return {.form = CrushForm::steep, .alpha_0 = 3.0, .P_e = 1e6, .P_s = 2.13e8, .c_solid = 3387.0,
            .c_elastic = 3387.0, .rho_solid = 2327.0, .P_t = 6.8e7, .alpha_E = 4.64, .alpha_t = 1.9, .n1 = 12,
            .n2 = 3};
}

}  // namespace

// Both curves: alpha(P_e) = alpha_e, alpha(P_s) = 1, within [1, alpha_0], never growing
// with P, continuous at P_e, P_t and P_s; the steep curve equals the reference table.
TEST(Porosity, CrushCurvesHaveTheirShape) {
    for (const PorosityParameters& q : {aluminium_pores(), pumice_pores()}) {
        const CrushCurve curve(q);
        EXPECT_NEAR(curve.distention(q.P_e), curve.alpha_e(), 1e-12);
        EXPECT_NEAR(curve.distention(q.P_e * (1.0 - 1e-9)), curve.alpha_e(), 1e-8);  // continuous at P_e
        EXPECT_NEAR(curve.distention(q.P_s * (1.0 - 1e-9)), 1.0, 1e-8);            // and at P_s
        EXPECT_EQ(curve.distention(2.0 * q.P_s), 1.0);
        double last = q.alpha_0;
        for (double P = 0.0; P < 1.2 * q.P_s; P += 1e-3 * q.P_s) {
            const double a = curve.distention(P);
            EXPECT_LE(a, last + 1e-15);
            EXPECT_GE(a, 1.0);
            last = a;
        }
        if (q.form == CrushForm::steep) {
            EXPECT_NEAR(curve.distention(q.P_t * (1.0 - 1e-12)), curve.distention(q.P_t * (1.0 + 1e-12)), 1e-9);
        }
    }
    // the quadratic form at mid-range: a quarter of the pores that P_e left
    const CrushCurve quadratic(aluminium_pores());
    EXPECT_NEAR(quadratic.distention(0.5 * (8e7 + 7e8)), 1.0 + 0.25 * (quadratic.alpha_e() - 1.0), 1e-12);
    // the aluminium's elastic branch: dalpha/dP = alpha^2/(rho_s0 c_s^2)(1 - (c_s/c_e)^2) at alpha_0
    const CrushCurve al(aluminium_pores());
    const double slope0 = 1.275 * 1.275 / (2700.0 * 5350.0 * 5350.0) * (1.0 - std::pow(5350.0 / 4110.0, 2));
    EXPECT_NEAR(al.elastic_slope(1.275) / slope0, 1.0, 1e-12);
    EXPECT_LT(al.alpha_e(), 1.275);
    EXPECT_GT(al.alpha_e(), 1.275 + 1.01 * slope0 * 8e7);  // the slope falls in magnitude as alpha does
    // the reference table (P, alpha of the steep curve with a0 = 3)
    const CrushCurve pumice(pumice_pores());
    int rows = 0;
    for (const auto& row : read_table("tests/reference/05_palpha_crush_curves.dat")) {
        if (row.size() < 2) continue;
        EXPECT_NEAR(pumice.distention(row[0]), row[1], 2e-6) << "P = " << row[0];
        ++rows;
    }
    EXPECT_GT(rows, 100);
}

// dalpha/dP of each branch against a central difference of alpha(P).
TEST(Porosity, SlopesAreTheDerivativesOfTheCurves) {
    for (const PorosityParameters& q : {aluminium_pores(), pumice_pores()}) {
        const CrushCurve curve(q);
        for (double f : {0.05, 0.2, 0.3, 0.5, 0.7, 0.95}) {
            const double P = q.P_e + f * (q.P_s - q.P_e), dP = 1e-6 * (q.P_s - q.P_e);
            const double difference = (curve.plastic_distention(P + dP) - curve.plastic_distention(P - dP)) / (2 * dP);
            EXPECT_NEAR(curve.plastic_slope(P) / difference, 1.0, 1e-6) << "P = " << P;
            // on the curve the rate uses the plastic slope; inside it, the elastic one
            EXPECT_EQ(curve.slope(curve.plastic_distention(P), P), curve.plastic_slope(P));
            EXPECT_EQ(curve.slope(curve.plastic_distention(P) - 0.01, P), 0.0);
        }
    }
    const CrushCurve al(aluminium_pores());
    for (double P : {1e7, 4e7, 7e7}) {  // the ODE's solution, and the table (P2) is read from
        const double dP = 1e3;
        const double difference = (al.elastic_distention(P + dP) - al.elastic_distention(P - dP)) / (2 * dP);
        EXPECT_NEAR(al.elastic_slope(al.elastic_distention(P)) / difference, 1.0, 1e-5);
        EXPECT_NEAR(al.distention(P), al.elastic_distention(P), 1e-12);
        EXPECT_EQ(al.slope(al.distention(P), P), al.elastic_slope(al.distention(P)));
    }
}

// One particle of porous aluminium compressed at a steady rate, then released, then
// compressed again: (P4) with the return (P7) follows the curve while loading, keeps alpha
// while unloading and through pressure cycles below the largest pressure, and crushes
// along the curve again beyond it.
TEST(Porosity, ParticleFollowsTheCurveAndKeepsItsCompaction) {
    const Porous eos(Tillotson(tillotson_material("aluminum_Melosh1989")), aluminium_pores());
    const CrushCurve& curve = eos.crush();
    double rho = 2700.0 / 1.275, u = 0.0, alpha = 1.275, P, cs;
    const double dt = 1e-9;
    const auto step = [&](double drho_dt) {  // adiabatic: du = P/rho^2 drho
        eos.evaluate(rho, u, alpha, P, cs);
        const double du_dt = P / (rho * rho) * drho_dt;
        const double rate = eos.distention_rate(rho, u, alpha, P, drho_dt, du_dt);
        EXPECT_LE(rate, 0.0);
        rho += dt * drho_dt, u += dt * du_dt;
        alpha = std::max(1.0, alpha + dt * rate);
        alpha = eos.crushed_distention(rho, u, alpha);
        eos.evaluate(rho, u, alpha, P, cs);
    };
    double worst_off_curve = 0.0, P_max = 0.0, last_P = 0.0, jump = 0.0;
    while (P < 0.6 * 7e8) {  // loading to 0.6 P_s
        step(1e6);
        jump = std::max(jump, std::abs(P - last_P));
        last_P = P;
        if (P > 8e7) worst_off_curve = std::max(worst_off_curve, std::abs(alpha - curve.distention(P)));
        P_max = std::max(P_max, P);
    }
    EXPECT_LT(worst_off_curve, 1e-9);           // on the curve
    EXPECT_LT(jump, 2e6);                       // P continuous through P_e (no jump above a step's change)
    const double alpha_min = alpha;
    EXPECT_LT(alpha_min, curve.distention(0.5 * 7e8) + 1e-9);
    while (P > 1e7) step(-1e6);                 // unloading: the pores stay closed
    EXPECT_EQ(alpha, alpha_min);
    for (int cycle = 0; cycle < 3; ++cycle) {   // pressure cycles inside the curve: no ratchet
        while (P < 0.9 * P_max) step(1e6);
        while (P > 1e7) step(-1e6);
    }
    EXPECT_EQ(alpha, alpha_min);
    while (P < 0.8 * 7e8) step(1e6);            // beyond the old P_max it crushes along the curve again
    EXPECT_NEAR(alpha, curve.distention(P), 1e-9);
}

// (P4) against the curve itself: from a state on the plastic branch, advance rho and u by
// their rates over a short dt, return the state to the curve (P7): the change of alpha
// over dt is the rate (P4) predicts (the energy term included: a hot matrix is stiffer).
// And (P5): the sound speed is H(alpha) times the matrix's.
TEST(Porosity, DistentionRateFollowsTheCurve) {
    const Porous eos(Tillotson(tillotson_material("aluminum_Melosh1989")), aluminium_pores());
    for (double P_target : {1.5e8, 4e8}) {
        const double alpha = eos.crush().plastic_distention(P_target), u = 2e5;
        const double rho = brent_root([&](double r) {
            double P, cs;
            eos.evaluate(r, u, alpha, P, cs);
            return P - P_target;
        }, 1000.0, 2700.0, 0.0, 1e-15, "test density");
        for (const auto& [drho_dt, du_dt] : {std::pair{1e6, 0.0}, std::pair{1e6, 1e10}, std::pair{0.0, 1e10}}) {
            const double rate = eos.distention_rate(rho, u, alpha, P_target, drho_dt, du_dt);
            const double dt = 1e-9;
            const double moved = eos.crushed_distention(rho + dt * drho_dt, u + dt * du_dt, alpha);
            EXPECT_LT(rate, 0.0);
            EXPECT_NEAR(rate / ((moved - alpha) / dt), 1.0, 1e-4) << "P = " << P_target << " du/dt = " << du_dt;
        }
        double P, cs, P_m, c_m;
        eos.evaluate(rho, u, alpha, P, cs);
        eos.matrix().evaluate(alpha * rho, u, P_m, c_m);
        EXPECT_NEAR(P, P_m / alpha, 1e-9 * P);
        EXPECT_NEAR(cs, eos.crush().speed_ratio(alpha) * c_m, 1e-12 * cs);
        EXPECT_LT(cs, c_m);
    }
}

namespace {
const Scene porous_gas{.porosity = true};
const Scene porous_solid{.strength = true, .porosity = true};
const Scene solid_only{.strength = true};
}  // namespace

// A porous block at rest (P = 0) stays at rest, its distention untouched; without porosity
// the scene carries no distention field.
TEST(Porosity, BlockAtRestStaysAtRest) {
    const Porous eos(Tillotson(tillotson_material("aluminum_Melosh1989")), aluminium_pores());
    const Materials materials(eos);
    const double dx = 1e-3, rho0 = 2700.0 / 1.275;
    auto p = uniform_particles<2>(porous_solid, cubic_lattice<2>(0.0, 16, dx), dx, rho0, 0.0);
    for (double& a : p.distention) a = 1.275;
    const Box<2> box = periodic_box<2>(0.0, 16 * dx);
    p.configure({.rho_floor = 0.01 * rho0, .h_min = 1e-5, .h_max = 1.0});
    for (double& h : p.h) h = 1.2 * dx;
    const StrengthParameters strength{1e10, 1e8, 1e7, {}};
    Leapfrog<2> leapfrog(1.2, strength, {}, &materials);
    NeighbourSearch<2> search;
    HydroOptions hydro;
    hydro.gradient = GradientForm::corrected;
    const auto rates = [&] {
        search.build(p.x, p.h, box);
        compute_hydro_rates<2, CubicSpline<2>>(p, search.pairs(), box, materials, hydro, strength);
        distention_rates(p, [&](std::size_t) -> const Porous& { return eos; });
    };
    step_and_measure(p, rates, leapfrog, box, 5e-8, 50, EnergyScale::total);
    double v_max = 0.0, alpha_change = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        v_max = std::max(v_max, p.v[i].norm());
        alpha_change = std::max(alpha_change, std::abs(p.distention[i] - 1.275));
    }
    EXPECT_LT(v_max, 1e-9);
    EXPECT_LT(alpha_change, 1e-15);
    // the distention and its rate are the only memory porosity adds
    Particles<2> solid(solid_only);
    solid.resize(p.size());
    solid.configure(p.options);
    EXPECT_TRUE(solid.distention.empty());
    EXPECT_DOUBLE_EQ(p.bytes_per_particle() - solid.bytes_per_particle(), 2.0 * sizeof(double));
}

namespace {
const Scene porous_brittle{.strength = true, .damage = true, .porosity = true};
}  // namespace

// (P8) on numbers worked by hand, delta = 0.01, alpha_0 = 2: at alpha = 1.5 (f = 1/2)
// s = (0.51^(1/3) - 0.01^(1/3)) / (1.01^(1/3) - 0.01^(1/3)) = 0.740613, D_c = 0.406232;
// s = 0 at alpha_0, 1 at alpha = 1. Per particle: crushed from alpha_0 to 1.5, D = 0.406232;
// from a start at 1.5 (crushed by its own weight) to 1.2, D = (s(1.2) - s(1.5))^3 = 0.0048335;
// at its start, none; with D_t = 0.9^3 = 0.729 as well, the total is capped at 1; with the
// option off the scene does not size alpha_start and D is D_t.
TEST(Porosity, CompactionDamageCountsThePoresLost) {
    EXPECT_NEAR(compaction_damage_cbrt(1.5, 2.0), 0.7406133, 1e-7);
    EXPECT_DOUBLE_EQ(compaction_damage_cbrt(2.0, 2.0), 0.0);
    EXPECT_NEAR(compaction_damage_cbrt(1.0, 2.0), 1.0, 1e-15);
    PorosityParameters q = aluminium_pores();
    q.alpha_0 = 2.0;
    const Porous eos(Tillotson(tillotson_material("aluminum_Melosh1989")), q);
    const auto eos_of = [&](std::size_t) -> const Porous& { return eos; };
    Particles<1> p(porous_brittle);
    p.resize(4);
    p.configure({.compaction_damage = true});
    p.distention = {2.0, 1.5, 1.5, 1.5};
    start_modules(p);  // alpha_start = alpha at t = 0
    EXPECT_EQ(p.distention_start, p.distention);
    p.distention_start[1] = p.distention_start[3] = 2.0;
    p.distention = {2.0, 1.5, 1.2, 1.5};
    p.damage_cbrt = {0.0, 0.0, 0.0, 0.9};
    add_compaction_damage(p, eos_of);
    EXPECT_DOUBLE_EQ(p.damage[0], 0.0);
    EXPECT_NEAR(p.damage[1], 0.4062323, 1e-7);
    EXPECT_NEAR(p.damage[2], 0.0048335, 1e-7);
    EXPECT_DOUBLE_EQ(p.damage[3], 1.0);
    Particles<1> off(porous_brittle);
    off.resize(4);
    off.configure({});
    EXPECT_TRUE(off.distention_start.empty());
    off.damage_cbrt[0] = 0.5, off.damage[0] = 0.125;
    add_compaction_damage(off, eos_of);
    EXPECT_DOUBLE_EQ(off.damage[0], 0.125);
}

// A porous solid on its crush curve, compressed isotropically (v = -eps x: no deviatoric
// strain, no rotation): its bulk shear modulus is G/alpha (the longitudinal speed), and its
// deviator changes only by the crushing term of (P6), dS/dt = -(dalpha/dt / alpha) S.
TEST(Porosity, PorousSolidStressFollowsTheSolidFraction) {
    const Porous eos(Tillotson(tillotson_material("aluminum_Melosh1989")), aluminium_pores());
    const Materials materials(eos);
    const double alpha = eos.crush().plastic_distention(3e8);
    const double rho = brent_root([&](double r) {
        double P, cs;
        eos.evaluate(r, 0.0, alpha, P, cs);
        return P - 3e8;
    }, 1500.0, 2700.0, 0.0, 1e-14, "test density");
    const double dx = 1e-3, G = 2.6e10;
    const auto lattice = cubic_lattice<3>(Vec<3>(-4e-3, -4e-3, -4e-3), {8, 8, 8}, dx);
    auto p = uniform_particles<3>(porous_solid, lattice, dx, rho, 0.0);
    Tensor3 S0 = Tensor3::Zero();
    S0(0, 1) = S0(1, 0) = 2e7, S0(0, 0) = 1e7, S0(1, 1) = -1e7;
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.distention[i] = alpha;
        p.v[i] = -100.0 * p.x[i];
        p.S[i] = S0;
    }
    p.configure({.rho_floor = 1.0, .h_min = 1e-5, .h_max = 1.0});
    for (double& h : p.h) h = 1.2 * dx;
    const StrengthParameters strength{G, 1e12, 1e12, {}};
    HydroOptions hydro;
    hydro.gradient = GradientForm::corrected;
    NeighbourSearch<3> search;
    search.build(p.x, p.h, Box<3>());
    compute_hydro_rates<3, CubicSpline<3>>(p, search.pairs(), Box<3>(), materials, hydro, strength);
    distention_rates(p, [&](std::size_t) -> const Porous& { return eos; });
    int checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.x[i].cwiseAbs().maxCoeff() > 1.6e-3) continue;  // the interior, away from the surface
        ++checked;
        EXPECT_LT(p.ddistention_dt[i], 0.0);
        const Tensor3 expected = -(p.ddistention_dt[i] / alpha) * S0;
        EXPECT_LT((p.dS_dt[i] - expected).norm(), 1e-6 * expected.norm()) << i;
        EXPECT_NEAR(p.c_signal[i], longitudinal_speed(p.cs[i], G / alpha, rho), 1e-9 * p.c_signal[i]);
    }
    EXPECT_GT(checked, 20);
}

// Two porous blocks collide at 600 m/s and crush: momentum is conserved to round-off, total
// energy to the integrator's accuracy (falling at second order with dt).
TEST(Porosity, ConservationWhileCrushing) {
    const Porous eos(Tillotson(tillotson_material("aluminum_Melosh1989")), aluminium_pores());
    const Materials materials(eos);
    const double dx = 1e-3, rho0 = 2700.0 / 1.275;
    auto p = uniform_particles<2>(porous_gas, cubic_lattice<2>(Vec<2>(-0.012, 0.0), {24, 8}, dx), dx, rho0, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.distention[i] = 1.275;
        p.v[i] = Vec<2>(p.x[i][0] < 0.0 ? 600.0 : -600.0, p.x[i][0] < 0.0 ? 40.0 : -20.0);
    }
    Box<2> box;
    p.configure({.rho_floor = 0.01 * rho0, .h_min = 1e-5, .h_max = 1.0});
    for (double& h : p.h) h = 1.2 * dx;
    Leapfrog<2> leapfrog(1.2, {}, {}, &materials);
    NeighbourSearch<2> search;
    HydroOptions hydro;
    hydro.gradient = GradientForm::standard;  // (the normalised one needs its c_i field sized)
    const auto drifts = [&](double dt, int steps) {
        auto q = p;
        const auto rates = [&] {
            search.build(q.x, q.h, box);
            compute_hydro_rates<2, CubicSpline<2>>(q, search.pairs(), box, materials, hydro);
            distention_rates(q, [&](std::size_t) -> const Porous& { return eos; });
        };
        const Drift d = step_and_measure(q, rates, leapfrog, box, dt, steps, EnergyScale::kinetic);
        double crushed = 0.0;
        for (double a : q.distention) crushed += a < 1.1 ? 1.0 / q.size() : 0.0;
        return std::array<double, 3>{d.momentum, d.energy, crushed};
    };
    const auto coarse = drifts(2e-8, 150), fine = drifts(1e-8, 300);
    std::printf("crushing blocks: momentum %.2e, energy %.3e -> %.3e, crushed fraction %.3f\n", coarse[0],
                coarse[1], fine[1], coarse[2]);
    EXPECT_GT(coarse[2], 0.1);  // it did crush
    EXPECT_LT(coarse[0], 1e-13);
    EXPECT_LT(coarse[1], 6e-4);  // ~3x the measured (printed above)
    EXPECT_LT(fine[1], 0.35 * coarse[1]);
}

// The compaction problem at 400 particles per plate: the errors against the exact two-wave
// solution, bounds a few times the measured (docs/validation.md), and first-order convergence
// of the smeared fronts (the error halves from 200 to 400).
TEST(Problems, CompactionWavesMatchTheExactSolution) {
    const auto coarse = run_ok("compaction", "N=200 out=" + fresh_dir("compaction-200"));
    const auto r = run_ok("compaction", "out=" + fresh_dir("compaction"));
    EXPECT_LT(std::abs(r.value("U_e_err")), 0.03);
    EXPECT_LT(std::abs(r.value("U_c_err")), 0.01);
    EXPECT_LT(std::abs(r.value("rho_err")), 1e-4);
    EXPECT_LT(std::abs(r.value("P_err")), 3e-3);
    EXPECT_LT(std::abs(r.value("u_err")), 1e-4);
    EXPECT_LT(std::abs(r.value("alpha_err")), 1e-6);
    EXPECT_LT(std::abs(r.value("P_e_err")), 1e-5);
    EXPECT_LT(std::abs(r.value("energy_drift")), 3e-5);
    EXPECT_GT(std::abs(coarse.value("U_e_err")) / std::abs(r.value("U_e_err")), 1.6);
}

// The gypsum sphere (run 1) at a coarse resolution, to 40 us: crushed under the projectile,
// broken by damage into a largest piece well below the whole. Bands a few times around
// the measured (docs/validation.md; coarser than the default, so m_l is smaller than there).
TEST(Problems, GypsumSphereCrushesAndBreaks) {
    const auto r = run_ok("gypsum", "resolution=8 t_end=4e-5 dt_out=2e-5 out=" + fresh_dir("gypsum"));
    EXPECT_GT(r.value("largest_fraction"), 0.1);
    EXPECT_LT(r.value("largest_fraction"), 0.35);
    EXPECT_GT(r.value("largest_fraction_half_time"), r.value("largest_fraction"));
    EXPECT_GT(r.value("damaged_fraction"), 0.6);
    EXPECT_LT(r.value("damaged_fraction"), 0.9);
    EXPECT_GT(r.value("crushed_fraction"), 0.03);
    EXPECT_LT(r.value("crushed_fraction"), 0.15);
    EXPECT_GT(r.value("v_antipode"), 1.2);
    EXPECT_LT(r.value("v_antipode"), 4.0);
    EXPECT_LT(std::abs(r.value("energy_drift")), 2e-4);
}

// P_e = 0: no elastic branch, the pores crush from the first pascal (a fuzz case once
// aborted in GSL's spline on it).
TEST(Porosity, CurveWithoutElasticBranch) {
    PorosityParameters q = aluminium_pores();
    q.P_e = 0.0;
    const CrushCurve curve(q);
    EXPECT_EQ(curve.alpha_e(), 1.275);
    EXPECT_EQ(curve.distention(-1e6), 1.275);
    EXPECT_NEAR(curve.distention(0.5 * 7e8), 1.0 + 0.25 * 0.275, 1e-12);
}

// The compaction problem with that curve (a test that runs a binary: Problems.*, which the
// mutation check runs after building them).
TEST(Problems, CompactionWithoutElasticBranch) {
    const auto r = run_ok("compaction", "P_e=0 N=40 out=" + fresh_dir("compaction-pe0"));
    EXPECT_EQ(r.value("alpha_err"), 0.0);
}

TEST(Hostile, PorousProblemsRefuseImpossibleCurves) {
    expect_rejected("compaction", "alpha_0=0.9", "alpha_0");
    expect_rejected("compaction", "alpha_0=1", "no pores to crush");  // it exited 0 with U_c_err = -0.92
    expect_rejected("compaction", "P_e=8e8", "P_e < P_s");
    expect_rejected("compaction", "c_e=6000", "c_e <= c_s");
    expect_rejected("compaction", "c_s=-5350", "c_s");
    expect_rejected("compaction", "crush_curve=cubic", "crush_curve");
    expect_rejected("compaction", "crush_curve=steep P_t=1e10", "P_t");
    expect_rejected("compaction", "u_piston=5", "piston");
    expect_rejected("gypsum", "P_s=1e6", "P_e < P_s");
    expect_rejected("gypsum", "c_l=1000", "c_l");
    expect_rejected("gypsum", "run=3", "run");
}
