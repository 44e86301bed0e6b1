// rings.cpp -- two elastic rubber rings collide head-on and rebound (2-D plane strain).
//
// What it shows: the tensile instability and its cure. Where a solid is stretched, SPH
// particles attract and clump; without a correction the rings crack and break up soon
// after contact. With the artificial stress (strength.hpp eqs. S7-S9) they rebound whole.
// Run:      make rings                       (artificial stress on; plot plots/rings.png)
//           make rings ARGS='stress_eps=0'   (off: the instability shows)
// Set-up:   (Monaghan 2000; Gray, Monaghan & Swift 2001; as coded in pysph and miluphcuda,
//           tests/reference/03_elastic_tests.dat) rings of radii 0.03 and 0.04 m centred at
//           x = -+0.041 m (outer edges 2 mm apart), rho0 = 1 kg/m^3, E = 1e7 Pa, nu = 0.3975
//           (G/K = 0.22), linear EOS P = K (rho/rho0 - 1), each ring moving at 0.059 c0
//           towards the other, artificial stress epsilon = 0.3, n = 4. The particles lie on
//           concentric circles of spacing dx (a smooth surface, no lattice staircase).
//           `offset_y` shifts the rings apart in y for a glancing collision, which has
//           angular momentum.
// Reference: there are no published numbers for this test (rebound time, restitution).
//           What is measured is what must hold: the rings stay whole (connected components
//           of the graph of particles closer than 1.5 dx: 2 at the end, never more), no
//           clumping (the closest pair), rebound (the rings' centre-of-mass velocities
//           reverse; restitution = -v_rel(end)/v_rel(0)), and the conservation of momentum,
//           angular momentum (relative to sum m |x| |v|) and total energy.
// Output:   output/rings/{params.txt, snap_*.dat, conserved.dat, rings.dat}, `result: ...`.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "run/problem_name.hpp"
#include "eos/eos.hpp"
#include "run/simulation.hpp"
#include "physics/strength.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters rings_parameters() {
    Parameters par(problem_name);
    par.add_real("dx", 1e-3, "m", "particle spacing (2 to 1000 across the ring)", between(1e-6, 1.0));
    par.add_real("r_in", 0.03, "m", "inner radius", between(1e-4, 10.0));
    par.add_real("r_out", 0.04, "m", "outer radius", between(1e-4, 10.0));
    par.add_real("offset", 0.041, "m", "distance of each ring centre from x = 0", between(1e-4, 100.0));
    par.add_real("offset_y", 0.0, "m", "y distance between the centres (glancing collision; below 2 r_out)",
                 between(0.0, 20.0));
    par.add_real("E", 1e7, "Pa", "Young's modulus", between(1e3, 1e12));
    par.add_real("nu", 0.3975, "1", "Poisson's ratio", between(0.0, 0.4999));
    par.add_real("rho0", 1.0, "kg/m^3", "density", between(1e-3, 1e5));
    par.add_real("speed", 0.059, "1", "speed of each ring / c0", between(1e-4, 0.5));
    par.add_real("bond", 1.5, "1", "bond length / dx for counting bodies", between(1.0, 4.0));
    add_artificial_stress_parameters(par, 0.3);
    add_run_parameters(par, {.t_end = 4e-4, .dt_out = 4e-5, .out = problem_output_dir(), .h_factor = 1.5,
                             .gradient = "corrected"});
    return par;
}

// --- 2. scene: 2-D solid with strength, linear (Murnaghan n = 1) EOS
const Scene rings_scene{.strength = true};

// One ring on concentric circles of spacing dx, centred at c: positions and masses.
struct Ring {
    std::vector<Vec<2>> x;
    std::vector<double> m;
};

Ring ring_particles(Vec<2> c, double r_in, double r_out, double dx, double rho0) {
    Ring ring;
    const long layers = std::max(1L, std::lround((r_out - r_in) / dx));
    const double dr = (r_out - r_in) / layers;
    for (long k = 0; k < layers; ++k) {
        const double r = r_in + (k + 0.5) * dr;
        const long count = std::max(3L, std::lround(2.0 * std::numbers::pi * r / dx));
        for (long a = 0; a < count; ++a) {
            const double phi = 2.0 * std::numbers::pi * (a + 0.5 * (k % 2)) / count;
            ring.x.push_back(c + r * Vec<2>(std::cos(phi), std::sin(phi)));
            ring.m.push_back(rho0 * 2.0 * std::numbers::pi * r * dr / count);
        }
    }
    return ring;
}

struct RingsSample {
    double t;
    int bodies;
    double closest, v_left, v_right;
};

// Refuses rings that overlap, miss, or are too thin or too fine to resolve.
void check_rings(const Parameters& par) {
    const double dx = par.real("dx"), r_in = par.real("r_in"), r_out = par.real("r_out");
    if (!(r_in < r_out)) throw InputError("r_in must be smaller than r_out");
    const double across = (r_out - r_in) / dx;
    if (!(across >= 2.0 && across <= 1000.0)) {
        throw InputError("(r_out - r_in) / dx = " + show(across) + ": a ring needs 2 to 1000 particles "
                         "across its thickness");
    }
    if (!(par.real("offset") > r_out)) throw InputError("offset must exceed r_out: the rings would overlap");
    if (!(par.real("offset_y") < 2.0 * r_out)) {
        throw InputError("offset_y must be below 2 r_out: the rings would miss");
    }
    check_particle_count<2>(rings_scene, 4.0 * std::numbers::pi * (r_out * r_out - r_in * r_in) / (dx * dx),
                                     par.real("h_factor"), "two rings of thickness " + show(across) + " dx");
}

