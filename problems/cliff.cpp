// cliff.cpp -- granular column collapse (a cliff of fully damaged material slumps when its
// retaining wall is removed), 2-D plane strain or a 3-D slab periodic across its width
// (dim=3, `width` particles); or a heap at rest (shape=heap).
//
// What it shows: the friction of damaged material (friction.hpp, Jutzi 2015 sec. 2.3.1)
// turning a strengthless fluid into a granular solid that flows and stops.
// Run:      make cliff                   (aspect ratios a = 0.5, 1, 2, 3; plots/cliff.png)
//           build/cliff a=2 friction=inertial      (mu(I) of Jop et al. 2006)
// Set-up:   a column of height H0 = a L0 and length L0 rests against a back wall (x < 0) on a
//           floor (y < 0), both three layers of held particles of the same material; the
//           wall at x = L0 is absent from t = 0. Gravity g = 9.81 m/s^2 along -y. The column
//           starts in lithostatic equilibrium, P = rho0 g (H0 - y), S = 0. Fully damaged
//           material, D = 1: Y = mu P with mu_d = tan 20.9 deg (default), or mu(I) with
//           mu_s = tan 20.9 deg, mu_2 = tan 32.76 deg, I0 = 0.279, grain size d = H0/100 (the
//           seed's values, tests/reference/02_granular_collapse_params.dat); the inertial
//           number takes the grain density rho_s = rho0 / packing (packing 0.6: glass beads). The result
//           depends only on a and the friction (seed sec. 2.3.1), so the scale is free:
//           L0 = 1 m, rho0 = 2600 kg/m^3, linear EOS with c0 = 15 sqrt(g H0) (elastic strain
//           at the base ~0.4%), nu = 0.3. Corrected gradient, artificial viscosity
//           alpha = 0.1 (a larger alpha adds a viscous shear stress comparable to the friction).
// Reference: scaling laws of the final deposit (tests/reference/02_granular_collapse_params.dat;
//           all three are secondary: quoted by other sources, the primaries not read):
//           runout (L_inf - L0)/L0 = 1.8 a (a < 3), 2.3 a^(2/3) (a > 3): Lajeunesse et al.
//           2005, glass beads in a channel, the experiments the seed compares with and the
//           material of its friction law: `runout_err` is against this one. Also printed:
//           Lube et al. 2005, 1.2 a (a < 2.3), 1.9 a^(2/3) (quoted identically by two sources;
//           a third gives 1.6 a, 2.2 a^(2/3): conflicting), and the 2-D mu(I) continuum
//           simulations of Lagree, Staron & Popinet 2011, 2.2 a (a < 7). Height H_inf/L0 = a
//           (a < 1.15), a^0.4 above (secondary, prefactors conflicting).
// Measured: runout and height of the largest connected body at t_end (bond 1.5 dx), the
//           kinetic energy left (against the potential energy released), profiles at
//           t = tau = sqrt(H0/g) and t_end. `perturb` and `seed` displace the lattice
//           (GSL mt19937; the seed is printed; 0.1 dx by default) for an ensemble: the
//           runout of one run scatters by up to ~20% with the particle arrangement.
// Correct:  the runout near Lajeunesse's law up to a = 2, above it at a = 3; the height
//           below the height law above a = 0.5 (the measured ensembles: lecture note 05,
//           README table).
// Heap:     shape=heap: a trapezoid of height H0 = a L0, top 2 L0 wide, side slopes `slope`
//           [deg], 2 L0 of floor on either side. A slope below atan(mu_d) must stay at rest
//           (max speed near t_end), mu_d = 0 spreads; a steeper heap settles to a flank slope
//           (`flank_slope_deg`, between 1/4 and 3/4 of the height) near `repose_deg` = atan(mu).
// Output:   output/cliff/{params.txt, snap_*.dat, conserved.dat, profile.dat}, `result: ...`.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gsl/gsl_rng.h>

