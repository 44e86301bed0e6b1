// block_steps.hpp -- individual (block) time steps with their limiter (timestep=individual).
//
// Block (hierarchical) time steps (Makino 1991; Springel 2005 sec. 5): a block is the time
// T from one synchronisation point to the next, and particle i takes steps of T / 2^L_i,
// its level L_i the smallest with T / 2^L_i <= dt_i, its own step from the criteria of timestep.hpp.
// A block starts where every particle is synchronised (t = 0, a snapshot, the end of the
// last block); its length is the smallest dt_i times the largest power of two 2^K that
// fits under the largest dt_i (K <= BlockOptions::levels), cut to end at the next
// snapshot. The particle with the smallest step then steps by exactly that step, and a
// uniform state (every dt_i equal) is one level: the global step, bit for bit.
// Time inside a block is counted in ticks, 2^52 to the block (exact in a double).
// Each particle's step is the kick-drift-kick of the global scheme, on its own step dt_i:
//   begin   q_half = q + dt_i/2 dq/dt                          (its own rates, held)
//   substep every particle: x += (t' - t) v_half, and the predicted state
//           q*(t') = q_half + (t' - t_mid,i) dq/dt,  t_mid,i the middle of its step,
//           so that its active neighbours see current positions, velocities, rho, u, S ...
//   end     the particles whose step ends at t' (the active ones) get rates at the
//           predicted state of all, q = q_half + dt_i/2 dq/dt(t'), and start a new step.
// At a step's end a particle takes the level of its new dt_i at once if that is smaller,
// and goes up (a larger step) by one level only, and only where t' is a multiple of the
// larger step (where that level's steps begin).
// Time-step limiter (Saitoh & Makino 2009; Durier & Dalla Vecchia 2012), on by default:
//   (1) no particle's step exceeds 4 times the smallest of its neighbours':
//       L_i >= max_j L_j - 2, to a fixed point among those choosing a level together;
//   (2) an active particle that takes a level L wakes every neighbour j with L_j < L - 2:
//       j's step is cut to end at the next step boundary of level L - 2, and its half kick
//       and its drift so far are corrected to the shorter step (the kick it took,
//       dt_old/2 dq/dt, becomes dt_new/2 dq/dt). Without (2) a cold particle with a long
//       step sits through a shock that arrives mid-step and its energy is not conserved:
//       lecture note 03, sec. 3.5 and the validation report (docs/validation.md) have the measured difference.
// Conservation: on a substep an active particle feels its inactive neighbours' force, and
// they feel its reaction only at the end of their own steps, at another state: momentum
// and energy are no longer conserved pair by pair, only to the accuracy of the scheme
// (measured: docs/validation.md). Mass is (m is constant) and so is the identity of the global
// step where every particle is on one level.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "time/leapfrog.hpp"
#include "core/neighbours.hpp"
#include "core/particles.hpp"
#include "time/timestep.hpp"

namespace shatter {

struct BlockOptions {
    bool limiter = true;  // (1) and (2) above
    int levels = 20;      // at most 2^levels between a block and its smallest step at its start
};

// The limiter's factor 4 between neighbours' steps, in levels (Saitoh & Makino 2009).
inline constexpr int limiter_levels = 2;

// The smallest level L >= 0 with T / 2^L <= dt, or BlockSteps::max_level + 1 if none is.
inline int step_level(double dt, double T, int max_level) {
    if (!(dt > 0.0) || !(std::ldexp(T, -max_level) <= dt)) return max_level + 1;
    int L = dt >= T ? 0 : std::max(0, static_cast<int>(std::ceil(std::log2(T / dt))));
    while (L <= max_level && std::ldexp(T, -L) > dt) ++L;
    while (L > 0 && std::ldexp(T, -(L - 1)) <= dt) --L;
    return std::min(L, max_level + 1);
}

template <int D>
class BlockSteps {
public:
    static constexpr int max_level = 52;
    using Tick = long long;
    static constexpr Tick block_ticks = Tick{1} << max_level;

    BlockSteps(const Leapfrog<D>& finish, BlockOptions options) : finish_(finish), options_(options) {}

