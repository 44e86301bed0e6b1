// sedov.cpp -- the Sedov-Taylor point blast in 2-D and 3-D against the similarity solution.
//
// What it shows: a strong spherical (cylindrical) shock in a cold gas; how far and how
// sharp SPH puts it, and the cost per particle-update of 3-D hydrodynamics.
// Run:      make sedov                         (3-D, 32^3 particles, plot plots/sedov.png)
//           make sedov ARGS='dim=2 N=128 t_end=0.09'
// Set-up:   a cubic (square) lattice of N^D particles in the periodic box [-0.5, 0.5]^D,
//           rho0 = 1, gamma = 5/3, background pressure 1e-6 (cold: p0/p_shock ~ 1e-7),
//           energy E = 1 given to the particles within 2 deposit_h of the centre, weighted
//           by the kernel; the default deposit_h = 0.6 dx puts it into the 2^D particles
//           around the centre of the lattice, the nearest to a point explosion. (Spread
//           over the kernel of the particles, 2h = 2.4 dx, the shell ran ahead by several
//           per cent and the 3-D error did not fall with N: lecture note 01, sec. 1.5.)
//           Exact shock radius R = xi0 (E t^2/rho0)^(1/(D+2)) from src/compare/sedov.hpp (GSL
//           quadrature); the defaults put it at R = 0.347 (3-D, t = 0.05); in 2-D use
//           t_end = 0.09. `perturb` displaces the lattice randomly (GSL mt19937, `seed`,
//           printed) for the stress tests.
// Measured: R_mass (gives R_err): the radius that held, at t = 0, the mass the shock has
//           swept up, i.e. the particles whose entropy P/rho^gamma is above half its
//           post-shock value. Lagrangian, so it does not depend on how SPH smooths the jump.
//           R_front (R_front_err): the outermost radius where the binned density falls
//           through half way between its peak and rho0. SPH spreads the jump over about
//           +-2h, so this lies further out.
//           L1_rho: the binned profile against the exact one, weighted by shell volume,
//           over r < 1.2 R (particle volumes m/rho are not used: a particle at the density
//           floor would count with up to 1000x its share).
//           L1_rho_particles: (1/N) sum_i |rho_i - rho_exact(r_i)| / rho0 over every
//           particle, the figure other codes quote for this problem.
// Refused:  a shock radius at t_end below 2 dx or beyond 0.5/1.2 (the measured 1.2 R must
//           fit in the box), and a p0 not below 1e-3 of the post-shock pressure (the
//           similarity solution is for a cold gas).
// Correct:  R_err a few per cent, positive (the shell runs ahead) and falling with N;
//           rho_peak below the exact jump of 4 (the thin shell is smeared over 2h), rising
//           with N. Measured values: docs/validation.md and `make bench`.
// Output:   output/sedov/{params.txt, snap_*.dat, conserved.dat, profile.dat, radial.dat,
//           exact.dat} and `result: ... R_err R_front R_exact L1_rho L1_rho_particles ...`.
#include <algorithm>
#include <cstdio>
#include <numbers>
#include <cmath>
#include <string>
#include <vector>

#include "compare/compare.hpp"
#include "eos/eos.hpp"
#include "run/problem_name.hpp"
#include "compare/sedov.hpp"
#include "setup/setup.hpp"
#include "run/simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters sedov_parameters() {
    Parameters par(problem_name);
    par.add_int("dim", 3, "-", "dimension (2: cylindrical blast, 3: spherical)", between(2, 3));
    par.add_int("N", 32, "-", "particles per side of the unit box", between(8, 100000));
    par.add_real("gamma", 5.0 / 3.0, "1", "adiabatic index", between(1.01, 3.0));
    par.add_real("E", 1.0, "J (per m in 2-D)", "blast energy", between(1e-10, 1e10));
    par.add_real("rho0", 1.0, "kg/m^3", "ambient density", between(1e-10, 1e10));
    par.add_real("p0", 1e-6, "Pa", "ambient pressure (below 1e-3 of the post-shock pressure at t_end)",
                 between(1e-20, 1e10));
    par.add_real("deposit_h", 0.6, "dx", "smoothing length of the kernel that deposits E (within 2 deposit_h; 0.6: the 2^D particles at the centre)",
                 between(0.3, 5.0));
    par.add_int("bins", 50, "-", "radial bins of the measured profile", between(10, 10000));
    par.add_real("perturb", 0.0, "dx", "random displacement of the lattice (uniform, +-perturb dx)",
                 between(0.0, 0.5));
    par.add_int("seed", 1, "-", "GSL mt19937 seed of the perturbation", at_least(0));
    add_run_parameters(par, {.t_end = 0.05, .dt_out = 0.025, .out = problem_output_dir()});
    return par;
}

