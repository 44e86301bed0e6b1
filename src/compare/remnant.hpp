// remnant.hpp -- the largest remnant of a disruption: the mass that its own gravity holds
// together after the impact, found by the iterative energy balance of Benz & Asphaug
// (1999, Icarus 142, sec. 3; used by Jutzi 2015 sec. 3).
//
// Shortly after the impact the debris is still flying apart and has not re-accumulated; a
// friends-of-friends fragment (fragments.hpp) then underestimates what will end up as one
// body, and following the whole re-accumulation (hours) costs far more than the SPH run.
// Instead, a particle j is counted in the remnant if it is bound to it:
//   e_j = |v_j - V|^2 / 2 + phi_R(x_j) < 0                                           (R1)
//   with V the velocity of the remnant's centre of mass and phi_R the gravitational
//   potential of the remnant's particles alone (softened as in the run: gravity.hpp),
// and the remnant is the set of the bound particles. Since the set fixes V and phi_R, the
// two are found by iteration (R2): start from a seed set (the largest friends-of-friends
// fragment of all particles, or the particle at the potential minimum), compute V and
// phi_R of the set, take the bound particles as the next set, and repeat until the mass
// changes by less than `tolerance` (1e-4) relative. A particle leaves the set again if it
// is no longer bound (the seed can hold unbound particles), except the seed's most bound
// particle (seed_anchor), which the remnant keeps: it is never empty.
// The iteration is accurate where the remnant is a sizeable part of the mass
// (M_lr/M_tot >~ 0.1-0.2, Jutzi 2010): the bound set of a small remnant depends on the seed,
// and from a small seed in a hot remnant (particles moving faster than the seed's escape
// speed) it does not grow at all (lecture note 09 sec. 9.3): the problems seed it with the
// largest friends-of-friends body.
// Impact energies (Jutzi 2015 sec. 1; Leinhardt & Stewart 2012, "LS12"):
//   Q    = m_p v^2 / (2 M_t)                      specific impact energy              (R3)
//   Q_R  = mu v^2 / (2 M_tot),  mu = m_p M_t / M_tot,  M_tot = m_p + M_t               (R4)
//   R_C1 = (3 M_tot / (4 pi rho_1))^(1/3),  rho_1 = 1000 kg/m^3                        (R5)
// Q*_D (Q*_RD) is the Q (Q_R) at which M_lr = M_t / 2 (M_tot / 2); LS12's universal law
//   M_lr / M_tot = 1 - Q_R / (2 Q*_RD)                                                 (R6)
// holds for 0.1 <~ M_lr/M_tot <~ 0.9.
// Parameters: gravity options (G [m^3 kg^-1 s^-2], softening, theta) of the run; particle
// positions [m], velocities [m/s], masses [kg], smoothing lengths [m].
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "run/diagnostics.hpp"
#include "physics/gravity.hpp"
#include "core/io.hpp"
#include "core/vectors.hpp"

