// nakamura.cpp -- a basalt sphere broken by an oblique impact: the laboratory shot of Nakamura
// & Fujiwara (1991), the classic validation of brittle fracture in SPH (Benz & Asphaug 1994;
// Schaefer et al. 2016 sec. 4.4). Damage grows from Weibull flaws (src/damage.hpp); the
// pieces are counted by friends-of-friends (src/fragments.hpp).
//
// What it shows: a body in the strength regime breaking into fragments: a crushed zone at
// the impact point, cracks running through the sphere behind the tensile waves that
// reflect from its free surface, and the mass distribution of the pieces.
// Run:      make nakamura                    (dx = R/10: ~4,200 particles; plot plots/nakamura.png)
//           make nakamura ARGS='resolution=20'   (~33,000 particles, make bench)
// Set-up:   (tests/reference/07_nakamura_fujiwara_basalt.dat, read in miluphcuda's
//           test_cases/nakamura) a basalt sphere of radius R = 3 cm at rest, basalt_BA99
//           (Tillotson), G = 22.7 GPa, Y = 3.5 GPa (von Mises stress: Y/sqrt(3) on sqrt(J2)),
//           u_melt = 3.4 MJ/kg, Weibull k = 5e34 m^-3, m = 8.5 (Benz & Asphaug 1994's fit to
//           this experiment); hit at v = 3.2 km/s, 30 degrees from the normal (impact
//           parameter b = R sin 30 deg), by a projectile of 0.2 g.
//           NB: the experiment's projectile is nylon; this code has one material a scene,
//           so the projectile here is basalt of the same mass and speed (same momentum and
//           energy, radius 2.6 mm instead of 3.4 mm, a stiffer impactor). Lecture note 07
//           sec. 7.6 says what that changes.
//           Both bodies are lattice balls: the target of spacing dx = R / resolution, the
//           projectile of spacing min(dx, r_p/2), its particles carrying 0.2 g between them;
//           each body has its own flaws (seeded).
// Measured: fragments (friends-of-friends, bond 1.5 dx, over the particles with D < 1) at every
//           snapshot: the largest fragment m_l / M_t and the number of fragments; at t_end the
//           fragment table and N(>= m) against m / M_t, the damaged mass fraction, and the
//           largest body of all particles linked by distance alone (largest_fraction_all: at
//           50 us the pieces have not flown apart yet, so it is still about the whole target).
// Reference: no outcome numbers are published in a source we could read (the reference
//           file says so): the result is reported, with its change with resolution (make bench),
//           not compared.
// Refused:  resolution outside 6-60 particles per radius.
// Output:   output/nakamura/{params.txt, snap_*.dat, conserved.dat, fragments.dat,
//           largest.dat}, `result: ... largest_fraction= fragments= damaged_fraction= ...`.
//           fracture=off runs the same scene without damage (its cost, make bench).
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "eos.hpp"
#include "fragments.hpp"
#include "setup.hpp"
#include "simulation.hpp"

using namespace shatter;

// --- 1. parameters --------------------------------------------------------------
Parameters nakamura_parameters() {
    Parameters par("nakamura");
    par.add_int("resolution", 10, "-", "particles per target radius (dx = R / resolution)", between(6, 60));
    par.add_real("R", 0.03, "m", "target radius", between(1e-3, 10.0));
    par.add_real("m_projectile", 2e-4, "kg", "projectile mass", between(1e-7, 1.0));
    par.add_real("v_impact", 3200.0, "m/s", "impact speed", between(100.0, 10000.0));
    par.add_real("angle", 30.0, "deg", "impact angle from the normal", between(0.0, 80.0));
    par.add_choice("material", "basalt_BA99", tillotson_material_names(), "Tillotson material of both bodies");
    par.add_real("G", 2.27e10, "Pa", "shear modulus", between(1e6, 1e12));
    par.add_real("Y", 3.5e9, "Pa", "von Mises yield stress sqrt(3 J2) as published", between(0.0, 1e11));
    par.add_real("u_melt", 3.4e6, "J/kg", "melt energy", between(1e3, 1e9));
    add_damage_parameters(par, 5e34, 8.5);
    par.add_real("bond", 1.5, "dx", "friends-of-friends bond length of the fragments", between(1.0, 3.0));
    par.add_choice("fracture", "on", {"on", "off"},
                   "tensile damage on, or off (the same scene without it: what damage costs, make bench)");
    add_run_parameters(par, {.t_end = 5e-5, .dt_out = 5e-6, .out = "output/nakamura", .gradient = "corrected"});
    return par;
}

// --- 2. scene: 3-D solid with strength and damage, Tillotson (fracture=off: no damage) ---
struct IntactScene : Scene<3, Tillotson> {
    static constexpr bool strength = true;
};
struct NakamuraScene : IntactScene {
    static constexpr bool damage = true;
};

// The fragments of the target and projectile at one time: m_l / M_t and their count.
struct Breakup {
    double t, largest, fragments;
};

