// tests/test_problems.cpp -- the problem binaries end to end: Sod convergence (order and
// a bound at the finest N), the Sedov shock radius, planar Sod in 2-D/3-D, bad input
// rejected with a message and nothing written, the non-finite guard.
#include <gsl/gsl_fit.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "compare/riemann.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

// The Sod and Sedov tests below run with the global step and with individual steps
// (integrator.hpp), at the same bounds.
const char* const schemes[] = {"timestep=global ", "timestep=individual "};
std::string scheme_name(const std::string& scheme) { return scheme.substr(9, scheme.size() - 10); }

TEST(Problems, SodConvergesAtFirstOrder) {
    for (const std::string scheme : schemes) {
        SCOPED_TRACE(scheme);
        const std::string tag = scheme_name(scheme);
        const auto coarse = run_ok("sod", scheme + "N=200 out=" + fresh_dir("sod200" + tag));
        const auto fine = run_ok("sod", scheme + "N=800 out=" + fresh_dir("sod800" + tag));
        const double order = std::log(coarse.value("L1_rho") / fine.value("L1_rho")) / std::log(4.0);
        EXPECT_GE(order, 0.8) << "L1_rho " << coarse.value("L1_rho") << " -> " << fine.value("L1_rho");
        EXPECT_LT(fine.value("L1_rho"), 8e-3);  // measured: docs/validation.md
        EXPECT_LT(fine.value("L1_v"), 2e-2);
        EXPECT_LT(fine.value("L1_P"), 8e-3);
    }
}

// The viscosity switch (viscosity.hpp H13) in the Sod tube at t = 0.2 (the columns of a 1-D
// snapshot: id x v m rho u P cs h alpha_visc; the window [0, 1] of a periodic tube): alpha
// stays at alpha_min in both undisturbed states, rises at the shock, and behind it decays
// on tau = h/(l c). A particle a distance d behind the shock was shocked d / (U_s - u*)
// ago, so between the contact and the shock ln(alpha - alpha_min) grows along x with slope
// 1 / ((U_s - u*) tau), fitted by least squares (GSL).
TEST(Problems, SodViscositySwitchRisesAtTheShockAndDecaysOnItsTime) {
    const double t = 0.2, x0 = 0.5, alpha_min = 0.1, l = 0.1;
    const shatter::RiemannSolution exact({1.0, 0.0, 1.0}, {0.125, 0.0, 0.1}, 1.4, 1.4);
    const double x_shock = x0 + exact.shock_or_head_speed(+1.0) * t, x_contact = x0 + exact.u_star() * t;
    const double x_head = x0 + exact.shock_or_head_speed(-1.0) * t;
    for (const std::string scheme : schemes) {
        SCOPED_TRACE(scheme);
        const std::string dir = fresh_dir("sod_switch" + scheme_name(scheme));
        const auto r = run_ok("sod", scheme + "N=800 alpha_switch=true out=" + dir);
        EXPECT_LT(r.value("L1_rho"), 8e-3);  // the bound of the fixed alpha (SodConvergesAtFirstOrder)
        double undisturbed = 0.0, peak = 0.0, tau = 0.0;
        std::vector<double> xs, ys;
        for (const auto& row : read_table(dir + "/snap_0004.dat")) {
            const double x = row.at(1), cs = row.at(7), h = row.at(8), alpha = row.at(9);
            const bool ahead = x > 0.0 && x < 1.0 && (x < x_head - 0.05 || x > x_shock + 0.1);
            if (ahead) undisturbed = std::max(undisturbed, std::abs(alpha - alpha_min));
            if (std::abs(x - x_shock) < 0.03) peak = std::max(peak, alpha);
            if (x > x_contact + 0.02 && x < x_shock - 0.03) {  // the plateau, away from both fronts
                xs.push_back(x);
                ys.push_back(std::log(alpha - alpha_min));
                tau += h / (l * cs);
            }
        }
        EXPECT_LT(undisturbed, 1e-5);  // measured 2e-6 (the weak waves of the smoothed jump)
        EXPECT_GT(peak, 0.4);  // measured ~0.5: docs/validation.md; at most 0.58 (note 01 sec. 1.7)
        const double n = static_cast<double>(xs.size());
        ASSERT_GE(n, 20);
        double intercept, slope, c00, c01, c11, sum_sq;
        gsl_fit_linear(xs.data(), 1, ys.data(), 1, xs.size(), &intercept, &slope, &c00, &c01, &c11, &sum_sq);
        const double tau_measured = 1.0 / (slope * (exact.shock_or_head_speed(+1.0) - exact.u_star()));
        // measured 1.05 / 1.07 (global / individual): the small source the plateau still sees
        EXPECT_NEAR(tau_measured / (tau / n), 1.0, 0.2) << "tau " << tau_measured << " against h/(l c) " << tau / n;
    }
}

