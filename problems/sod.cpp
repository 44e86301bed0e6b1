// sod.cpp -- the Sod (1978) shock tube against the exact Riemann solution.
//
// What it shows: how SPH with Monaghan viscosity captures a rarefaction, a contact
// discontinuity and a shock, and how the error falls with resolution.
// Run:      make sod                      (1-D, N = 800, plot plots/sod.png)
//           make sod ARGS='dim=3 N=100'   (planar tube in 3-D, periodic in y and z)
//           build/sod help                (every parameter)
// Set-up:   left state rho = 1, p = 1 on x in [-0.5, 0.5); right state rho = 0.125,
//           p = 0.1 on [0.5, 1.5); gamma = 1.4; the x axis is periodic, so a second,
//           mirrored Riemann problem sits at x = 1.5 = -0.5 and its waves stay outside the
//           measured window [0, 1] until t = 0.2. Dimensionless units (or SI).
//           Equal-mass particles in 1-D (spacing ratio 8); in 2-D/3-D a cubic lattice with
//           spacing ratio 2, masses set so that rho matches (ratio 2 in 2-D, 1 in 3-D).
//           `spacing_ratio` sets it for other states (1: one lattice, for equal densities).
//           The jumps are smoothed over w = 0.5 dx_right (parameter `smoothing`), with the
//           layers placed so that each particle's density matches its spacing.
// Refused:  a t_end after the fastest wave has left the window [0, 1] (then the waves of
//           the periodic image enter it): 0.285 s for the default states.
// Correct:  the L1 density error on [0, 1] falls as 1/N (shocks and contacts are first
//           order in any shock-capturing scheme; the measured values: docs/validation.md); the
//           plot shows the particles on the exact curves, with a small pressure blip at the
//           contact.
// Output:   output/sod/{params.txt, snap_*.dat, conserved.dat, profile.dat, exact.dat},
//           the line `result: ...` with L1_rho, L1_v, L1_P.
#include <algorithm>
#include <cmath>
#include <vector>
#include <string>

#include "eos/eos.hpp"
#include "run/problem_name.hpp"
#include "compare/riemann.hpp"
#include "run/simulation.hpp"

using namespace shatter;

// Cumulative integral M(x) of a density on n equal intervals of [a, b] (trapezoid rule).
template <class F>
std::vector<double> cumulative_mass(F&& rho, double a, double b, int n) {
    std::vector<double> M(n + 1, 0.0);
    const double dx = (b - a) / n;
    for (int i = 1; i <= n; ++i) M[i] = M[i - 1] + 0.5 * dx * (rho(a + (i - 1) * dx) + rho(a + i * dx));
    return M;
}

// x with M(x) = target, by bisection in the table and linear interpolation.
inline double invert_cumulative_mass(const std::vector<double>& M, double a, double b, double target) {
    const auto it = std::lower_bound(M.begin(), M.end(), target);
    const std::size_t i = std::clamp<std::size_t>(it - M.begin(), 1, M.size() - 1);
    const double f = (target - M[i - 1]) / (M[i] - M[i - 1]);
    return a + (b - a) * (i - 1 + f) / (M.size() - 1);
}

// --- 1. parameters --------------------------------------------------------------
Parameters sod_parameters() {
    Parameters par(problem_name);
    par.add_int("dim", 1, "-", "dimension (2, 3: planar tube, periodic across)", between(1, 3));
    par.add_int("N", 800, "-", "particles per unit length of the left state along x", between(16, 10000000));
    par.add_int("width", 8, "-", "tube width in right-state lattice spacings (2-D, 3-D)", between(6, 1000));
    par.add_real("gamma", 1.4, "1", "adiabatic index", between(1.0001, 10.0));
    par.add_real("rho_left", 1.0, "kg/m^3", "left density", between(1e-10, 1e10));
    par.add_real("p_left", 1.0, "Pa", "left pressure", between(1e-10, 1e10));
    par.add_real("rho_right", 0.125, "kg/m^3", "right density", between(1e-10, 1e10));
    par.add_real("p_right", 0.1, "Pa", "right pressure", between(1e-10, 1e10));
    par.add_int("spacing_ratio", 0, "-", "right / left lattice spacing (0: 8 in 1-D, 2 in 2-D/3-D)",
                between(0, 16));
    par.add_real("smoothing", 0.5, "dx_right", "width of the smoothed initial jump (0: sharp)", between(0.0, 10.0));
    add_run_parameters(par, {.t_end = 0.2, .dt_out = 0.05, .out = problem_output_dir()});
    return par;
}