#include "eos.hpp"
#include "friction.hpp"
#include "simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters cliff_parameters() {
    Parameters par("cliff");
    par.add_choice("shape", "column", {"column", "heap"}, "column collapse, or a heap at rest");
    par.add_int("dim", 2, "-", "2 (plane strain) or 3 (a slab, periodic across its width)", between(2, 3));
    par.add_int("width", 6, "-", "3-D: particles across the slab", between(6, 1000));
    par.add_real("a", 1.0, "1", "aspect ratio H0/L0 of the column", between(0.1, 20.0));
    par.add_int("n", 20, "-", "particles across the smaller of H0 and L0", between(4, 1000));
    par.add_real("L0", 1.0, "m", "column length (heap: half the base width)", between(1e-3, 1e4));
    par.add_real("slope", 15.0, "deg", "side slope of the heap", between(1.0, 80.0));
    par.add_real("g", 9.81, "m/s^2", "gravity", between(1e-3, 1e3));
    par.add_real("rho0", 2600.0, "kg/m^3", "density", between(1.0, 1e5));
    par.add_real("sound_factor", 15.0, "1", "c0 / sqrt(g H0)", between(2.0, 1000.0));
    par.add_real("nu", 0.3, "1", "Poisson's ratio", between(0.0, 0.49));
    par.add_choice("friction", "constant", {"constant", "inertial"}, "mu_d, or mu(I) (friction.hpp eq. F4)");
    par.add_real("mu_d", std::tan(20.9 * std::numbers::pi / 180.0), "1", "friction coefficient (constant law)",
                 between(0.0, 10.0));
    par.add_real("mu_s", std::tan(20.9 * std::numbers::pi / 180.0), "1", "mu(I): static friction", between(0.0, 10.0));
    par.add_real("mu_2", std::tan(32.76 * std::numbers::pi / 180.0), "1", "mu(I): limit at large I", between(0.0, 10.0));
    par.add_real("I0", 0.279, "1", "mu(I): I0", between(1e-3, 10.0));
    par.add_real("grain", 0.01, "1", "grain size d / H0 (mu(I))", between(1e-5, 1.0));
    par.add_real("packing", 0.6, "1", "solid fraction of the packed grains: grain density rho_s = rho0 / packing (mu(I))",
                 between(0.1, 1.0));
    par.add_real("floor_length", 0.0, "1", "floor length / L0 (0: 1.5 x the expected runout + 1)",
                 between(0.0, 100.0));
    par.add_real("t_tau", 6.0, "1", "end time in units of tau = sqrt(H0/g)", between(0.01, 100.0));
    par.mark_run_control("t_tau");  // a restart may run on to another end
    par.add_real("perturb", 0.1, "dx", "random displacement of the granular particles (+-perturb dx)",
                 between(0.0, 0.3));
    par.add_int("seed", 1, "-", "GSL mt19937 seed of the perturbation", at_least(0));
    add_artificial_stress_parameters(par, 0.0);
    add_run_parameters(par, {.t_end = 1.0, .dt_out = 1.0, .out = "output/cliff", .h_factor = 1.3,
                             .gradient = "corrected", .alpha_visc = 0.1, .beta_visc = 0.2});
    return par;
}

// --- 2. scene: 2-D (or 3-D slab) damaged solid with friction, under gravity ---------------
template <int D>
struct CliffScene : Scene<D, Murnaghan> {
    static constexpr bool strength = true;
    static constexpr bool friction = true;
    static constexpr bool external_gravity = true;
};

// Lube et al. (2005) and Lajeunesse et al. (2005) runout laws, and the height law.
double runout_lube(double a) { return a < 2.3 ? 1.2 * a : 1.9 * std::pow(a, 2.0 / 3.0); }
double runout_lajeunesse(double a) { return a < 3.0 ? 1.8 * a : 2.3 * std::pow(a, 2.0 / 3.0); }
double runout_lagree(double a) { return a < 7.0 ? 2.2 * a : 3.9 * std::pow(a, 0.7); }  // 2-D mu(I) continuum
double height_law(double a) { return a < 1.15 ? a : std::pow(a, 0.4); }

// Top of the deposit in columns of width dx: the highest particle + dx/2 (0 where empty).
// (In 3-D the highest over the slab's width.)
template <int D>
std::vector<double> surface_profile(const Particles<CliffScene<D>>& p, const std::vector<int>& in_body,
                                    double x_max, double dx) {
    std::vector<double> top(static_cast<std::size_t>(std::ceil(x_max / dx)) + 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.fixed[i] || !in_body[i] || p.x[i][0] < 0.0 || p.x[i][0] >= x_max) continue;
        double& t = top[static_cast<std::size_t>(p.x[i][0] / dx)];
        t = std::max(t, p.x[i][D - 1] + 0.5 * dx);
    }
    return top;
}