// The switch held at alpha_min = alpha_max is the fixed viscosity: the same steps and the
// same state, bit for bit (its alpha column aside), with either time-step scheme.
TEST(Problems, ViscositySwitchAtItsCeilingIsTheFixedAlpha) {
    for (const std::string scheme : schemes) {
        SCOPED_TRACE(scheme);
        const std::string fixed_dir = fresh_dir("sod_fixed" + scheme_name(scheme));
        const std::string held_dir = fresh_dir("sod_held" + scheme_name(scheme));
        const auto fixed = run_ok("sod", scheme + "N=400 out=" + fixed_dir);
        const auto held = run_ok("sod", scheme + "N=400 alpha_switch=true alpha_min=1 out=" + held_dir);
        EXPECT_EQ(fixed.result.at("steps"), held.result.at("steps"));
        const auto a = read_table(fixed_dir + "/snap_0004.dat"), b = read_table(held_dir + "/snap_0004.dat");
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t k = 0; k < a.size(); ++k) {
            ASSERT_EQ(a[k].size() + 1, b[k].size());
            for (std::size_t c = 0; c < a[k].size(); ++c) ASSERT_EQ(a[k][c], b[k][c]) << "row " << k << " column " << c;
            EXPECT_EQ(b[k].back(), 1.0);
        }
    }
}

TEST(Problems, SodPlanarTubeIn2DAnd3D) {
    for (const std::string scheme : schemes) {
        SCOPED_TRACE(scheme);
        const std::string tag = scheme_name(scheme);
        const auto two = run_ok("sod", scheme + "dim=2 N=200 out=" + fresh_dir("sod2d" + tag));
        EXPECT_LT(two.value("L1_rho"), 3e-2);
        const auto three = run_ok("sod", scheme + "dim=3 N=100 width=6 out=" + fresh_dir("sod3d" + tag));
        EXPECT_LT(three.value("L1_rho"), 5e-2);
    }
}

// Two thresholds (as for Sod): the error at the finer resolution, and that it falls
// (first order: the shell runs ~h ahead). Measured values: docs/validation.md, make bench.
TEST(Problems, SedovShockRadiusWithinThreePercentAndConverging) {
    for (const std::string scheme : schemes) {
        SCOPED_TRACE(scheme);
        const std::string tag = scheme_name(scheme);
        const auto coarse = run_ok("sedov", scheme + "dim=2 N=96 t_end=0.09 out=" + fresh_dir("sedov96" + tag));
        const auto fine = run_ok("sedov", scheme + "dim=2 N=192 t_end=0.09 out=" + fresh_dir("sedov192" + tag));
        EXPECT_LT(std::abs(fine.value("R_err")), 0.03)
            << "R_mass " << fine.value("R_mass") << " exact " << fine.value("R_exact");
        EXPECT_LT(std::abs(fine.value("R_err")), 0.5 * std::abs(coarse.value("R_err")));
        EXPECT_LT(fine.value("L1_rho"), 0.5 * coarse.value("L1_rho"));
        EXPECT_NEAR(fine.value("R_exact"), 1.1537870875 * std::sqrt(0.09), 1e-6);
    }
}

// The blast at gamma = 1.4 (a thinner shell, compression 6): the default tuned on 5/3 must
// hold here too. R = 1.0040 sqrt(t) (tests/reference/08b_sedov_constants.dat).
TEST(Problems, SedovAtGammaOnePointFourConverges) {
    for (const std::string scheme : schemes) {
        SCOPED_TRACE(scheme);
        const std::string tag = scheme_name(scheme);
        const std::string args = scheme + "dim=2 t_end=0.09 gamma=1.4 out=";
        const auto coarse = run_ok("sedov", "N=96 " + args + fresh_dir("sedov14-96" + tag));
        const auto fine = run_ok("sedov", "N=192 " + args + fresh_dir("sedov14-192" + tag));
        EXPECT_NEAR(fine.value("R_exact"), 1.0040216061 * std::sqrt(0.09), 1e-6);
        EXPECT_LT(std::abs(fine.value("R_err")), 0.06);
        EXPECT_LT(std::abs(fine.value("R_err")), 0.75 * std::abs(coarse.value("R_err")));
        EXPECT_LT(fine.value("L1_rho"), 0.8 * coarse.value("L1_rho"));
    }
}

// 3-D: the all-particle L1 and the shock radius at 32^3 (energy in the 8 central particles).
TEST(Problems, SedovThreeDimensional) {
    for (const std::string scheme : schemes) {
        SCOPED_TRACE(scheme);
        const auto r = run_ok("sedov", scheme + "N=32 out=" + fresh_dir("sedov3d" + scheme_name(scheme)));
        EXPECT_LT(r.value("L1_rho_particles"), 0.2);
        EXPECT_LT(std::abs(r.value("R_err")), 0.05);
        EXPECT_GT(r.value("R_err"), 0.0);  // the shell runs ahead, it does not lag
    }
}

