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
//           paper's values, tests/reference/02_granular_collapse_params.dat); the inertial
//           number takes the grain density rho_s = rho0 / packing (packing 0.6: glass beads). The result
//           depends only on a and the friction (Jutzi 2015 sec. 2.3.1), so the scale is free:
//           L0 = 1 m, rho0 = 2600 kg/m^3, linear EOS with c0 = 15 sqrt(g H0) (elastic strain
//           at the base ~0.4%), nu = 0.3. Corrected gradient, artificial viscosity
//           alpha = 0.1 (a larger alpha adds a viscous shear stress comparable to the friction).
// Reference: scaling laws of the final deposit (tests/reference/02_granular_collapse_params.dat;
//           all three are secondary: quoted by other sources, the primaries not read):
//           runout (L_inf - L0)/L0 = 1.8 a (a < 3), 2.3 a^(2/3) (a > 3): Lajeunesse et al.
//           2005, glass beads in a channel, the experiments Jutzi (2015) compares with and the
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
//           docs/validation.md).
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

#include "run/problem_name.hpp"
#include "eos/eos.hpp"
#include "physics/friction.hpp"
#include "run/simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters cliff_parameters() {
    Parameters par(problem_name);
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
    par.add_int("snapshots", 6, "-", "snapshots after the first, evenly over t_tau (make movie-cliff: 40)",
                between(1, 1000));
    par.mark_run_control("snapshots");
    par.add_real("perturb", 0.1, "dx", "random displacement of the granular particles (+-perturb dx)",
                 between(0.0, 0.3));
    par.add_int("seed", 1, "-", "GSL mt19937 seed of the perturbation", at_least(0));
    add_artificial_stress_parameters(par, 0.0);
    add_run_parameters(par, {.t_end = 1.0, .dt_out = 1.0, .out = problem_output_dir(), .h_factor = 1.3,
                             .gradient = "corrected", .alpha_visc = 0.1, .beta_visc = 0.2});
    return par;
}

// --- 2. scene: 2-D (or 3-D slab) damaged solid with friction, under gravity
const Scene cliff_scene{.strength = true, .friction = true, .external_gravity = true};

// Lube et al. (2005) and Lajeunesse et al. (2005) runout laws, and the height law.
double runout_lube(double a) { return a < 2.3 ? 1.2 * a : 1.9 * std::pow(a, 2.0 / 3.0); }
double runout_lajeunesse(double a) { return a < 3.0 ? 1.8 * a : 2.3 * std::pow(a, 2.0 / 3.0); }
double runout_lagree(double a) { return a < 7.0 ? 2.2 * a : 3.9 * std::pow(a, 0.7); }  // 2-D mu(I) continuum
double height_law(double a) { return a < 1.15 ? a : std::pow(a, 0.4); }

// Top of the deposit in columns of width dx: the highest particle + dx/2 (0 where empty).
// (In 3-D the highest over the slab's width.)
template <int D>
std::vector<double> surface_profile(const Particles<D>& p, const std::vector<int>& in_body,
                                    double x_max, double dx) {
    std::vector<double> top(static_cast<std::size_t>(std::ceil(x_max / dx)) + 1, 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.fixed[i] || !in_body[i] || p.x[i][0] < 0.0 || p.x[i][0] >= x_max) continue;
        double& t = top[static_cast<std::size_t>(p.x[i][0] / dx)];
        t = std::max(t, p.x[i][D - 1] + 0.5 * dx);
    }
    return top;
}

// The column (or heap) and its floor: sizes, the material, and where the floor ends.
struct CliffGeometry {
    bool heap;
    double a, L0, H0, g, rho0, dx, K, G, tau, slope;
    double floor_length;         // [m]
    double heap_margin = 0.0;    // heap: floor on either side of its base [m]
    double x_start = 0.0;        // where the granular lattice begins [m]
    double x_heap_centre = 0.0;  // [m]
    double base_width = 0.0;     // of the column (L0) or the heap's base [m]
    long nx = 0, ny = 0;         // lattice columns and rows of the granular material
};

