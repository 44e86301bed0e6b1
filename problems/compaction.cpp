// compaction.cpp -- planar compaction of porous aluminium (1-D, P-alpha porosity) against
// the exact two-wave solution: an elastic precursor and a compaction wave (Jutzi, Benz &
// Michel 2008 sec. 5.1; src/compare/hugoniot.hpp compaction_waves).
//
// What it shows: the P-alpha model of porosity.hpp in the one problem whose answer is
// exact: the precursor runs at about the elastic speed c_e and stops at P_e; behind it the
// crush curve compacts the solid to the state that the jump conditions give.
// Run:      make compaction                    (u_p = 458 m/s, 400 particles per plate)
//           make compaction ARGS='N=1600 u_piston=800'
// Set-up:   two plates of porous aluminium (Tillotson aluminum_Melosh1989 matrix,
//           tests/reference/04_tillotson_eos_SI.dat), each L = 1 cm thick, alpha_0 = 1.275,
//           rho0 = rho_s0 / alpha_0, u = 0, P = 0, meet at x = 0 at +-u_p: in the frame of
//           the contact that is a piston at u_p driving into material at rest. Quadratic crush
//           curve P_e = 8e7 Pa, P_s = 7e8 Pa, c_s = 5350 m/s, c_e = 4110 m/s (JBM08 sec. 5.1,
//           the values of miluphcuda's example). No strength: a porous fluid,
//           as JBM08's test. The run ends at 0.6 L/U_e, before the precursor reaches the far
//           ends.
// Exact:    compaction_waves() (src/compare/hugoniot.hpp), printed: U_e, P_e (its plateau), U_c, and
//           rho_1, P_1, alpha_1 behind the compaction wave.
// One wave: a piston fast enough for the compaction wave to overtake the precursor drives it
//           alone (`waves=1` in the result; U_e is then its speed, its front where P > P_1/2,
//           and P_e_err is not measured).
// Measured: the fronts (the largest |x| where P > P_e/2: the precursor; where alpha falls
//           below (alpha_e + alpha_1)/2: the compaction wave) give U = |x|/t + u_p; the
//           medians of rho, P, alpha between 0.2 and 0.8 of the compacted zone, and of P
//           between the two fronts: U_e_err, U_c_err, rho_err, P_err, alpha_err, P_e_err.
// Cost:     pores=off runs the same plates as solid matrix (no comparison), for make bench.
// Output:   output/compaction/{params.txt, snap_*.dat, conserved.dat, profile.dat, exact.dat},
//           `result: ...`; plots/compaction.gp draws P, rho and alpha over the exact ones.
#include <cmath>
#include <vector>

#include "run/problem_name.hpp"
#include "compare/compare.hpp"
#include "eos/eos.hpp"
#include "compare/hugoniot.hpp"
#include "physics/porosity.hpp"
#include "setup/setup.hpp"
#include "run/simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters compaction_parameters() {
    Parameters par(problem_name);
    par.add_int("N", 400, "-", "particles per plate", between(20, 100000));
    par.add_real("L", 0.01, "m", "plate thickness", between(1e-4, 10.0));
    par.add_real("u_piston", 458.0, "m/s", "piston speed (each plate moves at it towards the contact)",
                 between(1.0, 10000.0));
    par.add_choice("material", "aluminum_Melosh1989", tillotson_material_names(), "Tillotson material of the matrix");
    par.add_real("alpha_0", 1.275, "1", "initial distention rho_s0 / rho0", between(1.0, 100.0));
    add_crush_curve_parameters(par, {.P_e = 8e7, .P_s = 7e8, .c_solid = 5350.0, .c_elastic = 4110.0});
    par.add_real("run_to", 0.6, "L/U_e", "end time in units of the precursor's transit time", between(0.1, 0.9));
    par.mark_run_control("run_to");  // a restart may run on to another end
    par.add_choice("pores", "on", {"on", "off"},
                   "off: the same plates and steps as solid matrix (no porosity, no comparison): what pores cost");
    add_run_parameters(par, {.t_end = 1.0, .dt_out = 1.0, .out = problem_output_dir(), .end_time_by = "run_to"});
    return par;
}

// --- 2. scene: a 1-D porous fluid, P-alpha over Tillotson (pores=off: the matrix alone)
const Scene porous_fluid{.porosity = true}, matrix_fluid;