template <int D>
int cliff(const Parameters& par) {
    using Scene = CliffScene<D>;
    const bool heap = par.text("shape") == "heap";
    const double a = par.real("a"), L0 = par.real("L0"), g = par.real("g"), rho0 = par.real("rho0");
    const double H0 = a * L0;
    const double dx = std::min(H0, L0) / static_cast<double>(par.integer("n"));
    const double c0 = par.real("sound_factor") * std::sqrt(g * H0), nu = par.real("nu");
    const double K = rho0 * c0 * c0, G = 3.0 * K * (1.0 - 2.0 * nu) / (2.0 * (1.0 + nu));
    const Murnaghan eos(rho0, K);
    const double tau = std::sqrt(H0 / g);
    const double slope = par.real("slope") * std::numbers::pi / 180.0;
    double floor_length = par.real("floor_length") * L0;
    // heap: its base 2 (L0 + H0/tan slope) wide, with 2 L0 of floor on either side
    const double heap_margin = 2.0 * L0;
    if (floor_length == 0.0) floor_length = heap ? 2.0 * (L0 + H0 / std::tan(slope)) + 2.0 * heap_margin
                                                 : L0 * (1.0 + 1.5 * std::max(runout_lube(a), runout_lajeunesse(a)));

    // --- the particles: column (or heap), floor and back wall -------------------------
    const double heap_width = 2.0 * L0 + 2.0 * H0 / std::tan(slope);
    check_particle_count<Scene>((3.0 * (floor_length / dx + 3.0) + 3.0 * (H0 / dx + 3.0) +
                                 (heap ? heap_width : L0) * H0 / (dx * dx)) * (D == 3 ? par.integer("width") : 1),
                                par.real("h_factor"), "n = " + show(par.integer("n")) + ", floor_length = " +
                                show(floor_length / L0) + " L0");
    struct Seed { Vec<2> x; bool wall; };
    std::vector<Seed> seeds;
    const int layers = 3;
    const long nx_floor = std::lround(floor_length / dx);
    for (long i = -layers; i < nx_floor; ++i) {
        for (int j = -layers; j < 0; ++j) seeds.push_back({Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), true});
    }
    const long ny = std::lround(H0 / dx);
    if (!heap) {
        for (int i = -layers; i < 0; ++i) {  // back wall, a little higher than the column
            for (long j = 0; j < ny + layers; ++j) seeds.push_back({Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), true});
        }
    }
    const long nx = std::lround((heap ? heap_width : L0) / dx);
    const double x_start = heap ? heap_margin : 0.0;
    const double x_heap_centre = x_start + 0.5 * nx * dx;
    for (long i = 0; i < nx; ++i) {
        for (long j = 0; j < ny; ++j) {
            const Vec<2> x(x_start + (i + 0.5) * dx, (j + 0.5) * dx);
            if (heap && std::abs(x[0] - x_heap_centre) > L0 + (H0 - x[1]) / std::tan(slope)) continue;
            seeds.push_back({x, false});
        }
    }
    if (heap && !(x_start + nx * dx < floor_length)) throw InputError("floor_length is shorter than the heap");
    if (!heap && !(floor_length >= 1.5 * L0)) {
        throw InputError("floor_length = " + show(floor_length / L0) + " L0: the floor must reach past the "
                         "column (at least 1.5 L0; 0 chooses 1.5 x the expected runout + 1)");
    }

    // An ensemble of runs with displaced lattices measures how much the deposit depends on
    // the particle arrangement (the front of a granular flow is a few particles thick).
    const double perturb = par.real("perturb");
    if (perturb > 0.0) {
        gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(rng, static_cast<unsigned long>(par.integer("seed")));
        std::printf("cliff: lattice perturbed by +-%g dx, GSL mt19937 seed %ld\n", perturb, par.integer("seed"));
        for (Seed& seed : seeds) {
            if (seed.wall) continue;
            for (int d = 0; d < 2; ++d) seed.x[d] += perturb * dx * (2.0 * gsl_rng_uniform(rng) - 1.0);
            seed.x[1] = std::max(seed.x[1], 0.5 * (1.0 - perturb) * dx);  // stay above the floor
        }
        gsl_rng_free(rng);
    }
    // 3-D: the same section repeated across a periodic slab of `width` particles (y).
    const long width = D == 3 ? par.integer("width") : 1;
    Particles<Scene> p;
    p.resize(seeds.size() * width);
    p.fixed.assign(p.size(), 0);
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Seed& seed = seeds[k % seeds.size()];
        const Vec<2> x = seed.x;  // (along the flow, up)
        // lithostatic: the weight of the column above (the floor under the column carries H0)
        const bool under_column = heap ? std::abs(x[0] - x_heap_centre) < L0 : x[0] < L0;
        const double depth = x[1] < 0.0 ? (under_column ? H0 : 0.0) - x[1] : H0 - x[1];
        const double P = seed.wall && !under_column && x[1] < 0.0 ? 0.0 : rho0 * g * std::max(0.0, depth);
        p.x[k][0] = x[0];
        p.x[k][D - 1] = x[1];
        if constexpr (D == 3) p.x[k][1] = (static_cast<double>(k / seeds.size()) + 0.5) * dx;
        p.rho[k] = rho0 * (1.0 + P / K);  // linear EOS
        p.m[k] = p.rho[k] * std::pow(dx, D);
        p.damage[k] = 1.0;
        p.fixed[k] = seed.wall;
    }
    Box<D> box;  // open, and periodic across the slab in 3-D
    if constexpr (D == 3) {
        box.periodic[1] = true;
        box.lo[1] = 0.0;
        box.hi[1] = static_cast<double>(width) * dx;
    }
    double back0 = floor_length, front0 = 0.0, top0 = 0.0;  // the granular material at t = 0
    for (std::size_t k = 0; k < p.size(); ++k) {
        if (p.fixed[k]) continue;
        back0 = std::min(back0, p.x[k][0]);
        front0 = std::max(front0, p.x[k][0]);
        top0 = std::max(top0, p.x[k][D - 1] + 0.5 * dx);
    }

    // --- 3. run, recording the profile at t = tau --------------------------------------
    if (par.given("t_end") || par.given("dt_out")) {
        throw InputError("cliff: the times are set in units of tau = sqrt(H0/g): use t_tau "
                         "(snapshots every t_tau/6), not t_end or dt_out");
    }
    RunOptions opt = read_run_options(par, "cliff");
    opt.t_end = par.real("t_tau") * tau;
    opt.dt_out = opt.t_end / 6.0;
    opt.gravity = g;
    opt.strength = {G, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    read_artificial_stress(par, dx)};
    const double tan_s = par.real("mu_s"), mu_d = par.real("mu_d");
    opt.friction = {.cohesion = 0.0, .Y_M = std::numeric_limits<double>::infinity(),
                    .mu_i = 10.0 * std::max({mu_d, tan_s, par.real("mu_2"), 1.0}),  // Y_i >= Y_d always
                    .mu_d = mu_d,
                    .law = par.text("friction") == "inertial" ? FrictionLaw::inertial : FrictionLaw::constant,
                    .mu_s = tan_s, .mu_2 = par.real("mu_2"), .I0 = par.real("I0"),
                    .grain_size = par.real("grain") * H0, .grain_density = rho0 / par.real("packing")};
    const double x_max = floor_length;
    std::vector<double> profile_tau;
    double max_speed = 0.0;
    const auto observe = [&](double t, const Particles<Scene>& q) {
        if (profile_tau.empty() && t >= tau) profile_tau = surface_profile<D>(q, std::vector<int>(q.size(), 1), x_max, dx);
        if (t > 0.9 * opt.t_end) {
            for (std::size_t i = 0; i < q.size(); ++i) max_speed = std::max(max_speed, q.v[i].norm());
        }
    };
    const RunStats stats = run(p, box, eos, opt, par, StepObserver<Scene>(observe));

    // --- 4. compare the deposit with the experimental laws ------------------------------
    std::vector<Vec<D>> moving;  // the granular particles only
    std::vector<std::size_t> slot;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.fixed[i]) moving.push_back(p.x[i]), slot.push_back(i);
    }
    const Bodies bodies = find_bodies<D>(moving, 1.5 * dx, box);
    std::vector<long> body_size(bodies.count, 0);
    for (int label : bodies.label) ++body_size[label];
    const int largest = static_cast<int>(std::max_element(body_size.begin(), body_size.end()) - body_size.begin());
    std::vector<int> in_body(p.size(), 0);
    double front = 0.0, back = x_max, top = 0.0;
    for (std::size_t k = 0; k < moving.size(); ++k) {
        if (bodies.label[k] != largest) continue;
        in_body[slot[k]] = 1;
        front = std::max(front, moving[k][0] + 0.5 * dx);
        back = std::min(back, moving[k][0] - 0.5 * dx);
        top = std::max(top, moving[k][D - 1] + 0.5 * dx);
    }
    const std::vector<double> profile_end = surface_profile<D>(p, in_body, x_max, dx);
    if (profile_tau.empty()) profile_tau.assign(profile_end.size(), std::nan(""));
    AtomicFile file(opt.out + "/profile.dat");
    file.stream() << "# cliff a = " << a << ": deposit surface at t = tau and at t_end = " << opt.t_end << " s\n"
                  << column_legend({"x / L0", "height / H0 at t = tau", "height / H0 at t_end"});
    for (std::size_t b = 0; b < profile_end.size(); ++b) {
        file.stream() << (b + 0.5) * dx / L0 << ' ' << profile_tau[b] / H0 << ' ' << profile_end[b] / H0 << '\n';
    }
    file.commit();

    const double released = stats.initial.potential - stats.final.potential;
    const double kinetic_left = released > 0.0 ? stats.final.kinetic / released : 0.0;
    if (heap) {
        const double spread = (front - back) - (front0 - back0 + dx);
        // the right flank's slope between a quarter and three quarters of the top height
        double x_high = 0.0, x_low = 0.0;
        for (std::size_t b = 0; b < profile_end.size(); ++b) {
            const double x = (b + 0.5) * dx;
            if (x < x_heap_centre) continue;
            if (profile_end[b] >= 0.75 * top) x_high = x;
            if (profile_end[b] >= 0.25 * top) x_low = x;
        }
        // (x_low == x_high: the drop lies within one column, a vertical flank: 90 deg)
        const double flank = std::atan2(0.5 * top, x_low - x_high) * 180.0 / std::numbers::pi;
        print_result(opt, stats,
                     {{"max_speed_end", max_speed}, {"max_speed_over_sqrt_gH", max_speed / std::sqrt(g * H0)},
                      {"spread_over_L0", spread / L0}, {"height_change_over_H0", (top - top0) / H0},
                      {"flank_slope_deg", flank},
                      {"repose_deg", std::atan(opt.friction.law == FrictionLaw::constant ? mu_d : tan_s) * 180.0 / std::numbers::pi},
                      {"energy_drift", (stats.final.total() - stats.initial.total()) / (rho0 * g * H0 * H0 * L0)}},
                     {{"dim", show(D)}, {"shape", "heap"}, {"friction", par.text("friction")}});
        return 0;
    }
    const double runout = (front - L0) / L0, height = top / L0;
    print_result(opt, stats,
                 {{"a", a}, {"runout", runout}, {"runout_lajeunesse", runout_lajeunesse(a)},
                  {"runout_err", (runout - runout_lajeunesse(a)) / runout_lajeunesse(a)},
                  {"runout_lube", runout_lube(a)}, {"runout_lagree", runout_lagree(a)}, {"height", height},
                  {"height_law", height_law(a)}, {"height_err", (height - height_law(a)) / height_law(a)},
                  {"kinetic_left", kinetic_left}, {"max_speed_over_sqrt_gH", max_speed / std::sqrt(g * H0)},
                  {"energy_drift", (stats.final.total() - stats.initial.total()) / released}},
                 {{"dim", show(D)}, {"shape", "column"}, {"friction", par.text("friction")}});
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main("cliff", [&] {
        Parameters par = cliff_parameters();
        if (!par.parse(argc, argv)) return;
        if (par.integer("dim") == 3) cliff<3>(par);
        else cliff<2>(par);
    });
}