namespace shatter {

template <int D>
struct Remnant {
    double mass = 0.0;                  // M_lr [kg]
    Vec<D> centre = Vec<D>::Zero();     // centre of mass [m]
    Vec<D> velocity = Vec<D>::Zero();   // V of (R1) [m/s]
    std::vector<char> member;           // 1: particle j belongs to the remnant
    long particles = 0;
    int iterations = 0;
    bool converged = false;
};

// (R3)-(R5).
inline double specific_impact_energy(double m_p, double M_t, double v) { return 0.5 * m_p * v * v / M_t; }
inline double reduced_impact_energy(double m_p, double M_t, double v) {
    const double M_tot = m_p + M_t, mu = m_p * M_t / M_tot;
    return 0.5 * mu * v * v / M_tot;
}
inline double combined_radius(double M_tot) { return std::cbrt(3.0 * M_tot / (4.0 * std::numbers::pi * 1000.0)); }
// (R6) solved for Q*_RD from one outcome.
inline double universal_law_threshold(double Q_R, double largest_fraction) {
    return Q_R / (2.0 * (1.0 - largest_fraction));
}

// (R1): the specific energy of a particle with velocity v in the remnant's frame and potential.
template <int D>
double specific_binding_energy(const Vec<D>& v, const Vec<D>& V, double phi) {
    return 0.5 * (v - V).squaredNorm() + phi;
}

// The mass, centre of mass and its velocity of the particles marked in `member`.
template <int D>
void remnant_moments(const std::vector<Vec<D>>& x, const std::vector<Vec<D>>& v, const std::vector<double>& m,
                     Remnant<D>& r) {
    r.mass = 0.0, r.particles = 0;
    r.centre.setZero(), r.velocity.setZero();
    for (std::size_t j = 0; j < x.size(); ++j) {
        if (!r.member[j]) continue;
        r.mass += m[j];
        r.centre += m[j] * x[j];
        r.velocity += m[j] * v[j];
        ++r.particles;
    }
    if (r.mass > 0.0) r.centre /= r.mass, r.velocity /= r.mass;
}

// The particle of the seed set at the deepest potential of the set: the remnant is built
// around it and keeps it (Benz & Asphaug 1999 sec. 3 start from one particle and add the
// bound ones). Without it a one-particle seed would drop itself at once: its phi_R excludes
// its own mass, so its e = |v - V|^2 / 2 = 0 fails (R1)'s strict test.
inline std::size_t seed_anchor(const std::vector<char>& member, const std::vector<double>& phi) {
    std::size_t anchor = member.size();
    for (std::size_t j = 0; j < member.size(); ++j) {
        if (member[j] && (anchor == member.size() || phi[j] < phi[anchor])) anchor = j;
    }
    return anchor;
}

// (R2): the bound set, iterated from `seed` (1 for each particle of the starting set).
template <int D>
Remnant<D> largest_remnant(const std::vector<Vec<D>>& x, const std::vector<Vec<D>>& v, const std::vector<double>& m,
                           const std::vector<double>& h, const GravityOptions& o, std::vector<char> seed,
                           double tolerance = 1e-4, int max_iterations = 200) {
    Remnant<D> r;
    r.member = std::move(seed);
    remnant_moments(x, v, m, r);
    std::vector<double> remnant_mass(x.size()), phi;
    std::vector<Vec<D>> a;
    GravityTree<D> tree;
    std::size_t anchor = x.size();  // the seed's most bound particle: it stays in the set
    while (r.mass > 0.0 && r.iterations < max_iterations) {
        ++r.iterations;
        for (std::size_t j = 0; j < x.size(); ++j) remnant_mass[j] = r.member[j] ? m[j] : 0.0;
        tree_gravity<D>(x, remnant_mass, h, o, a, phi, tree);  // phi_R at every particle
        if (anchor == x.size()) anchor = seed_anchor(r.member, phi);
        for (std::size_t j = 0; j < x.size(); ++j) r.member[j] = specific_binding_energy(v[j], r.velocity, phi[j]) < 0.0;
        r.member[anchor] = 1;
        const double previous = r.mass;
        remnant_moments(x, v, m, r);
        if (std::abs(r.mass - previous) <= tolerance * previous) {
            r.converged = true;
            break;
        }
    }
    if (r.mass == 0.0) r.converged = true;  // nothing is bound: no remnant
    return r;
}

// Seed: the particle at the deepest potential (phi as the run computed it), alone.
inline std::vector<char> potential_minimum_seed(const std::vector<double>& phi) {
    std::vector<char> seed(phi.size(), 0);
    if (!phi.empty()) seed[static_cast<std::size_t>(std::min_element(phi.begin(), phi.end()) - phi.begin())] = 1;
    return seed;
}

// Seed: the largest friends-of-friends body of all particles (bond length b [m]; the most
// massive one; diagnostics.hpp find_bodies), the start Benz & Asphaug 1999 take.
template <int D>
std::vector<char> largest_body_seed(const std::vector<Vec<D>>& x, const std::vector<double>& m, double bond) {
    const Bodies bodies = find_bodies<D>(x, bond, Box<D>());
    std::vector<double> mass(static_cast<std::size_t>(bodies.count), 0.0);
    for (std::size_t j = 0; j < x.size(); ++j) mass[static_cast<std::size_t>(bodies.label[j])] += m[j];
    const int largest = static_cast<int>(std::max_element(mass.begin(), mass.end()) - mass.begin());
    std::vector<char> seed(x.size(), 0);
    for (std::size_t j = 0; j < x.size(); ++j) seed[j] = bodies.label[j] == largest;
    return seed;
}

// The largest remnant at every dt_out of a run, seeded by the largest friends-of-friends
// body (bond length `bond`): a step observer (run_loop.hpp StepObserver) that prints each
// entry, and the table remnant.dat. With check_bond > 0 each entry also holds the remnant
// from a second seed, the largest body at that bond: where the two differ, the remnant still
// depends on its seed (sec. 9.3 of lecture note 09).
template <int D>
class RemnantHistory {
public:
    struct Entry {
        double t, largest, body, iterations;  // M_lr/M_tot, the seed body's share, (R2) iterations
        bool converged;
        double largest_check = 0.0;  // M_lr/M_tot from the second seed (check_bond)
    };
    RemnantHistory(std::string problem, double dt_out, double bond, double total_mass, GravityOptions gravity,
                   double check_bond = 0.0)
        : problem_(std::move(problem)), dt_out_(dt_out), next_(dt_out), bond_(bond), check_bond_(check_bond),
          total_mass_(total_mass), gravity_(gravity) {}

