// integrator.hpp -- second-order kick-drift-kick leapfrog with a predicted state, the
// adaptive global time step, and individual (block) time steps with their limiter
// (BlockSteps, at the end of this file; timestep=individual).
//
// Scheme (one rate evaluation per step; the rates at the end of a step start the next):
//   q^{1/2}  = q^n + dt/2 dq/dt^n           for every evolved q (v, rho, u, h, S, ...)
//   x^{n+1}  = x^n + dt v^{1/2}
//   q*       = q^{1/2} + dt/2 dq/dt^n        predicted end-of-step state
//   dq/dt^{n+1} = rates(x^{n+1}, q*)         (hydro.hpp; viscosity needs v*)
//   q^{n+1}  = q^{1/2} + dt/2 dq/dt^{n+1}
// The evolved q are the fields particles.hpp declares with a rate; a module that evolves a
// new quantity declares it there and the integrator carries it. After each stage the state
// is finished in one place (finish_stage): the clamps declared with the fields (the density
// floor; the bounds of an evolved h; D^(1/3) in [0, 1] and its cap, damage.hpp eq. W5; the
// distention returned to its crush curve, porosity.hpp eq. P7), h
// from the density, and the yield limit (strength.hpp eq. S5, with the strength of
// friction.hpp in friction scenes, reduced by the damage).
// For forces that depend on position only this is the symplectic velocity Verlet; with
// viscosity it stays second order because the predicted v* is first-order accurate.
//
// Time step (Monaghan 1992 sec. 10.3; Benz & Asphaug 1994 sec. 2.5):
//   courant       dt_c = C_cour  min_i h_i / (c_i + 1.2 (alpha c_i + beta max_j|mu_ij|)),
//                 c_i the fastest wave: the longitudinal speed of a solid, cs of a gas
//   acceleration  dt_a = C_acc   min_i sqrt(h_i / |a_i|)
//   (individual steps take each particle's own limit, its Courant speed the fastest wave
//   of the particle and its neighbours, max(c_i, max_j c_j): c_neighbours)
//   rate limiter  dt_q = C_rate  min_i (|q_i| + q_floor) / |dq_i/dt|  for every evolved
//                 scalar declared with a limiter: rho (floor rho_min), u (floor u_floor;
//                 off when u_floor = 0) and D^(1/3) (floor 1, damage scenes);
//                 dt_alpha = delta_alpha / |dalpha/dt| for the distention (porosity scenes)
// Density floor: rho >= rho_min (vacuum). A particle whose neighbours fly apart (the
//   centre of a blast, a fragment's edge) keeps a drho/dt set by its neighbours' mass, not
//   by its own rho, so its continuity density falls to ~0 in a few steps and would collapse
//   the step; the floor ends that, at a density that is vacuum for the problem.
// Smoothing length: either evolved by dh/dt (hydro.hpp eq. H8) or set from the density,
//   h = h_factor (m/rho)^(1/D); in both cases bounded to [h_min, h_max].
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "hydro.hpp"
#include "particles.hpp"