// pores=off: the plates of solid matrix at rho_s0, the same N, speed and end time, for the
// cost of a step without porosity (make bench).
int matrix_plates(const Parameters& par, const Tillotson& matrix, RunOptions opt, double u_p, double dx, long N) {
    auto p = uniform_particles<1>(matrix_fluid, cubic_lattice<1>(-par.real("L"), 2 * N, dx), dx, matrix.material().rho0, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) p.v[i][0] = p.x[i][0] < 0.0 ? u_p : -u_p;
    const RunStats stats = run(p, Box<1>(), matrix, opt, par);
    print_result(opt, stats, {}, {{"pores", "off"}});
    return 0;
}

// The run options: the end time from run_to in L/U_e (t_end and dt_out are refused), the distention step.
RunOptions compaction_run_options(const Parameters& par, double L, double U_e) {
    RunOptions opt = read_run_options(par, problem_name);
    if (par.given("t_end") || par.given("dt_out")) {
        throw InputError("set the end time with run_to (t_end and dt_out are set from it)");
    }
    opt.alpha_step = par.real("alpha_step");
    opt.t_end = opt.dt_out = par.real("run_to") * L / U_e;
    return opt;
}

// The two porous plates at rho0 and alpha_0, each N particles thick, meeting at x = 0 at +-u_p.
Particles<1> porous_plates(const Porous& eos, const CompactionWaves& exact, double u_p, double L, double dx, long N) {
    auto p = uniform_particles<1>(porous_fluid, cubic_lattice<1>(-L, 2 * N, dx), dx, exact.rho0, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.v[i][0] = p.x[i][0] < 0.0 ? u_p : -u_p;
        p.distention[i] = eos.initial_distention();
    }
    return p;
}

// The two-wave solution at the end time t: the compaction front at x_c and the precursor's at x_e
// (in the frame of the contact, the piston at u_p), the initial distention and the crush curve's P_e.
struct WavesAtEnd {
    double t, u_p, x_c, x_e, alpha_0, P_e;
};

// What the plates show at t: the precursor's and the compaction wave's fronts (the largest |x|),
// and the samples of the medians (rho, P, alpha, u in the compacted zone, P in the precursor).
struct Measured {
    double front_e = 0.0, front_c = 0.0;
    std::vector<double> rho, P, alpha, u, P_precursor;
};

// profile.dat: every particle's x, v, rho, P, alpha and u; returns the fronts and samples measured on them.
Measured write_profile(const Particles<1>& p, const CompactionWaves& exact, const WavesAtEnd& w,
                       const std::string& path) {
    const double x_c = w.x_c, x_e = w.x_e, P_e = w.P_e;
    const double alpha_mid = 0.5 * ((exact.waves == 2 ? exact.alpha_e : w.alpha_0) + exact.alpha_1);
    Measured m;
    AtomicFile profile(path);
    profile.stream() << "# compaction at t = " << w.t << " s\n"
                     << column_legend({"x [m]", "v [m/s]", "rho [kg/m^3]", "P [Pa]", "alpha [1]", "u [J/kg]"});
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = std::abs(p.x[i][0]);
        if (p.P[i] > 0.5 * (exact.waves == 2 ? P_e : exact.P_1)) m.front_e = std::max(m.front_e, x);
        if (p.distention[i] < alpha_mid) m.front_c = std::max(m.front_c, x);
        if (x > 0.2 * x_c && x < 0.8 * x_c) {
            m.rho.push_back(p.rho[i]), m.P.push_back(p.P[i]), m.alpha.push_back(p.distention[i]), m.u.push_back(p.u[i]);
        }
        if (x > x_c + 0.2 * (x_e - x_c) && x < x_c + 0.8 * (x_e - x_c)) m.P_precursor.push_back(p.P[i]);
        profile.stream() << p.x[i][0] << ' ' << p.v[i][0] << ' ' << p.rho[i] << ' ' << p.P[i] << ' '
                         << p.distention[i] << ' ' << p.u[i] << '\n';
    }
    profile.commit();
    return m;
}