// --- 2. scene: hydrodynamics only, an ideal gas ---------------------------------------
const Scene sedov_scene;

// A blast of energy E in rho0 (adiabatic index g) at time t: its shock radius and post-shock pressure.
struct Blast {
    double E, rho0, t, g, R, p_shock;
};

// The similarity solution's shock at t: R, and p_shock = 2 rho0 Rdot^2 / (g + 1) behind it.
template <int D>
Blast blast_at_t_end(const SedovSolution& exact, double E, double rho0, double t, double g) {
    const double R = exact.shock_radius(E, rho0, t);
    const double Rdot = 2.0 * R / ((D + 2) * t), p_shock = 2.0 * rho0 * Rdot * Rdot / (g + 1);
    return {E, rho0, t, g, R, p_shock};
}

// The refusals of a shock that the comparison cannot measure at t_end (before anything is written).
void check_blast_fits_the_box(const Blast& blast, double dx, double p0) {
    const double R = blast.R, p_shock = blast.p_shock;
    if (!(R >= 2.0 * dx && 1.2 * R <= 0.5)) {
        throw InputError("the shock radius at t_end is R = " + show(R) + " m; the comparison needs it "
                         "between 2 dx = " + show(2.0 * dx) + " m and 0.5/1.2 m (inside the box): "
                         "change t_end, E or rho0");
    }
    if (!(p0 <= 1e-3 * p_shock)) {
        throw InputError("p0 = " + show(p0) + " Pa is not small against the post-shock "
                         "pressure at t_end (" + show(p_shock) + " Pa): the point-blast solution needs "
                         "p0 below 1e-3 of it");
    }
}

// The N^D lattice in the unit box (displaced by `perturb`) at rho0 and p0, E deposited at its centre.
template <int D>
Particles<D> blast_particles(const Parameters& par, const IdealGas& eos, long N, double dx, double rho0, double E) {
    std::vector<Vec<D>> lattice = cubic_lattice<D>(-0.5, N, dx);
    perturb_lattice(lattice, par.real("perturb"), dx, static_cast<unsigned long>(par.integer("seed")), problem_name);
    auto p = uniform_particles<D>(sedov_scene, lattice, dx, rho0, eos.internal_energy(rho0, par.real("p0")));
    deposit_energy(p, E, par.real("deposit_h") * dx);
    return p;
}

// Every particle's radius r, density and the exact density at r, and the shocked mass.
struct ParticleProfile {
    std::vector<double> r, rho, rho_at_r;
    double shocked_mass = 0.0;
};

// profile.dat: every particle's r, rho, v_r, P and exact rho; returns r, rho, exact rho, shocked mass.
template <int D, class Exact>
ParticleProfile write_particle_profile(const Particles<D>& p, const Blast& blast, const Exact& rho_exact,
                                       const std::string& path) {
    const double g = blast.g;
    // Shocked mass: entropy P/rho^gamma above half its post-shock value A2 (post-shock
    // entropy rises inwards in a Sedov blast, so the outermost shocked gas is at ~A2; a
    // lower cut counts the precursor that viscosity heats ahead of the front). R_mass is
    // the radius that held that mass at t = 0.
    const double A2 = blast.p_shock / std::pow(blast.rho0 * (g + 1) / (g - 1), g);
    ParticleProfile q;
    q.r.resize(p.size()), q.rho.resize(p.size()), q.rho_at_r.resize(p.size());
    AtomicFile profile(path);
    profile.stream() << "# sedov particles at t = " << blast.t << "\n"
                     << column_legend({"r", "rho", "v_r", "P", "rho_exact"});
    for (std::size_t k = 0; k < p.size(); ++k) {
        q.r[k] = p.x[k].norm();
        q.rho[k] = p.rho[k];
        q.rho_at_r[k] = rho_exact(q.r[k]);
        if (p.P[k] / std::pow(p.rho[k], g) > 0.5 * A2) q.shocked_mass += p.m[k];
        const double v_r = q.r[k] > 0 ? p.v[k].dot(p.x[k]) / q.r[k] : 0.0;
        profile.stream() << q.r[k] << ' ' << p.rho[k] << ' ' << v_r << ' ' << p.P[k] << ' ' << q.rho_at_r[k] << '\n';
    }
    profile.commit();
    return q;
}