namespace shatter {

struct StepControl {
    double courant = 0.3;        // C_cour [1]
    double acceleration = 0.25;  // C_acc [1]
    double rate = 0.25;          // C_rate [1]
    double dt_max = std::numeric_limits<double>::infinity();  // [s]
};

struct TimeStep {
    double dt;
    // "courant", "acceleration", a field's rate limiter ("rate:rho", "rate:u", "rate:damage",
    // "rate:alpha": particles.hpp), "dt_max", or "block" (the block of individual steps)
    const char* limited_by;
    std::size_t particle = 0;  // slot of the particle that sets dt
};

// Every step limit of every particle: take(dt, why, i) once per criterion and particle,
// in a fixed order (Courant and acceleration particle by particle, then the rate limiters
// field by field). `wanted(i)` says which particles to visit.
template <class Scene, class Take, class Wanted>
void for_each_step_limit(const Particles<Scene>& p, const StepControl& ctl, const ViscosityOptions& visc,
                         Take&& take, Wanted&& wanted) {
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!wanted(i)) continue;
        // individual steps: the fastest wave of the particle and its neighbours
        const double c = p.c_neighbours.empty() ? p.signal_speed(i) : std::max(p.signal_speed(i), p.c_neighbours[i]);
        const double signal = c + 1.2 * (visc.alpha * c + visc.beta * p.mu_max[i]);
        take(ctl.courant * p.h[i] / signal, "courant", i);
        const double a = p.dv_dt[i].norm();
        if (a > 0.0) take(ctl.acceleration * std::sqrt(p.h[i] / a), "acceleration", i);
    }
    p.for_each_field([&](const FieldSpec& s, const auto& q, const auto&... rate) {
        if constexpr (sizeof...(rate) == 1) {
            using T = typename std::decay_t<decltype(q)>::value_type;
            if constexpr (std::is_same_v<T, double>) {
                if (!s.evolved || s.limiter == nullptr) return;
                const auto& dq = (rate, ...);
                for (std::size_t i = 0; i < q.size(); ++i) {
                    const double r = std::abs(dq[i]);
                    if (!(r > 0.0) || !wanted(i)) continue;
                    take(s.limiter_step > 0.0 ? s.limiter_step / r : ctl.rate * (std::abs(q[i]) + s.limiter_floor) / r,
                         s.limiter, i);
                }
            }
        }
    });
}

// The global step: the smallest limit of all.
template <class Scene>
TimeStep choose_time_step(const Particles<Scene>& p, const StepControl& ctl, const ViscosityOptions& visc) {
    TimeStep step{ctl.dt_max, "dt_max", 0};
    for_each_step_limit(p, ctl, visc, [&](double dt, const char* why, std::size_t i) {
        if (dt < step.dt) step = {dt, why, i};
    }, [](std::size_t) { return true; });
    return step;
}

// Each particle's own step (individual time steps): dt[i] and what limits it, for the
// particles with wanted(i); the others' entries are left as they are.
template <class Scene, class Wanted>
void particle_time_steps(const Particles<Scene>& p, const StepControl& ctl, const ViscosityOptions& visc,
                         std::vector<TimeStep>& dt, Wanted&& wanted) {
    dt.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (wanted(i)) dt[i] = {ctl.dt_max, "dt_max", i};
    }
    for_each_step_limit(p, ctl, visc, [&](double step, const char* why, std::size_t i) {
        if (step < dt[i].dt) dt[i] = {step, why, i};
    }, wanted);
}

// Half-step copies of the evolved fields, one store per value type.
template <int D>
class HalfSteps {
public:
    void restart() { next_vec_ = next_scalar_ = next_tensor_ = 0; }
    // The first store of type T (v's, among the vectors), whatever was taken since.
    template <class T>
    std::vector<T>& first() {
        if constexpr (std::is_same_v<T, double>) return scalar_.at(0);
        else if constexpr (std::is_same_v<T, Tensor3>) return tensor_.at(0);
        else return vec_.at(0);
    }
    template <class T>
    std::vector<T>& next() {
        if constexpr (std::is_same_v<T, double>) return take(scalar_, next_scalar_);
        else if constexpr (std::is_same_v<T, Tensor3>) return take(tensor_, next_tensor_);
        else return take(vec_, next_vec_);
    }

private:
    template <class T>
    static std::vector<T>& take(std::vector<std::vector<T>>& store, std::size_t& next) {
        if (store.size() <= next) store.resize(next + 1);
        return store[next++];
    }
    std::vector<std::vector<Vec<D>>> vec_;
    std::vector<std::vector<double>> scalar_;
    std::vector<std::vector<Tensor3>> tensor_;
    std::size_t next_vec_ = 0, next_scalar_ = 0, next_tensor_ = 0;
};

template <class Scene>
class Leapfrog {
public:
    static constexpr int D = Scene::dim;