// --- 2. scene: hydrodynamics only, an ideal gas ---------------------------------------
const Scene sod_scene;

// The tube's two lattices: N layers of spacing dx_L on the left, N/s of spacing s dx_L on
// the right, each layer `across` particles (nt^(D-1)) wide.
struct SodLattice {
    long N, s, nxR, nL, nR, across_L, across_R;
    double dxL, dxR, width;
};

template <int D>
SodLattice sod_lattice(const Parameters& par) {
    SodLattice l;
    l.N = par.integer("N");
    // Lattice spacing ratio s and the particle masses that give the density ratio.
    l.s = par.integer("spacing_ratio") > 0 ? par.integer("spacing_ratio") : (D == 1 ? 8 : 2);
    if (l.N % l.s != 0) throw InputError("N must be a multiple of " + show(l.s) + " in " + show(D) + "-D");
    l.dxL = 1.0 / l.N, l.dxR = l.s * l.dxL;
    l.nR = par.integer("width"), l.nL = l.s * l.nR;  // transverse counts
    l.width = l.nR * l.dxR;
    l.nxR = l.N / l.s;
    l.across_L = D == 1 ? 1 : (D == 2 ? l.nL : l.nL * l.nL);
    l.across_R = D == 1 ? 1 : (D == 2 ? l.nR : l.nR * l.nR);
    check_particle_count<D>(sod_scene, static_cast<double>(l.N) * l.across_L + static_cast<double>(l.nxR) * l.across_R,
                                      par.real("h_factor"), "N = " + show(l.N) + ", width = " + show(l.nR));
    return l;
}

// Refuses a t_end at which the fastest wave (or one of the mirrored problem at the periodic
// seam, which moves towards the window) has left the measured window [0, 1].
void check_window(const RiemannSolution& exact, double t_end) {
    const double fastest = std::max(std::abs(exact.shock_or_head_speed(-1.0)), std::abs(exact.shock_or_head_speed(1.0)));
    if (t_end * fastest < 0.5) return;
    throw InputError("t_end = " + show(t_end) + " s: the fastest wave (" + show(fastest) +
                     " m/s) leaves the measured window [0, 1], and the waves of the periodic image enter it, at "
                     "t = " + show(0.5 / fastest) + " s; choose a shorter t_end");
}

// Layers of particles normal to x, placed by inverting the cumulative mass of a profile
// whose jumps (at x = 0.5 and at the periodic seam 1.5 = -0.5) are smoothed over a width
// w = smoothing * dx_right; w shrinks with resolution, so the smoothed start converges
// to the Riemann problem. A sharp start (smoothing = 0) leaves the interface particles
// with a density that does not match their spacing, and under the continuity equation
// the first light particles are blown off the interface.
template <int D>
Particles<D> sod_particles(const Parameters& par, const SodLattice& l, const IdealGas& eos) {
    const double rhoL = par.real("rho_left"), rhoR = par.real("rho_right");
    const double pL = par.real("p_left"), pR = par.real("p_right");
    const double w = par.real("smoothing") * l.dxR;
    const auto left_fraction = [&](double x) {  // 1 in the left state, 0 in the right
        if (w == 0.0) return (x >= -0.5 && x < 0.5) ? 1.0 : 0.0;
        const auto sigma = [](double z) { return 1.0 / (1.0 + std::exp(-z)); };
        return sigma((0.5 - x) / w) - sigma((-0.5 - x) / w) + sigma((x - 1.5) / w);
    };
    const auto rho_at = [&](double x) { return rhoR + (rhoL - rhoR) * left_fraction(x); };
    const auto p_at = [&](double x) { return pR + (pL - pR) * left_fraction(x); };
    const std::vector<double> grid_mass = cumulative_mass(rho_at, -0.5, 1.5, 200000);
    const double mu_L = rhoL * l.dxL, mu_R = rhoR * l.dxR;  // layer mass per unit cross-section
    const double scale = grid_mass.back() / (l.N * mu_L + l.nxR * mu_R);
    Particles<D> p(sod_scene);
    p.resize(l.N * l.across_L + l.nxR * l.across_R);
    long k = 0;
    double mass_before = 0.0;  // per unit cross-section, left of the current layer
    for (long layer = 0; layer < l.N + l.nxR; ++layer) {
        const bool left = layer < l.N;
        const double mu = scale * (left ? mu_L : mu_R), dx = left ? l.dxL : l.dxR;
        const long nt = left ? l.nL : l.nR;
        const double x_layer = invert_cumulative_mass(grid_mass, -0.5, 1.5, mass_before + 0.5 * mu);
        mass_before += mu;
        for (long t = 0; t < (D == 1 ? 1 : nt * (D == 3 ? nt : 1)); ++t) {
            Vec<D> x;
            x[0] = x_layer;
            if constexpr (D >= 2) x[1] = (t % nt + 0.5) * dx;
            if constexpr (D == 3) x[2] = (t / nt + 0.5) * dx;
            p.x[k] = x;
            p.m[k] = mu * std::pow(dx, D - 1);
            p.rho[k] = rho_at(x_layer);
            p.u[k] = eos.internal_energy(p.rho[k], p_at(x_layer));
            ++k;
        }
    }
    return p;
}

