// fragments.hpp -- the pieces of a broken body: friends-of-friends groups, their masses,
// centres and velocities, and the cumulative mass distribution (Benz & Asphaug 1994;
// Jutzi 2015 fig. 2).
//
// Friends-of-friends: two particles are friends if they lie closer than the bond length b
// (a parameter, about 1.5 initial spacings); a fragment is a connected group of friends
// (the union-find of diagnostics.hpp find_bodies). Over the particles whose damage is
// below D_max (1 by default: not fully damaged), a crack separates two pieces even where
// they still touch; with D_max > 1 every particle counts and pieces separate by distance
// only (the variant used once the debris has flown apart).
// Per fragment: mass m, centre of mass, velocity of the centre of mass, particle count.
// Distribution: N(>= m), the number of fragments of mass m or more, against m / M_target;
// the largest fragment m_l / M_t; FragmentHistory: m_l / M_t and the count during a run.
#pragma once

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "run/diagnostics.hpp"
#include "core/io.hpp"

namespace shatter {

template <int D>
struct Fragment {
    double mass = 0.0;
    Vec<D> centre = Vec<D>::Zero(), velocity = Vec<D>::Zero();
    int particles = 0;
};

// The fragments of a scene's particles, largest first. Particles with D >= damage_max are
// left out (they are rubble, in no fragment); damage_max > 1 keeps every particle.
template <int D>
std::vector<Fragment<D>> find_fragments(const Particles<D>& p, double bond, const Box<D>& box,
                                                 double damage_max = 1.0) {
    std::vector<int> members;
    std::vector<Vec<D>> x;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.damage.empty() && !(p.damage[i] < damage_max)) continue;
        members.push_back(static_cast<int>(i));
        x.push_back(p.x[i]);
    }
    std::vector<Fragment<D>> pieces;
    if (members.empty()) return pieces;
    const Bodies groups = find_bodies<D>(x, bond, box);
    pieces.resize(groups.count);
    for (std::size_t k = 0; k < members.size(); ++k) {
        const int i = members[k];
        Fragment<D>& f = pieces[groups.label[k]];
        f.mass += p.m[i];
        f.centre += p.m[i] * p.x[i];
        f.velocity += p.m[i] * p.v[i];
        ++f.particles;
    }
    for (Fragment<D>& f : pieces) {
        f.centre /= f.mass;
        f.velocity /= f.mass;
    }
    std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.mass > b.mass; });
    return pieces;
}

// The largest fragment's share of the target mass, m_l / M_t (0 without fragments).
template <int D>
double largest_fragment_fraction(const std::vector<Fragment<D>>& pieces, double target_mass) {
    return pieces.empty() ? 0.0 : pieces.front().mass / target_mass;
}

// The antipodal fragment of an impact along `direction` (a unit vector): of the fragments of
// at least `min_particles` particles (resolved pieces, not a crumb), the one whose centre lies
// farthest along the impact direction, i.e. at the antipode, the piece whose speed the
// laboratory films (Okamoto & Arakawa 2009); nullptr if there is none.
template <int D>
const Fragment<D>* antipodal_fragment(const std::vector<Fragment<D>>& pieces, const Vec<D>& direction,
                                      int min_particles) {
    const Fragment<D>* far = nullptr;
    for (const Fragment<D>& f : pieces) {
        if (f.particles < min_particles) continue;
        if (!far || f.centre.dot(direction) > far->centre.dot(direction)) far = &f;
    }
    return far;
}

// The fragment table, one row per fragment, largest first: rank N(>= m) (the cumulative
// distribution), m / M_t, m, particles, centre, velocity. Written whole (AtomicFile).
template <int D>
void write_fragment_table(const std::string& path, const std::vector<Fragment<D>>& pieces, double target_mass,
                          const std::string& title) {
    std::vector<std::string> columns = {"N(>=m) [1]", "m/M_t [1]", "m [kg]", "particles"};
    const char* axis[] = {"x", "y", "z"};
    for (int d = 0; d < D; ++d) columns.push_back(std::string(axis[d]) + "_cm [m]");
    for (int d = 0; d < D; ++d) columns.push_back(std::string("v") + axis[d] + "_cm [m/s]");
    AtomicFile file(path);
    file.stream() << "# " << title << "\n# target mass M_t = " << target_mass << " kg, " << pieces.size()
                  << " fragments\n" << column_legend(columns);
    file.stream().precision(8);
    for (std::size_t k = 0; k < pieces.size(); ++k) {
        const Fragment<D>& f = pieces[k];
        file.stream() << k + 1 << ' ' << f.mass / target_mass << ' ' << f.mass << ' ' << f.particles;
        for (int d = 0; d < D; ++d) file.stream() << ' ' << f.centre[d];
        for (int d = 0; d < D; ++d) file.stream() << ' ' << f.velocity[d];
        file.stream() << '\n';
    }
    file.commit();
}

// The largest fragment and the fragment count at every dt_out of a run: a step observer
// (run_loop.hpp StepObserver) that prints each entry, and the table largest.dat.
template <int D>
class FragmentHistory {
public:
    struct Entry {
        double t, largest, fragments;
    };
    FragmentHistory(std::string problem, double dt_out, double bond, double target_mass)
        : problem_(std::move(problem)), dt_out_(dt_out), next_(dt_out), bond_(bond), target_mass_(target_mass) {}

    void observe(double t, const Particles<D>& q) {
        if (t < next_ * (1.0 - 1e-9)) return;
        next_ += dt_out_;
        const auto pieces = find_fragments(q, bond_, Box<D>());
        entries_.push_back({t, largest_fragment_fraction(pieces, target_mass_), static_cast<double>(pieces.size())});
        std::printf("%s: t = %.3g us: largest fragment %.4f M_t, %zu fragments\n", problem_.c_str(), t * 1e6,
                    entries_.back().largest, pieces.size());
    }
    const std::vector<Entry>& entries() const { return entries_; }
    // m_l / M_t at half the run (its convergence with the end time), if there are two entries
    bool has_half_time() const { return entries_.size() >= 2; }
    double largest_at_half_time() const { return entries_[entries_.size() / 2 - 1].largest; }

    void write(const std::string& path) const {
        std::string rows = "# " + problem_ + ": the largest fragment against time\n" +
                           column_legend({"t [s]", "m_l/M_t", "fragments"});
        for (const Entry& e : entries_) rows += show(e.t) + " " + show(e.largest) + " " + show(e.fragments) + "\n";
        write_file_atomically(path, rows);
    }

private:
    std::string problem_;
    double dt_out_, next_, bond_, target_mass_;
    std::vector<Entry> entries_;
};

}  // namespace shatter