    // h_factor: h = h_factor (m/rho)^(1/D) when h is not evolved. Friction scenes also give
    // the friction parameters and the EOS (the yield strength depends on the pressure of
    // the state just reached).
    explicit Leapfrog(double h_factor, const StrengthParameters& strength = {},
                      const FrictionParameters& friction = {}, const typename Scene::Eos* eos = nullptr)
        : h_factor_(h_factor), strength_(strength), friction_(friction), eos_(eos) {
        if ((Scene::friction || Scene::multi_material || Scene::porosity) && eos == nullptr) {
            throw std::invalid_argument("Leapfrog: a friction, porous or multi-material scene needs its EOS");
        }
    }

    // First half kick, drift, and prediction of the end-of-step state.
    void kick_drift_predict(Particles<Scene>& p, double dt, const Box<D>& box) {
        for_each_evolved(p, [&](auto& q, const auto& rate, auto& half) {
            half.resize(q.size());
            for (std::size_t i = 0; i < q.size(); ++i) half[i] = q[i] + 0.5 * dt * rate[i];
        });
        const std::vector<Vec<D>>& v_half = halves_.template next<Vec<D>>();  // v: the first
        for (std::size_t i = 0; i < p.size(); ++i) {
            p.x[i] += dt * v_half[i];
            box.wrap(p.x[i]);
        }
        for_each_evolved(p, [&](auto& q, const auto& rate, const auto& half) {
            for (std::size_t i = 0; i < q.size(); ++i) q[i] = half[i] + 0.5 * dt * rate[i];
        });
        finish_stage(p);
    }

    // Second half kick with the rates at the new positions.
    void kick(Particles<Scene>& p, double dt) {
        for_each_evolved(p, [&](auto& q, const auto& rate, const auto& half) {
            for (std::size_t i = 0; i < q.size(); ++i) q[i] = half[i] + 0.5 * dt * rate[i];
        });
        finish_stage(p);
    }

    // The clamps the fields declare (density floor, bounds of an evolved h), h from the
    // density, then the yield limit (strength scenes). Also applied by the driver to the
    // initial state.
    void finish_stage(Particles<Scene>& p) const {
        apply_field_clamps(p);
        if constexpr (Scene::damage) apply_damage_cap(p);  // damage.hpp eq. W5, then D
        if constexpr (Scene::porosity) {  // porosity.hpp eq. P7, before the yield limit takes P
            return_to_crush_curves(p, [&](std::size_t i) -> const auto& { return particle_eos<Scene>(p, *eos_, i); });
        }
        if (!p.options.evolve_h) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                p.h[i] = std::clamp(h_factor_ * std::pow(p.m[i] / p.rho[i], 1.0 / D), p.options.h_min,
                                    p.options.h_max);
            }
        }
        if constexpr (Scene::friction) {
            for (std::size_t i = 0; i < p.size(); ++i) {
                double P, cs;
                particle_pressure(p, *eos_, i, P, cs);
                const double rate = p.shear_rate.empty() ? 0.0 : p.shear_rate[i];
                const double u_melt = particle_strength(p, i, *eos_, strength_).u_melt;
                limit_to_yield_surface(p.S[i], yield_strength(particle_friction(p, i, *eos_, friction_), P,
                                                              p.u[i], u_melt, p.damage[i], rate));
            }
        } else if constexpr (Scene::multi_material) {
            limit_stresses(p, strength_, *eos_);  // each material's Y0 and u_melt
        } else if constexpr (Scene::strength) {
            limit_stresses(p, strength_);
        }
    }

private:
    static void apply_field_clamps(Particles<Scene>& p) {
        p.for_each_field([&](const FieldSpec& s, auto& q, auto&... rate) {
            using T = typename std::decay_t<decltype(q)>::value_type;
            if constexpr (sizeof...(rate) == 1 && std::is_same_v<T, double>) {
                if (!s.evolved) return;
                if (s.clamp_lo == -std::numeric_limits<double>::infinity() &&
                    s.clamp_hi == std::numeric_limits<double>::infinity()) return;
                for (double& value : q) value = std::clamp(value, s.clamp_lo, s.clamp_hi);
            }
        });
    }

    // f(q, rate, half) for every evolved field of this run, in the order of particles.hpp
    // (v first).
    template <class F>
    void for_each_evolved(Particles<Scene>& p, F&& f) {
        halves_.restart();
        p.for_each_field([&](const FieldSpec& s, auto& q, auto&... rate) {
            if constexpr (sizeof...(rate) == 1) {
                if (!s.evolved) return;
                using T = typename std::decay_t<decltype(q)>::value_type;
                f(q, (rate, ...), halves_.template next<T>());
            }
        });
        halves_.restart();
    }

    double h_factor_;
    StrengthParameters strength_;
    FrictionParameters friction_;
    const typename Scene::Eos* eos_;
    HalfSteps<D> halves_;
};