    template <class Particles>
    void observe(double t, const Particles& q) {
        if (t < next_ * (1.0 - 1e-9)) return;
        next_ += dt_out_;
        const Remnant<D> r = measure(q);
        double body = 0.0;
        for (std::size_t j = 0; j < q.size(); ++j) body += seed_[j] ? q.m[j] : 0.0;
        entries_.push_back({t, r.mass / total_mass_, body / total_mass_, static_cast<double>(r.iterations),
                            r.converged});
        if (check_bond_ > 0.0) entries_.back().largest_check = measure_check(q).mass / total_mass_;
        std::printf("%s: t = %.4g s: largest remnant M_lr/M_tot = %.4f (%ld particles, %d iterations%s); largest "
                    "body %.4f", problem_.c_str(), t, entries_.back().largest, r.particles, r.iterations,
                    r.converged ? "" : ", NOT converged", entries_.back().body);
        if (check_bond_ > 0.0) std::printf("; from the second seed %.4f", entries_.back().largest_check);
        std::printf("\n");
    }
    template <class Particles>
    Remnant<D> measure(const Particles& q) {
        seed_ = largest_body_seed<D>(q.x, q.m, bond_);
        return largest_remnant<D>(q.x, q.v, q.m, q.h, gravity_, seed_);
    }
    // the remnant from the second seed (the largest body at check_bond)
    template <class Particles>
    Remnant<D> measure_check(const Particles& q) const {
        return largest_remnant<D>(q.x, q.v, q.m, q.h, gravity_, largest_body_seed<D>(q.x, q.m, check_bond_));
    }
    double check_bond() const { return check_bond_; }
    const std::vector<Entry>& entries() const { return entries_; }
    double bond() const { return bond_; }

    void write(const std::string& path) const {
        std::string rows = "# " + problem_ + ": the largest remnant (remnant.hpp R1-R2) against time\n" +
                           column_legend({"t [s]", "M_lr/M_tot", "largest_body/M_tot", "iterations", "converged",
                                          "M_lr/M_tot from the second seed (0: none)"});
        for (const Entry& e : entries_) {
            rows += show(e.t) + " " + show(e.largest) + " " + show(e.body) + " " + show(e.iterations) + " " +
                    (e.converged ? "1" : "0") + " " + show(e.largest_check) + "\n";
        }
        write_file_atomically(path, rows);
    }

private:
    std::string problem_;
    double dt_out_, next_, bond_, check_bond_, total_mass_;
    GravityOptions gravity_;
    std::vector<char> seed_;
    std::vector<Entry> entries_;
};

}  // namespace shatter