CliffGeometry cliff_geometry(const Parameters& par) {
    CliffGeometry c;
    c.heap = par.text("shape") == "heap";
    c.a = par.real("a"), c.L0 = par.real("L0"), c.g = par.real("g"), c.rho0 = par.real("rho0");
    c.H0 = c.a * c.L0;
    c.dx = std::min(c.H0, c.L0) / static_cast<double>(par.integer("n"));
    const double c0 = par.real("sound_factor") * std::sqrt(c.g * c.H0), nu = par.real("nu");
    c.K = c.rho0 * c0 * c0, c.G = 3.0 * c.K * (1.0 - 2.0 * nu) / (2.0 * (1.0 + nu));
    c.tau = std::sqrt(c.H0 / c.g);
    c.slope = par.real("slope") * std::numbers::pi / 180.0;
    c.floor_length = par.real("floor_length") * c.L0;
    // heap: its base 2 (L0 + H0/tan slope) wide, with 2 L0 of floor on either side
    c.heap_margin = 2.0 * c.L0;
    if (c.floor_length == 0.0) {
        c.floor_length = c.heap ? 2.0 * (c.L0 + c.H0 / std::tan(c.slope)) + 2.0 * c.heap_margin
                                : c.L0 * (1.0 + 1.5 * std::max(runout_lube(c.a), runout_lajeunesse(c.a)));
    }
    c.base_width = c.heap ? 2.0 * c.L0 + 2.0 * c.H0 / std::tan(c.slope) : c.L0;
    c.ny = std::lround(c.H0 / c.dx);
    c.nx = std::lround(c.base_width / c.dx);
    c.x_start = c.heap ? c.heap_margin : 0.0;
    c.x_heap_centre = c.x_start + 0.5 * c.nx * c.dx;
    return c;
}

// One lattice point of the 2-D section: a wall particle (held) or a granular one.
struct Seed {
    Vec<2> x;
    bool wall;
};

// The section: three layers of floor, the back wall (a column), the column or the heap,
// the granular points displaced at random by up to +-perturb dx (an ensemble of runs with
// displaced lattices measures how much the deposit depends on the particle arrangement:
// the front of a granular flow is a few particles thick).
std::vector<Seed> cliff_section(const CliffGeometry& c, const Parameters& par) {
    std::vector<Seed> seeds;
    const int layers = 3;
    const double dx = c.dx;
    for (long i = -layers; i < std::lround(c.floor_length / dx); ++i) {
        for (int j = -layers; j < 0; ++j) seeds.push_back({Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), true});
    }
    if (!c.heap) {
        for (int i = -layers; i < 0; ++i) {  // back wall, a little higher than the column
            for (long j = 0; j < c.ny + layers; ++j) seeds.push_back({Vec<2>((i + 0.5) * dx, (j + 0.5) * dx), true});
        }
    }
    for (long i = 0; i < c.nx; ++i) {
        for (long j = 0; j < c.ny; ++j) {
            const Vec<2> x(c.x_start + (i + 0.5) * dx, (j + 0.5) * dx);
            if (c.heap && std::abs(x[0] - c.x_heap_centre) > c.L0 + (c.H0 - x[1]) / std::tan(c.slope)) continue;
            seeds.push_back({x, false});
        }
    }
    if (c.heap && !(c.x_start + c.nx * dx < c.floor_length)) throw InputError("floor_length is shorter than the heap");
    if (!c.heap && !(c.floor_length >= 1.5 * c.L0)) {
        throw InputError("floor_length = " + show(c.floor_length / c.L0) + " L0: the floor must reach past the "
                         "column (at least 1.5 L0; 0 chooses 1.5 x the expected runout + 1)");
    }
    const double perturb = par.real("perturb");
    if (perturb > 0.0) {
        gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
        gsl_rng_set(rng, static_cast<unsigned long>(par.integer("seed")));
        std::printf("%s: lattice perturbed by +-%g dx, GSL mt19937 seed %ld\n", problem_name, perturb, par.integer("seed"));
        for (Seed& seed : seeds) {
            if (seed.wall) continue;
            for (int d = 0; d < 2; ++d) seed.x[d] += perturb * dx * (2.0 * gsl_rng_uniform(rng) - 1.0);
            seed.x[1] = std::max(seed.x[1], 0.5 * (1.0 - perturb) * dx);  // stay above the floor
        }
        gsl_rng_free(rng);
    }
    return seeds;
}

// The particles of the section, repeated across a periodic slab of `width` particles (y)
// in 3-D, at the lithostatic density of the column above them (the floor under the
// column carries H0), fully damaged (granular), the walls held.
template <int D>
Particles<D> cliff_particles(const std::vector<Seed>& seeds, const CliffGeometry& c, long width) {
    Particles<D> p(cliff_scene);
    p.resize(seeds.size() * width);
    p.fixed.assign(p.size(), 0);
    for (std::size_t k = 0; k < p.size(); ++k) {
        const Seed& seed = seeds[k % seeds.size()];
        const Vec<2> x = seed.x;  // (along the flow, up)
        const bool under_column = c.heap ? std::abs(x[0] - c.x_heap_centre) < c.L0 : x[0] < c.L0;
        const double depth = x[1] < 0.0 ? (under_column ? c.H0 : 0.0) - x[1] : c.H0 - x[1];
        const double P = seed.wall && !under_column && x[1] < 0.0 ? 0.0 : c.rho0 * c.g * std::max(0.0, depth);
        p.x[k][0] = x[0];
        p.x[k][D - 1] = x[1];
        if constexpr (D == 3) p.x[k][1] = (static_cast<double>(k / seeds.size()) + 0.5) * c.dx;
        p.rho[k] = c.rho0 * (1.0 + P / c.K);  // linear EOS
        p.m[k] = p.rho[k] * std::pow(c.dx, D);
        p.damage[k] = 1.0;
        p.fixed[k] = seed.wall;
    }
    return p;
}