template <class S>
int nakamura(const Parameters& par) {
    const Tillotson eos(tillotson_material(par.text("material")));
    const double R = par.real("R"), rho0 = eos.material().rho0, dx = R / static_cast<double>(par.integer("resolution"));
    const double m_p = par.real("m_projectile"), r_p = std::cbrt(3.0 * m_p / (4.0 * std::numbers::pi * rho0));
    const double angle = par.real("angle") * std::numbers::pi / 180.0, v = par.real("v_impact");
    check_particle_count<S>(4.0 / 3.0 * std::numbers::pi * std::pow(R / dx + 1.0, 3) + 100.0, par.real("h_factor"),
                            "resolution = " + show(par.integer("resolution")));
    RunOptions opt = read_run_options(par, "nakamura");
    opt.strength = {par.real("G"), par.real("Y") / std::sqrt(3.0), par.real("u_melt"), {}};
    opt.damage = read_damage_parameters(par);

    // target at the origin; the projectile moves along +x, its path b = R sin(angle) above
    // the target's centre, starting one spacing short of contact
    std::vector<Vec<3>> x = lattice_ball<3>(R, dx);
    const std::size_t n_target = x.size();
    const double b = R * std::sin(angle), reach = R + r_p + dx;
    const Vec<3> start(-std::sqrt(reach * reach - b * b), b, 0.0);
    // the projectile on a lattice of its own, at least two spacings to its radius
    const double dx_p = std::min(dx, 0.5 * r_p);
    std::vector<Vec<3>> projectile = lattice_ball<3>(r_p, dx_p, 0.0, start);
    x.insert(x.end(), projectile.begin(), projectile.end());
    auto p = uniform_particles<S>(x, dx, rho0, 0.0);
    std::vector<int> body(p.size(), 0);
    for (std::size_t i = n_target; i < p.size(); ++i) {  // 0.2 g between them, at rho0
        p.m[i] = m_p / static_cast<double>(projectile.size());
        p.v[i] = Vec<3>(v, 0.0, 0.0);
        body[i] = 1;
    }
    const double M_t = rho0 * std::pow(dx, 3) * static_cast<double>(n_target);
    std::printf("nakamura: target %zu particles (%.4g kg), projectile %zu particles (%.3g kg, r = %.3g mm), "
                "dx = %.3g mm\n", n_target, M_t, projectile.size(), m_p, r_p * 1e3, dx * 1e3);
    if constexpr (S::damage) {
        assign_weibull_flaws(p, body, opt.damage, static_cast<unsigned long>(par.integer("flaw_seed")), "nakamura");
    }

    // --- 3. run, with the fragments at every snapshot time ----------------------------------
    const double bond = par.real("bond") * dx;
    std::vector<Breakup> history;
    double next = opt.dt_out;
    const auto observe = [&](double t, const Particles<S>& q) {
        if (t < next * (1.0 - 1e-9)) return;
        next += opt.dt_out;
        const auto pieces = find_fragments(q, bond, Box<3>());
        history.push_back({t, largest_fragment_fraction(pieces, M_t), static_cast<double>(pieces.size())});
        std::printf("nakamura: t = %.3g us: largest fragment %.4f M_t, %zu fragments\n", t * 1e6,
                    history.back().largest, pieces.size());
    };
    const RunStats stats = run(p, Box<3>(), eos, opt, par, StepObserver<S>(observe));

    // --- 4. the fragments at t_end -----------------------------------------------------------
    const auto pieces = find_fragments(p, bond, Box<3>());
    write_fragment_table(opt.out + "/fragments.dat", pieces, M_t,
                         "nakamura fragments at t = " + show(opt.t_end) + " s (bond " + show(par.real("bond")) +
                             " dx, particles with D < 1)");
    std::string rows = "# nakamura: the largest fragment against time\n" +
                       column_legend({"t [s]", "m_l/M_t", "fragments"});
    for (const Breakup& h : history) rows += show(h.t) + " " + show(h.largest) + " " + show(h.fragments) + "\n";
    write_file_atomically(opt.out + "/largest.dat", rows);
    double damaged = 0.0;
    if constexpr (S::damage) {
        for (std::size_t i = 0; i < n_target; ++i) damaged += p.damage[i] >= 1.0 ? p.m[i] : 0.0;
    }
    const auto bodies = find_fragments(p, bond, Box<3>(), 2.0);  // every particle, by distance only
    std::vector<std::pair<std::string, double>> results = {
        {"largest_fraction", largest_fragment_fraction(pieces, M_t)},
        {"largest_fraction_all", largest_fragment_fraction(bodies, M_t)},
        {"fragments", static_cast<double>(pieces.size())}, {"damaged_fraction", damaged / M_t},
        {"energy_drift", (stats.final.total() - stats.initial.total()) / stats.initial.kinetic},
        {"momentum_drift", (stats.final.momentum - stats.initial.momentum).norm() / stats.initial.momentum.norm()}};
    // its convergence with the end time: the largest fragment at half of t_end
    if (history.size() >= 2) results.push_back({"largest_fraction_half_time", history[history.size() / 2 - 1].largest});
    print_result(opt, stats, results,
                 {{"resolution", std::to_string(par.integer("resolution"))}, {"fracture", par.text("fracture")}});
    return 0;
}

int main(int argc, char** argv) {
    return guarded_main("nakamura", [&] {
        Parameters par = nakamura_parameters();
        if (!par.parse(argc, argv)) return;
        if (par.text("fracture") == "on") nakamura<NakamuraScene>(par);
        else nakamura<IntactScene>(par);
    });
}