    // Stage: the block's length from every particle's own step (`cut` shortens it to end at
    // a snapshot), and each particle's level in it, the limiter (1) applied across `pairs`.
    template <class Cut>
    double plan_block(const std::vector<TimeStep>& dt, Cut&& cut, const PairList& pairs) {
        double smallest = std::numeric_limits<double>::infinity(), largest = 0.0;
        for (const TimeStep& s : dt) smallest = std::min(smallest, s.dt), largest = std::max(largest, s.dt);
        int K = 0;
        while (K < options_.levels && std::ldexp(smallest, K + 1) <= largest) ++K;
        T_ = cut(std::ldexp(smallest, K));
        tick_ = std::ldexp(T_, -max_level);
        now_ = 0;
        level_.resize(dt.size());
        for (std::size_t i = 0; i < dt.size(); ++i) level_[i] = step_level(dt[i].dt, T_, max_level);
        if (options_.limiter) limit_to_neighbours(pairs, [](std::size_t) { return true; });
        return T_;
    }

    // The levels follow the particles when the driver reorders them (between blocks).
    void reorder(const std::vector<int>& order);

    // Stage: every particle begins its first step of the block (the first half kick).
    void start_block(Particles<D>& p);

    // The end of the next step to end.
    Tick next_end() const { return *std::min_element(end_.begin(), end_.end()); }

    // Stage: every particle drifts to `to` and its evolved fields are predicted there;
    // those whose step ends at `to` are the active ones.
    void drift_predict(Particles<D>& p, Tick to, const Box<D>& box);

    // Stage, after the rates of the active particles: the inactive ones get the rates of
    // their step's start back, the active ones the kick to the end of their step.
    void end_kick(Particles<D>& p);

    // Stage: the active particles' next steps. Their own dt (`dt`, for the active ones), at
    // once to a smaller level, one level up where the time allows it; the limiter (1) and
    // the wake-ups (2) across `pairs` (every pair of an active particle); the half kick.
    // Returns the slot of a particle whose step fell below T / 2^52, or -1.
    long start_active_steps(Particles<D>& p, const std::vector<TimeStep>& dt, const PairList& pairs,
                            const Box<D>& box);

    bool block_ended() const { return now_ == block_ticks; }
    double elapsed() const { return static_cast<double>(now_) * tick_; }  // since the block began [s]
    double block_length() const { return T_; }
    const std::vector<char>& active() const { return active_; }
    std::size_t active_count() const { return active_count_; }
    int level(std::size_t i) const { return level_[i]; }

private:
    // The members declared inline are defined in block_steps.cpp, where the compiler inlines
    // them into the public ones, as it does members defined in a class.

    static Tick step_ticks(int level) { return Tick{1} << (max_level - level); }
    double step_seconds(std::size_t i) const { return static_cast<double>(end_[i] - begin_[i]) * tick_; }

    // (1): L_i >= L_j - limiter_levels for every pair, raising only the particles
    // `may_change(i)`, to a fixed point.
    template <class MayChange>
    void limit_to_neighbours(const PairList& pairs, MayChange&& may_change) {
        for (bool changed = true; changed;) {
            changed = false;
            for (const Pair& pr : pairs) {
                const int a = level_[pr.i], b = level_[pr.j];
                if (a < b - limiter_levels && may_change(pr.i)) level_[pr.i] = b - limiter_levels, changed = true;
                if (b < a - limiter_levels && may_change(pr.j)) level_[pr.j] = a - limiter_levels, changed = true;
            }
        }
    }

    // (2): an inactive neighbour j of an active particle on level L with L_j < L - 2 ends its
    // step at the next boundary of level L - 2 (2 = limiter_levels); its half kick and its
    // drift so far become those of the shorter step.
    inline void wake_neighbours(Particles<D>& p, const PairList& pairs, const Box<D>& box);

    // The first half kick of the active particles' new steps, the rates they start with held.
    inline void half_kick_active(Particles<D>& p);

    // f(q, rate, half, rate at the step's start) for every evolved field (v first).
    template <class F>
    inline void for_each_evolved(Particles<D>& p, F&& f);

    struct Woken {
        std::size_t j;
        Tick end;
        int level;
    };
    const Leapfrog<D>& finish_;
    BlockOptions options_;
    double T_ = 0.0, tick_ = 0.0;
    Tick now_ = 0;
    std::vector<int> level_;
    std::vector<Tick> begin_, end_;
    std::vector<char> active_;
    std::size_t active_count_ = 0;
    std::vector<double> offset_;
    std::vector<Woken> woken_;
    HalfSteps<D> half_, rate0_;
};

extern template class BlockSteps<1>;
extern template class BlockSteps<2>;
extern template class BlockSteps<3>;

}  // namespace shatter