// The run's options: times in units of tau, gravity, the elastic solid and its friction.
RunOptions cliff_run_options(const Parameters& par, const CliffGeometry& c) {
    if (par.given("t_end") || par.given("dt_out")) {
        throw InputError("the times are set in units of tau = sqrt(H0/g): use t_tau "
                         "(and `snapshots`, evenly over it), not t_end or dt_out");
    }
    RunOptions opt = read_run_options(par, problem_name);
    opt.t_end = par.real("t_tau") * c.tau;
    opt.dt_out = opt.t_end / par.integer("snapshots");
    opt.external_g = c.g;
    opt.strength = {c.G, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    read_artificial_stress(par, c.dx)};
    const double tan_s = par.real("mu_s"), mu_d = par.real("mu_d");
    opt.friction = {.cohesion = 0.0, .Y_M = std::numeric_limits<double>::infinity(),
                    .mu_i = 10.0 * std::max({mu_d, tan_s, par.real("mu_2"), 1.0}),  // Y_i >= Y_d always
                    .mu_d = mu_d,
                    .law = par.text("friction") == "inertial" ? FrictionLaw::inertial : FrictionLaw::constant,
                    .mu_s = tan_s, .mu_2 = par.real("mu_2"), .I0 = par.real("I0"),
                    .grain_size = par.real("grain") * c.H0, .grain_density = c.rho0 / par.real("packing")};
    return opt;
}

// The extent of the granular material (`in_body`: of the largest connected body only).
struct Extent {
    double back, front = 0.0, top = 0.0;
};

template <int D>
Extent granular_extent(const Particles<D>& p, double dx, double back, const std::vector<int>* in_body) {
    Extent e{back};
    for (std::size_t k = 0; k < p.size(); ++k) {
        if (p.fixed[k] || (in_body && !(*in_body)[k])) continue;
        e.back = std::min(e.back, p.x[k][0] - (in_body ? 0.5 * dx : 0.0));
        e.front = std::max(e.front, p.x[k][0] + (in_body ? 0.5 * dx : 0.0));
        e.top = std::max(e.top, p.x[k][D - 1] + 0.5 * dx);
    }
    return e;
}

// The particles of the largest connected granular body (1) and the others (0).
template <int D>
std::vector<int> largest_granular_body(const Particles<D>& p, double dx, const Box<D>& box) {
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
    for (std::size_t k = 0; k < moving.size(); ++k) in_body[slot[k]] = bodies.label[k] == largest;
    return in_body;
}

// profile.dat: the deposit's surface at t = tau and at t_end.
void write_profiles(const std::string& out, const CliffGeometry& c, double t_end, const std::vector<double>& at_tau,
                    const std::vector<double>& at_end) {
    AtomicFile file(out + "/profile.dat");
    file.stream() << "# cliff a = " << c.a << ": deposit surface at t = tau and at t_end = " << t_end << " s\n"
                  << column_legend({"x / L0", "height / H0 at t = tau", "height / H0 at t_end"});
    for (std::size_t b = 0; b < at_end.size(); ++b) {
        file.stream() << (b + 0.5) * c.dx / c.L0 << ' ' << at_tau[b] / c.H0 << ' ' << at_end[b] / c.H0 << '\n';
    }
    file.commit();
}

// The heap's right flank: its slope between a quarter and three quarters of the top height
// (x_low == x_high: the drop lies within one column, a vertical flank: 90 deg).
double flank_slope_deg(const std::vector<double>& profile, const CliffGeometry& c, double top) {
    double x_high = 0.0, x_low = 0.0;
    for (std::size_t b = 0; b < profile.size(); ++b) {
        const double x = (b + 0.5) * c.dx;
        if (x < c.x_heap_centre) continue;
        if (profile[b] >= 0.75 * top) x_high = x;
        if (profile[b] >= 0.25 * top) x_low = x;
    }
    return std::atan2(0.5 * top, x_low - x_high) * 180.0 / std::numbers::pi;
}