// --- Individual time steps -----------------------------------------------------------
//
// Block (hierarchical) time steps (Makino 1991; Springel 2005 sec. 5): a block is the time
// T from one synchronisation point to the next, and particle i takes steps of T / 2^L_i,
// its level L_i the smallest with T / 2^L_i <= dt_i, its own step from the criteria above.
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
//       lecture note 03, sec. 3.5 and the README table have the measured difference.
// Conservation: on a substep an active particle feels its inactive neighbours' force, and
// they feel its reaction only at the end of their own steps, at another state: momentum
// and energy are no longer conserved pair by pair, only to the accuracy of the scheme
// (measured: README table). Mass is (m is constant) and so is the identity of the global
// step where every particle is on one level.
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

template <class Scene>
class BlockSteps {
public:
    static constexpr int D = Scene::dim;
    static constexpr int max_level = 52;
    using Tick = long long;
    static constexpr Tick block_ticks = Tick{1} << max_level;

    BlockSteps(const Leapfrog<Scene>& finish, BlockOptions options) : finish_(finish), options_(options) {}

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
    void reorder(const std::vector<int>& order) {
        std::vector<int> sorted(order.size());
        for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = level_[order[k]];
        level_.swap(sorted);
    }

    // Stage: every particle begins its first step of the block (the first half kick).
    void start_block(Particles<Scene>& p) {
        begin_.assign(p.size(), 0);
        end_.resize(p.size());
        active_.assign(p.size(), 1);
        for (std::size_t i = 0; i < p.size(); ++i) end_[i] = step_ticks(level_[i]);
        half_kick_active(p);
    }

    // The end of the next step to end.
    Tick next_end() const { return *std::min_element(end_.begin(), end_.end()); }

    // Stage: every particle drifts to `to` and its evolved fields are predicted there;
    // those whose step ends at `to` are the active ones.
    void drift_predict(Particles<Scene>& p, Tick to, const Box<D>& box) {
        const double dt = static_cast<double>(to - now_) * tick_;
        offset_.resize(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) {
            offset_[i] = static_cast<double>(to - (begin_[i] + end_[i]) / 2) * tick_;
        }
        const std::vector<Vec<D>>& v_half = half_.template first<Vec<D>>();
        for (std::size_t i = 0; i < p.size(); ++i) {
            p.x[i] += dt * v_half[i];
            box.wrap(p.x[i]);
        }
        for_each_evolved(p, [&](auto& q, const auto&, const auto& half, const auto& rate0) {
            for (std::size_t i = 0; i < q.size(); ++i) q[i] = half[i] + offset_[i] * rate0[i];
        });
        finish_.finish_stage(p);
        now_ = to;
        active_count_ = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            active_[i] = end_[i] == to;
            active_count_ += active_[i];
        }
    }

    // Stage, after the rates of the active particles: the inactive ones get the rates of
    // their step's start back, the active ones the kick to the end of their step.
    void end_kick(Particles<Scene>& p) {
        for_each_evolved(p, [&](auto& q, auto& rate, const auto& half, const auto& rate0) {
            for (std::size_t i = 0; i < q.size(); ++i) {
                if (active_[i]) q[i] = half[i] + (0.5 * step_seconds(i)) * rate[i];
                else rate[i] = rate0[i];
            }
        });
        finish_.finish_stage(p);
    }

    // Stage: the active particles' next steps. Their own dt (`dt`, for the active ones), at
    // once to a smaller level, one level up where the time allows it; the limiter (1) and
    // the wake-ups (2) across `pairs` (every pair of an active particle); the half kick.
    // Returns the slot of a particle whose step fell below T / 2^52, or -1.
    long start_active_steps(Particles<Scene>& p, const std::vector<TimeStep>& dt, const PairList& pairs,
                            const Box<D>& box) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!active_[i]) continue;
            const int wanted = step_level(dt[i].dt, T_, max_level);
            if (wanted > max_level) return static_cast<long>(i);
            const int up = level_[i] - 1;  // a larger step, where its steps begin
            level_[i] = wanted >= level_[i] ? wanted : (up >= 0 && now_ % step_ticks(up) == 0 ? up : level_[i]);
        }
        if (options_.limiter) {
            limit_to_neighbours(pairs, [&](std::size_t i) { return active_[i] != 0; });
            wake_neighbours(p, pairs, box);
        }
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (active_[i]) begin_[i] = now_, end_[i] = now_ + step_ticks(level_[i]);
        }
        half_kick_active(p);
        return -1;
    }

    bool block_ended() const { return now_ == block_ticks; }
    double elapsed() const { return static_cast<double>(now_) * tick_; }  // since the block began [s]
    double block_length() const { return T_; }
    const std::vector<char>& active() const { return active_; }
    std::size_t active_count() const { return active_count_; }
    int level(std::size_t i) const { return level_[i]; }