// R_mass, R_front, rho_peak and the L1 of rho against the similarity solution: the files, the result.
template <int D>
void compare_with_similarity_solution(const Parameters& par, const RunOptions& opt, const RunStats& stats,
                                      const Particles<D>& p, const SedovSolution& exact, const Blast& blast) {
    const double t = blast.t, E = blast.E, rho0 = blast.rho0, R = blast.R;
    const auto rho_exact = [&](double r) { return exact.state(r, t, E, rho0).rho; };
    const ParticleProfile q = write_particle_profile<D>(p, blast, rho_exact, opt.out + "/profile.dat");
    const double unit_volume = D == 2 ? std::numbers::pi : 4.0 * std::numbers::pi / 3.0;
    const double R_mass = std::pow(q.shocked_mass / (rho0 * unit_volume), 1.0 / D);
    const RadialProfile binned = radial_profile(q.r, q.rho, static_cast<int>(par.integer("bins")), 0.5);
    const double R_front = front_radius(binned, rho0);
    const double rho_peak = *std::max_element(binned.mean.begin(), binned.mean.end());

    AtomicFile radial(opt.out + "/radial.dat");
    radial.stream() << "# binned SPH density; R_mass = " << R_mass << ", R_front = " << R_front
                    << ", R_exact = " << R << "\n" << column_legend({"r", "rho_mean"});
    for (std::size_t b = 0; b < binned.mean.size(); ++b) radial.stream() << binned.centre(b) << ' ' << binned.mean[b] << '\n';
    radial.commit();
    write_exact_table(opt.out + "/exact.dat", "Sedov-Taylor solution at t = " + show(t),
                      {"r", "rho", "v_r", "P"}, 5e-4, 0.5, 999, [&](double ri) {
                          const GasState s = exact.state(ri, t, E, rho0);
                          return std::vector<double>{s.rho, s.u, s.p};
                      });
    print_result(opt, stats,
                 {{"R_err", (R_mass - R) / R}, {"R_mass", R_mass}, {"R_front_err", (R_front - R) / R},
                  {"R_front", R_front}, {"R_exact", R}, {"rho_peak", rho_peak},
                  {"L1_rho", shell_l1(binned, rho_exact, 1.2 * R, D)},
                  {"L1_rho_particles", particle_l1(q.rho, q.rho_at_r, rho0)}},
                 {{"dim", show(D)}, {"kernel", opt.kernel}});
}

template <int D>
int sedov(const Parameters& par) {
    const long N = par.integer("N");
    const double rho0 = par.real("rho0"), E = par.real("E");
    const IdealGas eos(par.real("gamma"));
    const RunOptions opt = read_run_options(par, problem_name);
    const double dx = 1.0 / N;
    check_particle_count<D>(sedov_scene, std::pow(static_cast<double>(N), D), opt.h_factor,
                                        "N = " + show(N) + ": N^" + show(D) + " lattice points");
    // The similarity solution holds for a point blast in a cold gas: the shock at t_end
    // must lie a few particles out, inside the box with room for the measured 1.2 R, and
    // far above the ambient pressure.
    const SedovSolution exact(D, eos.gamma());
    const Blast blast = blast_at_t_end<D>(exact, E, rho0, opt.t_end, eos.gamma());
    check_blast_fits_the_box(blast, dx, par.real("p0"));
    Particles<D> p = blast_particles<D>(par, eos, N, dx, rho0, E);

    // --- 3. run ----------------------------------------------------------------------
    const RunStats stats = run(p, periodic_box<D>(-0.5, 0.5), eos, opt, par);

    // --- 4. compare with the similarity solution --------------------------------------
    compare_with_similarity_solution<D>(par, opt, stats, p, exact, blast);
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = sedov_parameters();
        if (!par.parse(argc, argv)) return;
        if (par.integer("dim") == 2) sedov<2>(par);
        else sedov<3>(par);
    });
}