// The refusal of too many particles: the floor's and the wall's three layers and the body, times the width.
template <int D>
void check_cliff_particle_count(const Parameters& par, const CliffGeometry& c) {
    const double dx = c.dx, L0 = c.L0, H0 = c.H0;
    check_particle_count<D>(cliff_scene, (3.0 * (c.floor_length / dx + 3.0) + 3.0 * (H0 / dx + 3.0) +
                                 c.base_width * H0 / (dx * dx)) * (D == 3 ? par.integer("width") : 1),
                                par.real("h_factor"), "n = " + show(par.integer("n")) + ", floor_length = " +
                                show(c.floor_length / L0) + " L0");
}

// The box of a slab `width` spacings across.
template <int D>
Box<D> slab_box(long width, double dx) {
    Box<D> box;  // open, and periodic across the slab in 3-D
    if constexpr (D == 3) {
        box.periodic[1] = true;
        box.lo[1] = 0.0;
        box.hi[1] = static_cast<double>(width) * dx;
    }
    return box;
}

template <int D>
int cliff(const Parameters& par) {
    const CliffGeometry c = cliff_geometry(par);
    const double dx = c.dx, L0 = c.L0, H0 = c.H0, g = c.g;
    const Murnaghan eos(c.rho0, c.K);
    check_cliff_particle_count<D>(par, c);
    const long width = D == 3 ? par.integer("width") : 1;
    Particles<D> p = cliff_particles<D>(cliff_section(c, par), c, width);
    const Box<D> box = slab_box<D>(width, dx);
    const Extent start = granular_extent<D>(p, dx, c.floor_length, nullptr);

    // --- 3. run, recording the profile at t = tau --------------------------------------
    const RunOptions opt = cliff_run_options(par, c);
    std::vector<double> profile_tau;
    double max_speed = 0.0;
    const auto observe = [&](double t, const Particles<D>& q) {
        if (profile_tau.empty() && t >= c.tau) {
            profile_tau = surface_profile<D>(q, std::vector<int>(q.size(), 1), c.floor_length, dx);
        }
        if (t > 0.9 * opt.t_end) {
            for (std::size_t i = 0; i < q.size(); ++i) max_speed = std::max(max_speed, q.v[i].norm());
        }
    };
    const RunStats stats = run(p, box, eos, opt, par, StepObserver<D>(observe));

    // --- 4. compare the deposit with the experimental laws ------------------------------
    const std::vector<int> in_body = largest_granular_body<D>(p, dx, box);
    const Extent end = granular_extent<D>(p, dx, c.floor_length, &in_body);
    const std::vector<double> profile_end = surface_profile<D>(p, in_body, c.floor_length, dx);
    if (profile_tau.empty()) profile_tau.assign(profile_end.size(), std::nan(""));
    write_profiles(opt.out, c, opt.t_end, profile_tau, profile_end);
    const double released = stats.initial.potential - stats.final.potential;
    const double drift = stats.final.total() - stats.initial.total();
    const double speed = max_speed / std::sqrt(g * H0);
    const std::vector<std::pair<std::string, std::string>> labels{
        {"dim", show(D)}, {"shape", c.heap ? "heap" : "column"}, {"friction", par.text("friction")}};
    if (c.heap) {
        const double repose = opt.friction.law == FrictionLaw::constant ? opt.friction.mu_d : opt.friction.mu_s;
        print_result(opt, stats,
                     {{"max_speed_end", max_speed}, {"max_speed_over_sqrt_gH", speed},
                      {"spread_over_L0", ((end.front - end.back) - (start.front - start.back + dx)) / L0},
                      {"height_change_over_H0", (end.top - start.top) / H0},
                      {"flank_slope_deg", flank_slope_deg(profile_end, c, end.top)},
                      {"repose_deg", std::atan(repose) * 180.0 / std::numbers::pi},
                      {"energy_drift", drift / (c.rho0 * g * H0 * H0 * L0)}},
                     labels);
        return 0;
    }
    const double a = c.a, runout = (end.front - L0) / L0, height = end.top / L0;
    print_result(opt, stats,
                 {{"a", a}, {"runout", runout}, {"runout_lajeunesse", runout_lajeunesse(a)},
                  {"runout_err", (runout - runout_lajeunesse(a)) / runout_lajeunesse(a)},
                  {"runout_lube", runout_lube(a)}, {"runout_lagree", runout_lagree(a)}, {"height", height},
                  {"height_law", height_law(a)}, {"height_err", (height - height_law(a)) / height_law(a)},
                  {"kinetic_left", released > 0.0 ? stats.final.kinetic / released : 0.0},
                  {"max_speed_over_sqrt_gH", speed}, {"energy_drift", drift / released}},
                 labels);
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = cliff_parameters();
        if (!par.parse(argc, argv)) return;
        if (par.integer("dim") == 3) cliff<3>(par);
        else cliff<2>(par);
    });
}