private:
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
    void wake_neighbours(Particles<Scene>& p, const PairList& pairs, const Box<D>& box) {
        woken_.clear();
        const auto wake = [&](std::size_t j, int level) {
            if (active_[j] || level_[j] >= level) return;
            const Tick step = step_ticks(level);
            const Tick end = (now_ / step + 1) * step;
            if (end < end_[j]) woken_.push_back({j, end, level});
        };
        for (const Pair& pr : pairs) {
            if (active_[pr.i]) wake(pr.j, level_[pr.i] - limiter_levels);
            if (active_[pr.j]) wake(pr.i, level_[pr.j] - limiter_levels);
        }
        for (const Woken& w : woken_) {
            if (w.end >= end_[w.j]) continue;  // woken earlier by another neighbour
            const double shorter = 0.5 * static_cast<double>(end_[w.j] - w.end) * tick_;  // dt_old/2 - dt_new/2
            const double drifted = static_cast<double>(now_ - begin_[w.j]) * tick_;
            const Vec<D> v_half_old = half_.template first<Vec<D>>()[w.j];
            for_each_evolved(p, [&](auto&, const auto&, auto& half, const auto& rate0) {
                half[w.j] -= shorter * rate0[w.j];
            });
            p.x[w.j] += drifted * (half_.template first<Vec<D>>()[w.j] - v_half_old);
            box.wrap(p.x[w.j]);
            end_[w.j] = w.end;
            level_[w.j] = w.level;
        }
    }

    // The first half kick of the active particles' new steps, the rates they start with held.
    void half_kick_active(Particles<Scene>& p) {
        for_each_evolved(p, [&](auto& q, const auto& rate, auto& half, auto& rate0) {
            half.resize(q.size());
            rate0.resize(q.size());
            for (std::size_t i = 0; i < q.size(); ++i) {
                if (!active_[i]) continue;
                const double dt = std::ldexp(T_, -level_[i]);
                half[i] = q[i] + (0.5 * dt) * rate[i];
                rate0[i] = rate[i];
            }
        });
    }

    // f(q, rate, half, rate at the step's start) for every evolved field (v first).
    template <class F>
    void for_each_evolved(Particles<Scene>& p, F&& f) {
        half_.restart();
        rate0_.restart();
        p.for_each_field([&](const FieldSpec& s, auto& q, auto&... rate) {
            if constexpr (sizeof...(rate) == 1) {
                if (!s.evolved) return;
                using T = typename std::decay_t<decltype(q)>::value_type;
                f(q, (rate, ...), half_.template next<T>(), rate0_.template next<T>());
            }
        });
    }

    struct Woken {
        std::size_t j;
        Tick end;
        int level;
    };
    const Leapfrog<Scene>& finish_;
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

}  // namespace shatter
