// collapse.cpp -- the adiabatic collapse of a cold self-gravitating gas sphere (Evrard
// 1988), 3-D: gravity pulls it in, a shock bounces out, and the energy moves between
// gravitational, kinetic and thermal forms while their sum stays constant.
//
// What it shows: self-gravity (gravity.hpp) coupled to the hydrodynamics, and the total
// energy E = E_kin + E_int + W, W = (1/2) sum m phi, conserved by the pair forces.
// Run:      make collapse                    (tree, theta = 0.5; plot plots/collapse.png)
//           make collapse ARGS='gravity=direct'
// Set-up:   (Evrard 1988; the standard test of SPH codes with gravity) G = M = R = 1,
//           rho(r) = M / (2 pi R^2 r) for r < R, u = 0.05 G M / R, gamma = 5/3, at rest.
//           The particles are a cubic lattice cut to a sphere and stretched radially,
//           r -> R (r/R)^(3/2), which turns the uniform density into rho ~ 1/r with equal
//           masses. Kernel-consistent softening (eps_ij = (h_i + h_j)/2) with its h-terms
//           (softening.hpp G7; h_terms=false leaves them out). Time unit
//           sqrt(R^3/(G M)).
// Reference: energy conservation, |E(t) - E(0)| / |W(0)|; and the energies of the
//           analytic initial state, W(0) = -(2/3) G M^2 / R, E_int(0) = 0.05 G M^2/R.
// Output:   output/collapse/{params.txt, snap_*.dat, conserved.dat (E_pot = W), result.txt}.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "run/problem_name.hpp"
#include "eos/eos.hpp"
#include "run/simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters collapse_parameters() {
    Parameters par(problem_name);
    par.add_int("n", 16, "-", "lattice cells across the diameter before stretching", between(6, 1000));
    par.add_choice("gravity", "tree", {"tree", "direct"}, "Barnes-Hut tree or direct summation");
    par.add_real("theta", 0.5, "1", "tree opening angle", between(0.0, 1.5));
    par.add_bool("quadrupole", true, "tree: quadrupole moments (else monopole only)");
    par.add_real("u0", 0.05, "G M/R", "initial specific internal energy", between(1e-4, 10.0));
    par.add_choice("softening", "kernel", {"kernel", "plummer"},
                   "kernel-consistent (eps_ij = (h_i + h_j)/2) or Plummer with a fixed eps");
    par.add_real("epsilon", 0.05, "R", "Plummer softening length", between(1e-4, 1.0));
    par.add_bool("h_terms", true, "kernel softening: the h-terms that make adaptive softening conservative");
    add_gravity_split_parameters(par, 0.0);
    add_run_parameters(par, {.t_end = 3.0, .dt_out = 0.5, .out = problem_output_dir(), .h_factor = 1.2});
    return par;
}

// --- 2. scene: 3-D gas with self-gravity, by direct summation or a tree

int collapse(const Parameters& par, const Scene& scene) {
    const double G = 1.0, M = 1.0, R = 1.0;
    const long n = par.integer("n");
    const double dx = 2.0 * R / static_cast<double>(n);
    check_particle_count<3>(scene, std::pow(static_cast<double>(n), 3) * std::numbers::pi / 6.0, par.real("h_factor"),
                            "n = " + show(n) + ": the n^3 lattice cut to the sphere");
    std::vector<Vec<3>> lattice;
    for (long i = 0; i < n; ++i)
        for (long j = 0; j < n; ++j)
            for (long k = 0; k < n; ++k) {
                const Vec<3> x = Vec<3>(i + 0.5, j + 0.5, k + 0.5) * dx - Vec<3>::Constant(R);
                if (x.norm() < R) lattice.push_back(x);
            }
    Particles<3> p(scene);
    p.resize(lattice.size());
    const double u0 = par.real("u0") * G * M / R;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = lattice[i].norm();
        const double stretched = R * std::pow(r / R, 1.5);  // uniform -> rho ~ 1/r
        p.x[i] = lattice[i] * (stretched / r);
        p.m[i] = M / static_cast<double>(p.size());
        p.rho[i] = M / (2.0 * std::numbers::pi * R * R * stretched);
        p.u[i] = u0;
    }
    const IdealGas eos(5.0 / 3.0);
    Box<3> box;  // open

    // --- 3. run ---------------------------------------------------------------------
    RunOptions opt = read_run_options(par, problem_name);
    opt.self_gravity.G = G;
    opt.self_gravity.softening = par.text("softening") == "plummer" ? Softening::plummer : Softening::kernel;
    opt.self_gravity.epsilon = par.real("epsilon") * R;
    opt.self_gravity.theta = par.real("theta");
    opt.self_gravity.quadrupole = par.flag("quadrupole");
    opt.self_gravity.h_terms = par.flag("h_terms");
    opt.gravity_split = read_gravity_split(par);
    double W_min = 0.0, E_kin_max = 0.0, drift_max = 0.0;
    double E0 = std::nan(""), W0 = 0.0;
    const auto watch = [&](double t, const Particles<3>& q) {
        const Conserved c = conserved_quantities(q, t);
        if (std::isnan(E0)) E0 = c.total(), W0 = c.potential;
        W_min = std::min(W_min, c.potential);
        E_kin_max = std::max(E_kin_max, c.kinetic);
        drift_max = std::max(drift_max, std::abs(c.total() - E0) / std::abs(W0));
    };
    const RunStats stats = run(p, box, eos, opt, par, StepObserver<3>(watch));

    // --- 4. compare: the analytic initial energies and the conservation of the total ------
    const Conserved& c0 = stats.initial;
    const double W_exact = -2.0 / 3.0 * G * M * M / R;
    print_result(opt, stats,
                 {{"W0", c0.potential}, {"W0_exact", W_exact}, {"W0_err", (c0.potential - W_exact) / W_exact},
                  {"E_int0", c0.internal}, {"W_min", W_min}, {"E_kin_max", E_kin_max},
                  {"energy_drift", (stats.final.total() - c0.total()) / std::abs(c0.potential)},
                  {"energy_drift_max", drift_max},
                  {"gravity_share", stats.gravity_cpu_seconds / stats.step_cpu_seconds},
                  {"gravity_evaluations", static_cast<double>(stats.gravity_evaluations)}},
                 {{"dim", "3"}, {"gravity", par.text("gravity")}});
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = collapse_parameters();
        if (!par.parse(argc, argv)) return;
        const bool direct = par.text("gravity") == "direct";
        collapse(par, Scene{.gravity = direct ? GravityModel::direct : GravityModel::tree});
    });
}