// exact.dat: the two-wave solution at t, from the contact to the plate's far end.
void write_exact_profile(const CompactionWaves& exact, const WavesAtEnd& w, double L, const std::string& path) {
    const double t = w.t, u_p = w.u_p, x_c = w.x_c, x_e = w.x_e, alpha_0 = w.alpha_0, P_e = w.P_e;
    // the exact profile on x >= 0 (the left half is its mirror image)
    AtomicFile table(path);
    table.stream() << "# exact two-wave solution at t = " << t << " s (x >= 0)\n"
                   << column_legend({"x [m]", "v [m/s]", "rho [kg/m^3]", "P [Pa]", "alpha [1]"});
    const std::vector<std::vector<double>> rows = {
        {0.0, 0.0, exact.rho_1, exact.P_1, exact.alpha_1}, {x_c, 0.0, exact.rho_1, exact.P_1, exact.alpha_1},
        {x_c, exact.v_e - u_p, exact.rho_e, P_e, exact.alpha_e}, {x_e, exact.v_e - u_p, exact.rho_e, P_e, exact.alpha_e},
        {x_e, -u_p, exact.rho0, 0.0, alpha_0}, {L - u_p * t, -u_p, exact.rho0, 0.0, alpha_0}};
    for (const auto& r : rows) table.stream() << r[0] << ' ' << r[1] << ' ' << r[2] << ' ' << r[3] << ' ' << r[4] << '\n';
    table.commit();
}

// The wave speeds U_e, U_c and the medians behind the waves against the two-wave solution: the files, the result.
void compare_with_two_waves(const Parameters& par, const RunOptions& opt, const RunStats& stats, const Particles<1>& p,
                            const CompactionWaves& exact, double u_p, double L) {
    const double t = opt.t_end, x_c = (exact.U_1 - u_p) * t, x_e = (exact.U_e - u_p) * t;
    const double alpha_0 = par.real("alpha_0"), P_e = par.real("P_e");
    const WavesAtEnd w{t, u_p, x_c, x_e, alpha_0, P_e};
    const Measured m = write_profile(p, exact, w, opt.out + "/profile.dat");
    write_exact_profile(exact, w, L, opt.out + "/exact.dat");
    const double U_e = m.front_e / t + u_p, U_c = m.front_c / t + u_p;
    print_result(opt, stats,
                 {{"U_e", U_e}, {"U_e_exact", exact.U_e}, {"U_e_err", U_e / exact.U_e - 1.0},
                  {"U_c", U_c}, {"U_c_exact", exact.U_1}, {"U_c_err", U_c / exact.U_1 - 1.0},
                  {"rho_err", median(m.rho) / exact.rho_1 - 1.0}, {"P_err", median(m.P) / exact.P_1 - 1.0},
                  {"u_err", median(m.u) / exact.u_1 - 1.0}, {"alpha_err", median(m.alpha) / exact.alpha_1 - 1.0},
                  {"P_e_err", exact.waves == 2 ? median(m.P_precursor) / P_e - 1.0 : 0.0},
                  {"energy_drift", (stats.final.total() - stats.initial.total()) / stats.initial.total()}},
                 {{"crush_curve", par.text("crush_curve")}, {"waves", std::to_string(exact.waves)}});
}

// The two plates against the two-wave solution (pores=off: the solid matrix alone, no comparison).
int compaction(const Parameters& par) {
    if (par.text("pores") == "on" && !(par.real("alpha_0") > 1.0)) {
        throw InputError("alpha_0 = 1 has no pores to crush, so there is no compaction wave to "
                         "measure (pores=off runs the solid matrix alone)");
    }
    const Tillotson matrix(tillotson_material(par.text("material")));
    const double rho_s0 = matrix.material().rho0;
    const Porous eos(matrix, read_crush_curve(par, par.real("alpha_0"), rho_s0));
    const double u_p = par.real("u_piston"), L = par.real("L");
    const CompactionWaves exact = compaction_waves(eos, u_p);
    const RunOptions opt = compaction_run_options(par, L, exact.U_e);
    const long N = par.integer("N");
    const double dx = L / static_cast<double>(N);
    if (par.text("pores") == "off") return matrix_plates(par, matrix, opt, u_p, dx, N);
    Particles<1> p = porous_plates(eos, exact, u_p, L, dx, N);
    std::printf("%s: exact U_e = %.6g m/s (c_e = %.6g), P_e = %.4g Pa; U_c = %.6g m/s, rho_1 = %.6g, "
                "P_1 = %.6g Pa, u_1 = %.6g J/kg, alpha_1 = %.6g\n", problem_name, exact.U_e, par.real("c_e"), par.real("P_e"),
                exact.U_1, exact.rho_1, exact.P_1, exact.u_1, exact.alpha_1);

    // --- 3. run ----------------------------------------------------------------------
    const RunStats stats = run(p, Box<1>(), eos, opt, par);

    // --- 4. compare with the two-wave solution ---------------------------------------
    compare_with_two_waves(par, opt, stats, p, exact, u_p, L);
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = compaction_parameters();
        if (!par.parse(argc, argv)) return;
        compaction(par);
    });
}
