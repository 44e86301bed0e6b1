// sedov.cpp -- the Sedov-Taylor point blast in 2-D and 3-D against the similarity solution.
//
// What it shows: a strong spherical (cylindrical) shock in a cold gas; how far and how
// sharp SPH puts it, and the cost per particle-update of 3-D hydrodynamics.
// Run:      make sedov                         (3-D, 32^3 particles, plot plots/sedov.png)
//           make sedov ARGS='dim=2 N=128 t_end=0.09'
// Set-up:   a cubic (square) lattice of N^D particles in the periodic box [-0.5, 0.5]^D,
//           rho0 = 1, gamma = 5/3, background pressure 1e-6 (cold: p0/p_shock ~ 1e-7),
//           energy E = 1 given to the particles within 2h of the centre, weighted by the
//           kernel. Exact shock radius R = xi0 (E t^2/rho0)^(1/(D+2)), xi0 = 1.15167 (3-D)
//           and 1.15379 (2-D), from src/sedov.hpp (GSL quadrature).
//           Defaults put the shock at R = 0.347 (3-D, t = 0.05); in 2-D use t_end = 0.09. `perturb` displaces the
//           lattice randomly (GSL mt19937, `seed`, printed) for the stress tests.
// Measured: R_mass (gives R_err): the radius that held, at t = 0, the mass the shock has
//           swept up, i.e. the particles whose entropy P/rho^gamma is above the geometric
//           mean of its background and post-shock values. Lagrangian, so it does not
//           depend on how SPH smooths the jump.
//           R_front (R_front_err): the outermost radius where the binned density falls
//           through half way between its peak and rho0. SPH spreads the jump over about
//           +-2h, so this lies further out (measured +11.8%, +4.6%, +4.2% at 64^2, 128^2,
//           192^2, where R_mass gives +9.2%, +3.4%, +2.9%).
//           L1_rho: the binned profile against the exact one, weighted by shell volume,
//           over r < 1.2 R (particle volumes m/rho are not used: a particle at the density
//           floor would count with up to 1000x its share).
// Correct:  R_err +4.6% at 32^3 (3-D), +2.9% at 192^2 (2-D), falling with N: the shell
//           runs about h ahead (the energy starts in a region of radius 2h); rho_peak
//           below the exact jump of 4 (the thin shell is smeared over 2h), rising with N.
// Output:   output/sedov/{params.txt, snap_*.dat, conserved.dat, profile.dat, radial.dat,
//           exact.dat} and `result: ... R_err R_front R_exact L1_rho ...`.
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <cmath>
#include <string>
#include <vector>

#include "eos.hpp"
#include "sedov.hpp"
#include "simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters sedov_parameters() {
    Parameters par("sedov");
    par.add_int("dim", 3, "-", "dimension (2: cylindrical blast, 3: spherical)", between(2, 3));
    par.add_int("N", 32, "-", "particles per side of the unit box", at_least(8));
    par.add_real("gamma", 5.0 / 3.0, "1", "adiabatic index", above(1.0));
    par.add_real("E", 1.0, "J (per m in 2-D)", "blast energy", positive());
    par.add_real("rho0", 1.0, "kg/m^3", "ambient density", positive());
    par.add_real("p0", 1e-6, "Pa", "ambient pressure", positive());
    par.add_int("bins", 50, "-", "radial bins of the measured profile", at_least(10));
    par.add_real("perturb", 0.0, "dx", "random displacement of the lattice (uniform, +-perturb dx)",
                 between(0.0, 0.5));
    par.add_int("seed", 1, "-", "GSL mt19937 seed of the perturbation", at_least(0));
    add_run_parameters(par, {.t_end = 0.05, .dt_out = 0.025, .out = "output/sedov"});
    return par;
}

// --- 2. scene: hydrodynamics only, ideal gas -------------------------------------------
template <int D>
using SedovScene = Scene<D, IdealGas>;

// Radial profile: mean density in equal bins of r in [0, r_max).
std::vector<double> binned_density(const std::vector<double>& r, const std::vector<double>& rho,
                                   int bins, double r_max) {
    std::vector<double> sum(bins, 0.0), count(bins, 0.0);
    for (std::size_t i = 0; i < r.size(); ++i) {
        const int b = static_cast<int>(r[i] / r_max * bins);
        if (b < bins) {
            sum[b] += rho[i];
            count[b] += 1.0;
        }
    }
    for (int b = 0; b < bins; ++b) sum[b] = count[b] > 0 ? sum[b] / count[b] : 0.0;
    return sum;
}

