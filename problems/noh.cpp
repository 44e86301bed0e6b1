// noh.cpp -- the Noh (1987) implosion: cold gas falling onto the centre at unit speed
// stops in a strong shock that moves outwards at (gamma - 1)/2, in 2-D (cylinder) or 3-D
// (sphere).
//
// What it shows: a converging, infinitely strong shock, where SPH over- or
// under-compresses the shocked gas and heats the centre ("wall heating"); it is also the
// example of a problem written with the shared set-up and comparison helpers (setup.hpp,
// compare.hpp) in about sixty lines.
// Run:      make noh                        (2-D, N = 100 per unit length, plot plots/noh.png)
//           make noh ARGS='dim=3 N=40'
// Set-up:   a lattice ball of radius 1, rho0 = 1, v = -x/|x|, p0 = 1e-6 (cold), gamma 5/3;
//           open boundaries (the outer edge falls inwards freely; it stays cold, so it does
//           not reach the measured region r < 0.9 (1 - t)).
// Exact:    r < t (gamma - 1)/2: rho = rho0 ((gamma + 1)/(gamma - 1))^D (16 in 2-D, 64 in 3-D),
//           v = 0; outside: rho = rho0 (1 + t/r)^(D - 1), v = -1.
// Measured: rho_shocked: the median density in the shocked region between 0.3 and 0.8 of
//           the shock radius (the centre is spoiled by wall heating), against the exact
//           value (rho_err); R_front (the binned density's half-way crossing, R_err);
//           L1_rho_particles: the all-particle L1 over r < 0.9 (1 - t), relative to rho0.
// Refused:  a t_end whose shock, at (gamma - 1) t/2, is under 4 dx or outside 0.9 of the
//           measured region (the front must be in it, a few particles out).
// Output:   output/noh/{params.txt, snap_*.dat, conserved.dat, profile.dat}, `result: ...`.
#include "compare/compare.hpp"
#include "eos/eos.hpp"
#include "run/problem_name.hpp"
#include "setup/setup.hpp"
#include "run/simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters noh_parameters() {
    Parameters par(problem_name);
    par.add_int("dim", 2, "-", "dimension (2: cylinder, 3: sphere)", between(2, 3));
    par.add_int("N", 100, "-", "particles per unit length (the ball has radius 1)", between(8, 400));
    par.add_real("gamma", 5.0 / 3.0, "1", "adiabatic index", between(1.01, 3.0));
    add_run_parameters(par, {.t_end = 0.6, .dt_out = 0.3, .out = problem_output_dir()});
    return par;
}

// --- 2. scene: hydrodynamics only, an ideal gas ---------------------------------------
const Scene noh_scene;

template <int D>
int noh(const Parameters& par) {
    const IdealGas eos(par.real("gamma"));
    const RunOptions opt = read_run_options(par, problem_name);
    const double dx = 1.0 / par.integer("N"), g = eos.gamma(), t = opt.t_end;
    check_particle_count<D>(noh_scene, std::pow(2.0 * par.integer("N"), D), opt.h_factor,
                                      "N = " + show(par.integer("N")) + ": a lattice of (2N)^" +
                                      show(D) + " points cut to the ball");
    // The measured region is the unshocked gas that has not yet left r < 0.9 (1 - t)
    // and the shocked core: the shock, at 0.5 (gamma - 1) t, must lie inside it and a few
    // particles out.
    if (!(t < 1.0 && 0.5 * (g - 1.0) * t < 0.9 * 0.9 * (1.0 - t) && 0.5 * (g - 1.0) * t >= 4.0 * dx)) {
        throw InputError("t_end = " + show(t) + " s: the shock radius 0.5 (gamma - 1) t_end = " +
                         show(0.5 * (g - 1.0) * t) + " must be at least 4 dx = " + show(4.0 * dx) +
                         " and inside the measured region r < 0.81 (1 - t_end) = " + show(0.81 * (1.0 - t)));
    }
    auto p = uniform_particles<D>(noh_scene, lattice_ball<D>(1.0, dx), dx, 1.0, eos.internal_energy(1.0, 1e-6));
    for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = -p.x[i].normalized();

    // --- 3. run ----------------------------------------------------------------------
    const RunStats stats = run(p, Box<D>(), eos, opt, par);

    // --- 4. compare with the exact solution ----------------------------------------------
    const double R_shock = 0.5 * (g - 1.0) * t, rho_shocked = std::pow((g + 1.0) / (g - 1.0), D);
    const auto rho_exact = [&](double r) { return r < R_shock ? rho_shocked : std::pow(1.0 + t / r, D - 1); };
    const double r_cut = 0.9 * (1.0 - t);
    std::vector<double> r, rho, exact, shocked;
    AtomicFile profile(opt.out + "/profile.dat");
    profile.stream() << "# noh particles at t = " << t << "\n" << column_legend({"r", "rho", "v_r", "P", "rho_exact"});
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double ri = p.x[i].norm();
        if (ri >= r_cut) continue;
        r.push_back(ri), rho.push_back(p.rho[i]), exact.push_back(rho_exact(ri));
        if (ri > 0.3 * R_shock && ri < 0.8 * R_shock) shocked.push_back(p.rho[i]);
        profile.stream() << ri << ' ' << p.rho[i] << ' ' << p.v[i].dot(p.x[i]) / ri << ' ' << p.P[i] << ' '
                         << exact.back() << '\n';
    }
    profile.commit();
    const double R_front = front_radius(radial_profile(r, rho, 100, r_cut), std::pow(1.0 + t / R_shock, D - 1));
    print_result(opt, stats,
                 {{"rho_shocked", median(shocked)}, {"rho_err", median(shocked) / rho_shocked - 1.0},
                  {"R_front", R_front}, {"R_err", R_front / R_shock - 1.0}, {"R_exact", R_shock},
                  {"L1_rho_particles", particle_l1(rho, exact, 1.0)}},
                 {{"dim", show(D)}, {"kernel", opt.kernel}});
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = noh_parameters();
        if (!par.parse(argc, argv)) return;
        if (par.integer("dim") == 2) noh<2>(par);
        else noh<3>(par);
    });
}