// exact.dat: the exact solution at t on [0, 1], 2001 points.
void write_exact_curve(const std::string& out, const RiemannSolution& exact, const IdealGas& eos, double t,
                       double x0) {
    AtomicFile curve(out + "/exact.dat");
    curve.stream() << "# exact Riemann solution at t = " << t << "\n" << column_legend({"x", "rho", "v_x", "P", "u"});
    for (int i = 0; i <= 2000; ++i) {
        const double x = i / 2000.0;
        const GasState e = exact.sample((x - x0) / t);
        curve.stream() << x << ' ' << e.rho << ' ' << e.u << ' ' << e.p << ' ' << eos.internal_energy(e.rho, e.p)
                       << '\n';
    }
    curve.commit();
}

template <int D>
int sod(const Parameters& par) {
    const IdealGas eos(par.real("gamma"));
    const SodLattice l = sod_lattice<D>(par);
    const RiemannSolution exact({par.real("rho_left"), 0.0, par.real("p_left")},
                                {par.real("rho_right"), 0.0, par.real("p_right")}, eos.gamma(), eos.gamma());
    check_window(exact, par.real("t_end"));
    Box<D> box;
    box.lo.setZero();
    box.lo[0] = -0.5;
    box.hi.setConstant(l.width);
    box.hi[0] = 1.5;
    box.periodic.fill(true);
    Particles<D> p = sod_particles<D>(par, l, eos);

    // --- 3. run ----------------------------------------------------------------------
    const RunOptions opt = read_run_options(par, problem_name);
    const RunStats stats = run(p, box, eos, opt, par);

    // --- 4. compare with the exact solution on x in [0, 1] -------------------------------
    const double t = opt.t_end, x0 = 0.5;
    double volume = 0.0, err_rho = 0.0, err_v = 0.0, err_P = 0.0;
    AtomicFile profile(opt.out + "/profile.dat");
    profile.stream() << "# sod particles at t = " << t << " with the exact solution at their x\n"
                     << column_legend({"x", "rho", "v_x", "P", "u", "rho_exact", "v_exact", "P_exact"});
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = p.x[i][0];
        if (x < 0.0 || x > 1.0) continue;
        const GasState e = exact.sample((x - x0) / t);
        const double V = p.m[i] / p.rho[i];
        volume += V;
        err_rho += V * std::abs(p.rho[i] - e.rho);
        err_v += V * std::abs(p.v[i][0] - e.u);
        err_P += V * std::abs(p.P[i] - e.p);
        profile.stream() << x << ' ' << p.rho[i] << ' ' << p.v[i][0] << ' ' << p.P[i] << ' '
                         << p.u[i] << ' ' << e.rho << ' ' << e.u << ' ' << e.p << '\n';
    }
    profile.commit();
    write_exact_curve(opt.out, exact, eos, t, x0);
    print_result(opt, stats,
                 {{"L1_rho", err_rho / volume}, {"L1_v", err_v / volume}, {"L1_P", err_P / volume}},
                 {{"dim", show(D)}, {"kernel", opt.kernel}});
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = sod_parameters();
        if (!par.parse(argc, argv)) return;
        switch (par.integer("dim")) {
            case 1: sod<1>(par); break;
            case 2: sod<2>(par); break;
            default: sod<3>(par); break;
        }
    });
}