template <int D>
int sedov(const Parameters& par) {
    const long N = par.integer("N");
    const double rho0 = par.real("rho0"), E = par.real("E");
    const IdealGas eos(par.real("gamma"));
    const RunOptions opt = read_run_options(par, "sedov");
    const double dx = 1.0 / N;
    const double h0 = opt.h_factor * dx;

    Box<D> box;
    box.lo.setConstant(-0.5);
    box.hi.setConstant(0.5);
    box.periodic.fill(true);

    long n = 1;
    for (int d = 0; d < D; ++d) n *= N;
    Particles<SedovScene<D>> p;
    p.resize(n);
    std::vector<double> weight(n, 0.0);
    double weight_sum = 0.0;
    gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
    gsl_rng_set(rng, static_cast<unsigned long>(par.integer("seed")));
    const double perturb = par.real("perturb");
    if (perturb > 0.0) std::printf("sedov: lattice perturbed by +-%g dx, GSL mt19937 seed %ld\n", perturb, par.integer("seed"));
    for (long k = 0; k < n; ++k) {
        long rest = k;
        for (int d = 0; d < D; ++d) {
            p.x[k][d] = -0.5 + (rest % N + 0.5 + perturb * (2.0 * gsl_rng_uniform(rng) - 1.0)) * dx;
            rest /= N;
        }
        p.m[k] = rho0 * std::pow(dx, D);
        p.rho[k] = rho0;
        p.u[k] = eos.internal_energy(rho0, par.real("p0"));
        weight[k] = CubicSpline<D>::W(p.x[k].norm(), h0);
        weight_sum += weight[k];
    }
    gsl_rng_free(rng);
    for (long k = 0; k < n; ++k) p.u[k] += E * weight[k] / (weight_sum * p.m[k]);

    // --- 3. run ----------------------------------------------------------------------
    const RunStats stats = run(p, box, eos, opt, par);

    // --- 4. compare with the similarity solution --------------------------------------
    const SedovSolution exact(D, eos.gamma());
    const double t = opt.t_end, R = exact.shock_radius(E, rho0, t);
    const double g = eos.gamma();
    // Shocked mass: entropy P/rho^gamma above half its post-shock value A2 (post-shock
    // entropy rises inwards in a Sedov blast, so the outermost shocked gas is at ~A2; a
    // lower cut counts the precursor that viscosity heats ahead of the front). R_mass is
    // the radius that held that mass at t = 0.
    const double Rdot = 2.0 * R / ((D + 2) * t);
    const double A2 = 2.0 * rho0 * Rdot * Rdot / (g + 1) / std::pow(rho0 * (g + 1) / (g - 1), g);
    const double A_cut = 0.5 * A2;
    double shocked_mass = 0.0;
    std::vector<double> r(n), rho(n);
    AtomicFile profile(opt.out + "/profile.dat");
    profile.stream() << "# sedov particles at t = " << t << "\n"
                     << column_legend({"r", "rho", "v_r", "P", "rho_exact"});
    for (long k = 0; k < n; ++k) {
        r[k] = p.x[k].norm();
        rho[k] = p.rho[k];
        if (p.P[k] / std::pow(p.rho[k], g) > A_cut) shocked_mass += p.m[k];
        const double v_r = r[k] > 0 ? p.v[k].dot(p.x[k]) / r[k] : 0.0;
        profile.stream() << r[k] << ' ' << p.rho[k] << ' ' << v_r << ' ' << p.P[k] << ' '
                         << exact.state(r[k], t, E, rho0).rho << '\n';
    }
    profile.commit();
    const double unit_volume = D == 2 ? std::numbers::pi : 4.0 * std::numbers::pi / 3.0;
    const double R_mass = std::pow(shocked_mass / (rho0 * unit_volume), 1.0 / D);

    // Binned profile; R_front: the outermost radius where it falls through half way between
    // its peak and rho0 (searched from outside, so that noise inside cannot capture it).
    const int bins = static_cast<int>(par.integer("bins"));
    const double r_max = 0.5, dr = r_max / bins;
    const std::vector<double> binned = binned_density(r, rho, bins, r_max);
    const int peak = static_cast<int>(std::max_element(binned.begin(), binned.end()) - binned.begin());
    const double half = 0.5 * (binned[peak] + rho0);
    double R_front = (peak + 0.5) * dr;
    for (int b = bins - 2; b >= 0; --b) {
        if (binned[b] >= half && binned[b + 1] < half) {  // linear between bin centres
            R_front = (b + 0.5 + (binned[b] - half) / (binned[b] - binned[b + 1])) * dr;
            break;
        }
    }
    // L1 of the binned profile against the exact one, weighted by shell volume, r < 1.2 R.
    double volume = 0.0, err = 0.0;
    for (int b = 0; b < bins && (b + 0.5) * dr < 1.2 * R; ++b) {
        const double rb = (b + 0.5) * dr, shell = std::pow(rb, D - 1) * dr;
        volume += shell;
        err += shell * std::abs(binned[b] - exact.state(rb, t, E, rho0).rho);
    }
    AtomicFile radial(opt.out + "/radial.dat");
    radial.stream() << "# binned SPH density; R_mass = " << R_mass << ", R_front = " << R_front
                    << ", R_exact = " << R << "\n" << column_legend({"r", "rho_mean"});
    for (int b = 0; b < bins; ++b) radial.stream() << (b + 0.5) * dr << ' ' << binned[b] << '\n';
    radial.commit();
    AtomicFile curve(opt.out + "/exact.dat");
    curve.stream() << "# Sedov-Taylor solution at t = " << t << ", R = " << R << "\n"
                   << column_legend({"r", "rho", "v_r", "P"});
    for (int i = 1; i <= 1000; ++i) {
        const double ri = 0.5 * i / 1000.0;
        const GasState s = exact.state(ri, t, E, rho0);
        curve.stream() << ri << ' ' << s.rho << ' ' << s.u << ' ' << s.p << '\n';
    }
    curve.commit();
    print_result(opt, stats,
                 {{"R_err", (R_mass - R) / R}, {"R_mass", R_mass}, {"R_front_err", (R_front - R) / R},
                  {"R_front", R_front}, {"R_exact", R}, {"rho_peak", binned[peak]},
                  {"L1_rho", err / volume}},
                 {{"dim", std::to_string(D)}, {"kernel", opt.kernel}});
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main("sedov", [&] {
        Parameters par = sedov_parameters();
        if (!par.parse(argc, argv)) return;
        if (par.integer("dim") == 2) sedov<2>(par);
        else sedov<3>(par);
    });
}