// Individual steps (integrator.hpp). A uniform gas at rest: every particle has the same
// step, so all are on one level and the run is the global step's, bit for bit (the same
// steps, N updates a step, the same snapshot file).
TEST(Problems, UniformStateWithIndividualStepsIsTheGlobalStep) {
    const std::string args = "dim=2 N=64 p_left=0.1 rho_left=0.125 spacing_ratio=1 t_end=0.05 dt_out=0.05 ";
    const std::string global_dir = fresh_dir("uniform-global"), blocks_dir = fresh_dir("uniform-individual");
    const auto global = run_ok("sod", args + "timestep=global out=" + global_dir);
    const auto blocks = run_ok("sod", args + "timestep=individual out=" + blocks_dir);
    EXPECT_EQ(blocks.value("steps"), global.value("steps"));
    EXPECT_EQ(blocks.value("updates"), blocks.value("particles") * blocks.value("steps"));
    const auto text = [](const std::string& path) {
        std::ifstream in(path);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    const std::string final_global = text(global_dir + "/snap_0001.dat");
    EXPECT_GT(final_global.size(), 1000u);
    EXPECT_EQ(text(blocks_dir + "/snap_0001.dat"), final_global);
}

// The energy of the 3-D blast with individual steps, and that the limiter matters: without
// it a cold particle on a long step sits through the shock's arrival. At courant = 0.15 (at
// 0.3 the error is a few 1e-3: docs/validation.md). Measured: docs/validation.md, make bench.
TEST(Problems, SedovEnergyWithIndividualSteps) {
    const std::string args = "N=32 timestep=individual courant=0.15 ";
    const auto energy_error = [](const std::string& dir) {
        const auto rows = read_table(dir + "/conserved.dat");
        return rows.back()[10] / rows.front()[10] - 1.0;  // E_tot
    };
    const std::string on = fresh_dir("sedov-energy"), off = fresh_dir("sedov-energy-off");
    const auto limited = run_ok("sedov", args + "out=" + on);
    EXPECT_LT(std::abs(energy_error(on)), 1e-3);
    run_ok("sedov", args + "step_limiter=false out=" + off);
    EXPECT_GT(std::abs(energy_error(off)), 0.03);
    // most particles skip most substeps (were every one updated on each, the ratio would be 1)
    EXPECT_LT(limited.value("updates"), 0.25 * limited.value("particles") * limited.value("steps"));
}

// A strong planar shock (Toro 1997 test 3: pressure ratio 1e5, one lattice): first order
// in the velocity with the normalised gradient (the plain gradient does not converge here).
TEST(Problems, StrongPlanarShockConverges) {
    const std::string args = "p_left=1000 p_right=0.01 rho_right=1 spacing_ratio=1 t_end=0.012 dt_out=0.012 out=";
    const auto coarse = run_ok("sod", "N=400 " + args + fresh_dir("strong400"));
    const auto fine = run_ok("sod", "N=1600 " + args + fresh_dir("strong1600"));
    const double order = std::log(coarse.value("L1_v") / fine.value("L1_v")) / std::log(4.0);
    EXPECT_GT(order, 0.7) << coarse.value("L1_v") << " -> " << fine.value("L1_v");
    EXPECT_LT(fine.value("L1_v"), 0.06);  // of u* = 19.6
    EXPECT_LT(fine.value("L1_P"), 6.0);   // of p* = 461
}

// The Noh implosion (2-D): the shocked density 16 and the shock radius t/3. The normalised
// gradient over-compresses here, and more at higher resolution (lecture note 01 sec. 1.6):
// this bound holds the present bias, it does not bless it.
TEST(Problems, NohImplosion) {
    const auto r = run_ok("noh", "N=50 out=" + fresh_dir("noh"));
    EXPECT_NEAR(r.value("rho_err"), 0.0, 0.06);
    EXPECT_NEAR(r.value("R_err"), 0.0, 0.08);
}

// A planar impact with Tillotson and strength (basalt on basalt at 4 km/s, iron at 3 km/s,
// and basalt at 2 km/s with Collins' pressure-dependent strength and damage D = 0.5): the
// shocked state against the Rankine-Hugoniot jump conditions (hugoniot.hpp). The
// deviatoric stress at yield is 3-25% of sigma_xx here (melt-softened), so the bound on
// sigma_err also checks the yield strength, its melt softening, Collins and the blend.
TEST(Problems, FlyerPlateMatchesTheJumpConditions) {
    for (const std::string args : {"", "material=iron_Melosh1989 G=8e10 Y=1e9 u_melt=1e6 v_impact=3000",
                                   "strength=collins v_impact=2000 damage=0.5 mu_d=0.1"}) {
        const auto r = run_ok("flyer", args + " out=" + fresh_dir("flyer"));
        EXPECT_LT(std::abs(r.value("rho_err")), 3e-3) << args;
        EXPECT_LT(std::abs(r.value("P_err")), 1e-2) << args;
        EXPECT_LT(std::abs(r.value("sigma_err")), 1e-2) << args;
        EXPECT_LT(std::abs(r.value("U_err")), 1.2e-2) << args;
        EXPECT_LT(std::abs(r.value("energy_drift")), 1e-4) << args;
    }
}

TEST(Problems, BadInputIsRejectedWithAMessage) {
    expect_rejected("sod", "N=-5", "parameter N=-5 is invalid; allowed: integer [16, ");
    expect_rejected("sod", "gamma=1", "parameter gamma=1 is invalid; allowed: real [1.0001, 10]");
    expect_rejected("sod", "t_end=0", "parameter t_end=0 is invalid; allowed: real [1e-12, 1e+12]");
    expect_rejected("sod", "t_end=-1", "parameter t_end=-1 is invalid");
    expect_rejected("sod", "kernel=gauss", "allowed: cubic|wendland2|wendland4");
    expect_rejected("sod", "gama=1.4", "unknown parameter 'gama' (command line); did you mean 'gamma'?");
    expect_rejected("disruption", "weibul_m=9", "did you mean 'weibull_m'?");
    expect_rejected("disruption", "reoslution=8", "did you mean 'resolution'?");  // two neighbours swapped
    expect_rejected("sod", "pressure=1", "unknown parameter 'pressure' (command line); allowed: ");  // no near key
    expect_rejected("sod", "N=12.5", "parameter N=12.5 is invalid");
    expect_rejected("sod", "rho_left=-1", "parameter rho_left=-1 is invalid");
    expect_rejected("sod", "N=804", "N must be a multiple of 8");
    expect_rejected("sod", "params=/nonexistent/file.par", "cannot read parameter file");
    expect_rejected("sod", "N", "is not of the form key=value");
    expect_rejected("sedov", "dim=1", "parameter dim=1 is invalid");
    expect_rejected("sedov", "N=-32", "parameter N=-32 is invalid");
    expect_rejected("sod", "gradient=corrected", "gradient=corrected is for solids");
    expect_rejected("rings", "r_in=0.05", "r_in must be smaller than r_out");
    expect_rejected("rings", "offset=0.03", "offset must exceed r_out");
    expect_rejected("plate", "stress_form=monaghan", "allowed: central|gray");
    expect_rejected("cliff", "t_end=2", "use t_tau");
    expect_rejected("cliff", "friction=coulomb", "allowed: constant|inertial");
    expect_rejected("cliff", "a=-1", "parameter a=-1 is invalid");
    expect_rejected("gravity", "thetas=0.5,x", "thetas: 'x' is not an angle");
    expect_rejected("collapse", "gravity=fmm", "allowed: tree|direct");
    expect_rejected("flyer", "Y=1e8 v_impact=1000", "slower than the elastic precursor");
    expect_rejected("flyer", "strength=collins Y_M=1e6", "Y_M must exceed the cohesion");
    expect_rejected("flyer", "t_end=1", "set the end time with run_to");
    // the problem's name once: "compaction: error: set the end time ...", not "compaction: error: compaction: ..."
    expect_rejected("compaction", "dt_out=1", "compaction: error: set the end time with run_to");
    expect_rejected("noh", "N=5", "parameter N=5 is invalid");
}

// A glancing collision (offset in y, so the rings carry angular momentum), coarse and
// short: momentum and angular momentum to round-off (corrected gradient, central
// artificial stress), energy to ~5x the measured (docs/validation.md).
TEST(Problems, RingsConserveMomentumAngularMomentumAndEnergy) {
    const auto r = run_ok("rings", "dx=2e-3 offset_y=0.03 t_end=1e-4 dt_out=1e-4 out=" +
                                            fresh_dir("rings-conserve"));
    EXPECT_LT(r.value("momentum_drift"), 1e-13);
    EXPECT_LT(r.value("angular_drift"), 1e-13);
    EXPECT_LT(std::abs(r.value("energy_drift")), 2e-5);
}

// Through contact and rebound at dx = 1.5 mm: with artificial stress the rings come back
// whole and no pair closes below half a spacing; without it the tensile instability
// pulls particles together (the measured values: lecture note 04; at dx = 1 mm the rings
// break into 10 pieces, see the note of lecture 04).
TEST(Problems, RingsReboundWholeOnlyWithArtificialStress) {
    const std::string args = "dx=1.5e-3 t_end=3e-4 dt_out=3e-4 out=";
    const auto with = run_ok("rings", args + fresh_dir("rings-on"));
    const auto without = run_ok("rings", args + fresh_dir("rings-off") + " stress_eps=0");
    EXPECT_EQ(with.value("whole"), 1.0);
    EXPECT_GT(with.value("restitution"), 0.5);
    EXPECT_GT(with.value("closest_min_dx"), 0.5);
    EXPECT_LT(without.value("closest_min_dx"), 0.3);
}

TEST(Problems, ParameterFileIsReadAndCommandLineWins) {
    const std::string dir = fresh_dir("parfile");
    fs::create_directories(dir);
    const std::string file = dir + "/run.par";
    {
        std::ofstream f(file);
        f << "# a parameter file\nN = 160   # comment\nt_end = 0.1\n";
    }
    const auto r = run_ok("sod", "params=" + file + " t_end=0.05 out=" + dir + "/out");
    EXPECT_EQ(r.result.at("particles"), "180");  // 160 + 160/8 particles
    std::ifstream written(dir + "/out/params.txt");
    std::string text((std::istreambuf_iterator<char>(written)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("t_end = 0.05    # [s]"), std::string::npos) << text;
    EXPECT_NE(text.find("N = 160"), std::string::npos) << text;
}

TEST(Problems, NonFiniteGuardStopsAndKeepsLastGoodSnapshot) {
    const std::string dir = fresh_dir("nan");
    const auto r = run_problem("sod", "N=160 dt_out=0.01 inject_nan_step=60 out=" + dir);
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("non-finite v of particle id"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("(step 60)"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(dir + "/snap_0000.dat"));
    EXPECT_TRUE(fs::exists(dir + "/conserved.dat"));
    EXPECT_FALSE(fs::exists(dir + "/result.txt"));
    for (const auto& entry : fs::directory_iterator(dir)) {
        EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
    }
}

// The cantilever plate (Vf = 0.01: small amplitude, where thin-plate theory holds), one
// and a half periods. The error falls at about first order with H/dx (docs/validation.md,
// make bench): here the bound at H/dx = 10 and the fall.
TEST(Problems, PlatePeriodWithinTenPercentAndConverging) {
    const std::string args = "Vf=0.01 t_end=0.35 dt_out=0.35 out=";
    const auto coarse = run_ok("plate", "ny=5 " + args + fresh_dir("plate5"));
    const auto fine = run_ok("plate", "ny=10 " + args + fresh_dir("plate10"));
    std::printf("plate period error: %+.2f%% (H/dx = 5), %+.2f%% (H/dx = 10)\n",
                100 * coarse.value("period_err"), 100 * fine.value("period_err"));
    EXPECT_NEAR(fine.value("period_exact"), 0.25403, 1e-4);
    EXPECT_LT(std::abs(fine.value("period_err")), 0.10);
    EXPECT_LT(std::abs(fine.value("period_err")), 0.5 * std::abs(coarse.value("period_err")));
    EXPECT_LT(std::abs(fine.value("energy_drift")), 1e-4);
}

// A granular heap (D = 1, Y = mu P) with 15 degree sides on a frictional floor under
// gravity: with mu = tan 20.9 deg it stays at rest; with mu = 0 (a fluid) it spreads.
// Bounds about 3x what lecture note 05 reports for this set-up (lattice perturbed by
// 0.1 dx, seed 1).
TEST(Problems, GranularHeapRestsWithFrictionAndSpreadsWithout) {
    const std::string args = "shape=heap a=0.25 n=10 slope=15 out=";
    const auto rest = run_ok("cliff", args + fresh_dir("heap-rest"));
    const auto fluid = run_ok("cliff", args + fresh_dir("heap-fluid") + " mu_d=0");
    EXPECT_LT(rest.value("max_speed_over_sqrt_gH"), 1e-2);
    EXPECT_LT(std::abs(rest.value("height_change_over_H0")), 1e-3);
    EXPECT_LT(std::abs(rest.value("spread_over_L0")), 5e-3);
    EXPECT_GT(fluid.value("spread_over_L0"), 0.3);
    EXPECT_LT(std::abs(rest.value("energy_drift")), 1e-3);
}

// A heap steeper than the friction angle fails and settles to a flank a little below it
// (from 35 deg, for atan(mu_d) = 20.9 deg); with mu_d = 0.7 (35 deg) the same heap keeps
// its slope (lecture note 05 has the measured flanks).
TEST(Problems, SteepHeapSettlesNearTheFrictionAngle) {
    const std::string args = "shape=heap a=0.4 n=10 slope=35 out=";
    const auto slumps = run_ok("cliff", args + fresh_dir("heap-steep"));
    const auto holds = run_ok("cliff", args + fresh_dir("heap-rough") + " mu_d=0.7");
    EXPECT_GT(slumps.value("flank_slope_deg"), 0.72 * slumps.value("repose_deg"));
    EXPECT_LT(slumps.value("flank_slope_deg"), 0.96 * slumps.value("repose_deg"));
    EXPECT_NEAR(holds.value("flank_slope_deg"), 35.0, 2.0);
    EXPECT_LT(slumps.value("max_speed_over_sqrt_gH"), 2e-2);
}

// The column collapse comes to rest, with less friction it runs further, and it keeps
// its energy books (released potential energy = heat + what is left moving).
TEST(Problems, CliffCollapseStopsAndRunsFurtherWithLessFriction) {
    const std::string args = "a=1 n=12 out=";
    const auto base = run_ok("cliff", args + fresh_dir("cliff-base"));
    const auto rough = run_ok("cliff", args + fresh_dir("cliff-rough") + " mu_d=0.6");
    EXPECT_LT(base.value("kinetic_left"), 1e-3);
    EXPECT_GT(base.value("runout"), rough.value("runout") + 0.2);
    EXPECT_LT(std::abs(base.value("energy_drift")), 1e-3);
}

// mu(I) (friction=inertial) is mu_s at rest and more where the flow shears: the same column
// runs out less than with the constant mu_s, and still comes to rest with its energy books
// closed. The 3-D slab (periodic across its width) does the same.
TEST(Problems, CliffWithInertialFrictionAndInThreeDimensions) {
    const auto constant = run_ok("cliff", "a=1 n=12 out=" + fresh_dir("cliff-const"));
    const auto inertial = run_ok("cliff", "a=1 n=12 friction=inertial out=" + fresh_dir("cliff-muI"));
    EXPECT_LT(inertial.value("runout"), constant.value("runout") - 0.02);
    EXPECT_GT(inertial.value("runout"), 0.7 * constant.value("runout"));
    EXPECT_LT(inertial.value("kinetic_left"), 1e-3);
    EXPECT_LT(std::abs(inertial.value("energy_drift")), 1e-3);
    const auto slab = run_ok("cliff", "a=1 n=8 dim=3 width=6 out=" + fresh_dir("cliff-3d"));
    EXPECT_LT(slab.value("kinetic_left"), 1e-3);
    EXPECT_LT(std::abs(slab.value("energy_drift")), 1e-3);
    EXPECT_GT(slab.value("runout"), 0.8);
    EXPECT_LT(slab.value("runout"), 1.8);
}

// The options no other run uses: Balsara, conductivity, an evolved h and the Wendland
// kernels, on the Sod tube (each must keep its accuracy near the default's).
TEST(Problems, SodWithTheOtherOptions) {
    const auto a = run_ok("sod", "N=400 balsara=true alpha_u=1 h_evolution=divergence kernel=wendland2 "
                                 "h_factor=1.6 out=" + fresh_dir("sod-options"));
    EXPECT_LT(a.value("L1_rho"), 2.5e-2);
    EXPECT_LT(a.value("L1_v"), 6e-2);
    const auto b = run_ok("sod", "N=400 kernel=wendland4 h_factor=1.9 out=" + fresh_dir("sod-w4"));
    EXPECT_LT(b.value("L1_rho"), 2.5e-2);
    EXPECT_LT(b.value("L1_v"), 6e-2);
}

// Self-gravitating collapse (Evrard 1988), direct summation, Plummer softening with a fixed
// eps: the total energy (kinetic + internal + gravitational) is conserved to the accuracy
// of the integrator, and that error falls at second order with the step. (With kernel
// softening eps_ij = (h_i + h_j)/2 it drifts by ~3% of |W|: the terms of an adaptive
// softening length are not in the code; lecture note 06.) The test prints both drifts.
TEST(Problems, CollapseConservesEnergyToTheIntegratorsAccuracy) {
    const std::string args = "n=10 gravity=direct softening=plummer t_end=1.2 dt_out=1.2 out=";
    const auto coarse = run_ok("collapse", args + fresh_dir("collapse-c") + " courant=0.3 accel_factor=0.3");
    const auto fine = run_ok("collapse", args + fresh_dir("collapse-f") + " courant=0.15 accel_factor=0.15");
    std::printf("collapse energy drift (of |W0|): %.3e (C = 0.3), %.3e (C = 0.15)\n",
                coarse.value("energy_drift_max"), fine.value("energy_drift_max"));
    EXPECT_LT(coarse.value("energy_drift_max"), 2e-3);
    EXPECT_GT(coarse.value("energy_drift_max") / fine.value("energy_drift_max"), 3.0);
}

// The same collapse with kernel softening, whose eps follows h: with its h-terms (softening.hpp
// G7) the energy drift falls with the step as with a fixed softening; without them it
// stays at the level of the missing terms.
TEST(Problems, CollapseWithKernelSofteningConservesEnergyWithItsHTerms) {
    const std::string args = "n=10 gravity=direct softening=kernel t_end=1.2 dt_out=1.2 out=";
    const auto coarse = run_ok("collapse", args + fresh_dir("collapse-kc") + " courant=0.3 accel_factor=0.3");
    const auto fine = run_ok("collapse", args + fresh_dir("collapse-kf") + " courant=0.15 accel_factor=0.15");
    const auto without = run_ok("collapse", args + fresh_dir("collapse-kn") + " courant=0.3 accel_factor=0.3 h_terms=false");
    const double c = coarse.value("energy_drift_max"), f = fine.value("energy_drift_max");
    const double off = without.value("energy_drift_max");
    std::printf("kernel-softened collapse energy drift (of |W0|): %.3e (C = 0.3), %.3e (C = 0.15), %.3e without h-terms\n",
                c, f, off);
    EXPECT_LT(c, 2e-3);
    EXPECT_GT(c / f, 2.5);
    EXPECT_GT(off / c, 20.0);
}

// The static sphere: the tree at theta = 0.5 with quadrupoles against direct summation.
TEST(Problems, GravityTreeErrorAtThetaHalf) {
    const auto r = run_ok("gravity", "N=3000 thetas=0.5 out=" + fresh_dir("gravity"));
    EXPECT_LT(r.value("tree_err_theta05"), 1.5e-3);
    EXPECT_LT(r.value("a_err_analytic"), 0.13);  // Poisson noise of 3000 random points (seeds 1-4: 0.096-0.109)
}

// The progress line of a long run: printed every progress_every seconds of wall time with
// t / t_end, step, dt, its limiter, updates/s and an ETA; quiet=true turns it off.
TEST(Problems, ProgressLineAndQuiet) {
    const auto loud = run_ok("sod", "N=400 progress_every=0.001 out=" + fresh_dir("sod-progress"));
    const auto at = loud.output.find("sod: progress t/t_end = ");
    ASSERT_NE(at, std::string::npos) << loud.output;
    const std::string line = loud.output.substr(at, loud.output.find('\n', at) - at);
    for (const char* part : {" step ", " dt = ", " s (", " updates/s", " ETA "}) {
        EXPECT_NE(line.find(part), std::string::npos) << line;
    }
    const auto quiet = run_ok("sod", "N=400 progress_every=0.001 quiet=true out=" + fresh_dir("sod-quiet"));
    EXPECT_EQ(quiet.output.find("progress"), std::string::npos);
    EXPECT_EQ(quiet.value("L1_rho"), loud.value("L1_rho"));  // output only: the same run
}

// restart=snap_NNNN.dat continues a run from the state written beside the snapshot: a run
// to t2 and a run to t1 restarted to t2 end in the same snapshot and conserved.dat, byte
// for byte -- a gas (sod, 1-D) and a fracturing solid (nakamura: 3-D, strength, damage,
// flaws dealt from a seed, two materials). The times are binary fractions, so that the
// snapshot times of both runs are the same sums of dt_out.
namespace {
std::string file_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
void expect_restart_bitwise(const std::string& problem, const std::string& args, double dt_out) {
    char t1[64], t2[64], dt[64];
    std::snprintf(t1, sizeof t1, "%.17g", 2 * dt_out);
    std::snprintf(t2, sizeof t2, "%.17g", 4 * dt_out);
    std::snprintf(dt, sizeof dt, "%.17g", dt_out);
    const std::string common = args + " dt_out=" + dt + " quiet=true";
    const std::string whole = fresh_dir(problem + "-whole"), first = fresh_dir(problem + "-first"),
                      rest = fresh_dir(problem + "-rest");
    run_ok(problem, common + " t_end=" + t2 + " out=" + whole);
    run_ok(problem, common + " t_end=" + t1 + " out=" + first);
    const auto r = run_ok(problem, common + " t_end=" + t2 + " out=" + rest + " restart=" + first + "/snap_0002.dat");
    for (const char* name : {"/snap_0004.dat", "/conserved.dat"}) {
        const std::string a = file_text(whole + name), b = file_text(rest + name);
        EXPECT_FALSE(a.empty()) << problem << name;
        EXPECT_TRUE(a == b) << problem << name << " differs after the restart";
    }
    EXPECT_FALSE(std::filesystem::exists(rest + "/snap_0001.dat"));  // it began where the first run ended
    EXPECT_EQ(r.result.at("steps"), run_ok(problem, common + " t_end=" + t2 + " out=" + whole).result.at("steps"));
}
}  // namespace

TEST(Problems, RestartContinuesBitForBit) {
    expect_restart_bitwise("sod", "", 0.0625);
    expect_restart_bitwise("nakamura", "resolution=6", 1.9073486328125e-06);  // 2^-19 s
    // individual steps: a snapshot ends a block, where every particle is synchronised
    expect_restart_bitwise("sedov", "dim=2 N=48 timestep=individual", 0.01);
    // gravity on its own step: a snapshot ends a gravity step; a_grav is in the state
    expect_restart_bitwise("collapse", "n=10 gravity_step=0.2", 0.0625);
    expect_restart_bitwise("collapse", "n=10 gravity_step=0.2 timestep=individual", 0.0625);
}

// Gravity on its own step (gravity_split.hpp) whose step equals the hydrodynamic one (a tiny
// eta_g: Delta = dt at every step, kick weights 1) is the single-step leapfrog, bit for bit: the
// same snapshots and conserved.dat, the kernel-softened collapse with its h-terms on the tree.
TEST(Problems, GravitySplitWithItsStepEqualToTheHydrodynamicOneIsTheSingleStep) {
    const std::string args = "n=10 t_end=0.5 dt_out=0.25 quiet=true out=";
    const std::string single = fresh_dir("collapse-single"), split = fresh_dir("collapse-split");
    const auto a = run_ok("collapse", args + single + " gravity_step=0");
    const auto b = run_ok("collapse", args + split + " gravity_step=1e-9");
    EXPECT_EQ(b.value("gravity_evaluations"), a.value("gravity_evaluations"));
    for (const char* name : {"/snap_0002.dat", "/conserved.dat"}) {
        EXPECT_TRUE(file_text(single + name) == file_text(split + name)) << name << " differs";
    }
    // a split with two substeps per field (eta_g = 0.2) differs, and keeps the energy to the
    // split's accuracy (measured: docs/validation.md; a field never refreshed would not)
    const auto c = run_ok("collapse", args + fresh_dir("collapse-split2") + " gravity_step=0.2");
    EXPECT_LT(c.value("gravity_evaluations"), 0.6 * a.value("gravity_evaluations"));
    EXPECT_NE(c.value("energy_drift"), a.value("energy_drift"));
    EXPECT_LT(c.value("energy_drift_max"), 4e-3);
}

// vtk=true: each snapshot also as a VTK XML polydata file (vtk_output.hpp), and snapshots.pvd
// lists them with their times. The points and the velocity (a 3-component vector, z = 0 in
// 2-D) are the text snapshot's to its ten digits; their byte counts are the format's. (VTK's
// own reader reads every array back in tests/vtk_check.py, part of make check.)
TEST(Problems, VtkSnapshotsHoldTheTextSnapshot) {
    const std::string dir = fresh_dir("sedov-vtk");
    run_ok("sedov", "dim=2 N=16 t_end=0.02 dt_out=0.01 vtk=true out=" + dir);
    const std::string pvd = file_text(dir + "/snapshots.pvd");
    for (const char* entry : {"timestep=\"0\" part=\"0\" file=\"snap_0000.vtp\"",
                              "timestep=\"0.01\" part=\"0\" file=\"snap_0001.vtp\"",
                              "timestep=\"0.02\" part=\"0\" file=\"snap_0002.vtp\""}) {
        EXPECT_NE(pvd.find(entry), std::string::npos) << entry << " not in\n" << pvd;
    }
    const std::string vtp = file_text(dir + "/snap_0001.vtp");
    const auto snapshot = read_table(dir + "/snap_0001.dat");  // id x y v_x v_y ...
    const std::size_t n = snapshot.size();
    EXPECT_NE(vtp.find("NumberOfPoints=\"" + std::to_string(n) + "\""), std::string::npos);
    EXPECT_NE(vtp.find("Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">0.01<"), std::string::npos);
    const std::size_t data = vtp.find("<AppendedData encoding=\"raw\">\n_") + 31;
    // an appended array's values, by the offset its DataArray declares after `tag`
    const auto block = [&](const std::string& tag, std::size_t count) {
        const std::size_t at = vtp.find(tag);
        EXPECT_NE(at, std::string::npos) << tag;
        const std::size_t offset = std::stoul(vtp.substr(vtp.find("offset=\"", at) + 8));
        std::uint64_t bytes = 0;
        std::memcpy(&bytes, vtp.data() + data + offset, sizeof bytes);
        EXPECT_EQ(bytes, count * sizeof(double)) << tag;
        std::vector<double> values(count);
        std::memcpy(values.data(), vtp.data() + data + offset + sizeof bytes, count * sizeof(double));
        return values;
    };
    const auto points = block("<Points>", 3 * n);
    const auto v = block("Name=\"v\" NumberOfComponents=\"3\"", 3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        for (int d = 0; d < 2; ++d) {
            EXPECT_NEAR(points[3 * i + d], snapshot[i][1 + d], 1e-10 * std::abs(snapshot[i][1 + d]) + 1e-300);
            EXPECT_NEAR(v[3 * i + d], snapshot[i][3 + d], 1e-10 * std::abs(snapshot[i][3 + d]) + 1e-300);
        }
        EXPECT_EQ(points[3 * i + 2], 0.0);
        EXPECT_EQ(v[3 * i + 2], 0.0);
    }
}
