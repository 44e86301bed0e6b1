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
//           Defaults put the shock at R = 0.347 (3-D, t = 0.05). `perturb` displaces the
//           lattice randomly (GSL mt19937, `seed`, printed) for the stress tests.
// Measured: R_front, where the binned radial density profile falls to half way between its
//           peak and rho0 outside the peak (SPH spreads the jump over ~2h; its mid-point is the
//           shock position), and R_peak, the radius of the peak (lags by ~h). L1 density
//           error: sum V_i |rho_i - rho_exact(r_i)| / sum V_i over the particles with r < 1.2 R.
// Correct:  R_front within ~2% of R at 32^3; the peak density is far below the exact
//           jump of 4 (SPH smears the thin shell over 2h), converging slowly with N.
// Output:   output/sedov/{params.txt, snap_*.dat, conserved.dat, profile.dat, radial.dat,
//           exact.dat} and `result: ... R_err R_front R_exact L1_rho ...`.
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cstdio>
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
    p.resize(n, par.flag("balsara"));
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
    std::vector<double> r(n), rho(n);
    double volume = 0.0, err = 0.0;
    AtomicFile profile(opt.out + "/profile.dat");
    profile.stream() << "# sedov particles at t = " << t << "\n"
                     << column_legend({"r", "rho", "v_r", "P", "rho_exact"});
    for (long k = 0; k < n; ++k) {
        r[k] = p.x[k].norm();
        rho[k] = p.rho[k];
        const double rho_exact = exact.state(r[k], t, E, rho0).rho;
        if (r[k] < 1.2 * R) {
            volume += p.m[k] / p.rho[k];
            err += p.m[k] / p.rho[k] * std::abs(p.rho[k] - rho_exact);
        }
        const double v_r = r[k] > 0 ? p.v[k].dot(p.x[k]) / r[k] : 0.0;
        profile.stream() << r[k] << ' ' << p.rho[k] << ' ' << v_r << ' ' << p.P[k] << ' '
                         << rho_exact << '\n';
    }
    profile.commit();

    const int bins = static_cast<int>(par.integer("bins"));
    const double r_max = 0.5;
    const std::vector<double> binned = binned_density(r, rho, bins, r_max);
    const int peak = static_cast<int>(std::max_element(binned.begin(), binned.end()) - binned.begin());
    const double half = 0.5 * (binned[peak] + rho0);
    double R_front = (peak + 0.5) * r_max / bins;
    for (int b = peak; b + 1 < bins; ++b) {
        if (binned[b] >= half && binned[b + 1] < half) {  // linear interpolation between bin centres
            const double f = (binned[b] - half) / (binned[b] - binned[b + 1]);
            R_front = (b + 0.5 + f) * r_max / bins;
            break;
        }
    }
    const double R_peak = (peak + 0.5) * r_max / bins;
    AtomicFile radial(opt.out + "/radial.dat");
    radial.stream() << "# binned SPH density; R_front = " << R_front << ", R_exact = " << R << "\n"
                    << column_legend({"r", "rho_mean"});
    for (int b = 0; b < bins; ++b) radial.stream() << (b + 0.5) * r_max / bins << ' ' << binned[b] << '\n';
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
                 {{"R_err", (R_front - R) / R}, {"R_front", R_front}, {"R_peak", R_peak},
                  {"R_exact", R}, {"rho_peak", binned[peak]}, {"L1_rho", err / volume}},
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