// The particles of both rings, the left one (first) moving at +speed, the right at -speed.
Particles<2> two_rings(const Ring& left, const Ring& right, double speed, double rho0) {
    const std::size_t n_left = left.x.size();
    Particles<2> p(rings_scene);
    p.resize(n_left + right.x.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool is_left = i < n_left;
        const Ring& ring = is_left ? left : right;
        const std::size_t k = is_left ? i : i - n_left;
        p.x[i] = ring.x[k];
        p.m[i] = ring.m[k];
        p.v[i] = Vec<2>(is_left ? speed : -speed, 0.0);
        p.rho[i] = rho0;
        p.u[i] = 0.0;
    }
    return p;
}

// rings.dat: the samples against time.
void write_samples(const std::string& path, const std::vector<RingsSample>& samples, double bond, double dx,
                   double c0) {
    AtomicFile file(path);
    file.stream() << "# rings: bodies (components at bond " << bond << " dx), closest pair, "
                  << "ring centre-of-mass velocities\n"
                  << column_legend({"t [s]", "bodies", "closest pair / dx", "v_x left ring / c0",
                                    "v_x right ring / c0"});
    for (const RingsSample& s : samples) {
        file.stream() << s.t << ' ' << s.bodies << ' ' << s.closest / dx << ' ' << s.v_left / c0 << ' '
                      << s.v_right / c0 << '\n';
    }
    file.commit();
}

// One sample at t: the bodies, the closest pair and each ring's centre-of-mass velocity (ids < n_left: left).
RingsSample rings_sample(double t, const Particles<2>& q, double bond, const Box<2>& box, std::size_t n_left) {
    const Bodies bodies = find_bodies<2>(q.x, bond, box);
    double momentum[2] = {0.0, 0.0}, mass[2] = {0.0, 0.0};
    for (std::size_t i = 0; i < q.size(); ++i) {
        const int ring = static_cast<std::size_t>(q.id[i]) < n_left ? 0 : 1;
        momentum[ring] += q.m[i] * q.v[i][0];
        mass[ring] += q.m[i];
    }
    return {t, bodies.count, bodies.closest, momentum[0] / mass[0], momentum[1] / mass[1]};
}

int rings(const Parameters& par) {
    const double dx = par.real("dx"), r_in = par.real("r_in"), r_out = par.real("r_out");
    const double offset = par.real("offset"), offset_y = par.real("offset_y");
    const double E = par.real("E"), nu = par.real("nu"), rho0 = par.real("rho0");
    check_rings(par);
    const double K = E / (3.0 * (1.0 - 2.0 * nu)), G = E / (2.0 * (1.0 + nu));
    const Murnaghan eos(rho0, K);
    const double c0 = std::sqrt(K / rho0), speed = par.real("speed") * c0;

    const Ring left = ring_particles(Vec<2>(-offset, 0.5 * offset_y), r_in, r_out, dx, rho0);
    const Ring right = ring_particles(Vec<2>(offset, -0.5 * offset_y), r_in, r_out, dx, rho0);
    const std::size_t n_left = left.x.size();
    Particles<2> p = two_rings(left, right, speed, rho0);
    Box<2> box;  // open

    // --- 3. run, sampling bodies and ring velocities ---------------------------------
    RunOptions opt = read_run_options(par, problem_name);
    opt.strength = {G, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    read_artificial_stress(par, dx)};
    const double bond = par.real("bond") * dx;
    std::vector<RingsSample> samples;
    double next_sample = 0.0;
    const auto sample = [&](double t, const Particles<2>& q) {
        if (t < next_sample) return;
        next_sample = t + opt.t_end / 200.0;
        samples.push_back(rings_sample(t, q, bond, box, n_left));
    };
    sample(0.0, p);
    const RunStats stats = run(p, box, eos, opt, par, StepObserver<2>(sample));
    next_sample = 0.0;
    sample(opt.t_end, p);

    // --- 4. compare with what must hold ----------------------------------------------
    write_samples(opt.out + "/rings.dat", samples, par.real("bond"), dx, c0);
    int bodies_max = 0;
    double closest_min = std::numeric_limits<double>::infinity();
    for (const RingsSample& s : samples) {
        bodies_max = std::max(bodies_max, s.bodies);
        closest_min = std::min(closest_min, s.closest);
    }
    const RingsSample& end = samples.back();
    const double restitution = (end.v_right - end.v_left) / (2.0 * speed);  // v_rel(0) = -2 speed
    const bool whole = end.bodies == 2 && bodies_max <= 2 && end.v_left < 0.0 && end.v_right > 0.0;

    // scales at t = 0: sum m |v| and sum m |x| |v| (every particle at the speed, its ring
    // centre at distance hypot(offset, offset_y/2) from the origin)
    const double momentum_scale = stats.initial.mass * speed;
    const double angular_scale = momentum_scale * std::hypot(offset, 0.5 * offset_y);
    const Conserved &c0_state = stats.initial, &c1 = stats.final;
    print_result(opt, stats,
                 {{"whole", whole ? 1.0 : 0.0}, {"bodies_end", double(end.bodies)},
                  {"bodies_max", double(bodies_max)}, {"closest_min_dx", closest_min / dx},
                  {"restitution", restitution},
                  {"energy_drift", (c1.total() - c0_state.total()) / c0_state.total()},
                  {"momentum_drift", (c1.momentum - c0_state.momentum).norm() / momentum_scale},
                  {"angular_drift", (c1.angular - c0_state.angular).norm() / angular_scale}},
                 {{"dim", "2"}, {"kernel", opt.kernel}, {"gradient", par.text("gradient")}});
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main(problem_name, [&] {
        Parameters par = rings_parameters();
        if (!par.parse(argc, argv)) return;
        rings(par);
    });
}
