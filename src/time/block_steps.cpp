// block_steps.cpp -- the block steps of block_steps.hpp (the scheme, the limiter and the
// wake-ups are described there), compiled once for 1, 2 and 3 dimensions into the library.
#include "time/block_steps.hpp"

namespace shatter {

// The levels follow the particles when the driver reorders them (between blocks).
template <int D>
void BlockSteps<D>::reorder(const std::vector<int>& order) {
    std::vector<int> sorted(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = level_[order[k]];
    level_.swap(sorted);
}

// Stage: every particle begins its first step of the block (the first half kick).
template <int D>
void BlockSteps<D>::start_block(Particles<D>& p) {
    begin_.assign(p.size(), 0);
    end_.resize(p.size());
    active_.assign(p.size(), 1);
    for (std::size_t i = 0; i < p.size(); ++i) end_[i] = step_ticks(level_[i]);
    half_kick_active(p);
}

// Stage: every particle drifts to `to` and its evolved fields are predicted there; those
// whose step ends at `to` are the active ones.
template <int D>
void BlockSteps<D>::drift_predict(Particles<D>& p, Tick to, const Box<D>& box) {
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

// Stage, after the rates of the active particles: the inactive ones get the rates of their
// step's start back, the active ones the kick to the end of their step.
template <int D>
void BlockSteps<D>::end_kick(Particles<D>& p) {
    for_each_evolved(p, [&](auto& q, auto& rate, const auto& half, const auto& rate0) {
        for (std::size_t i = 0; i < q.size(); ++i) {
            if (active_[i]) q[i] = half[i] + (0.5 * step_seconds(i)) * rate[i];
            else rate[i] = rate0[i];
        }
    });
    finish_.finish_stage(p);
}

// Stage: the active particles' next steps.
template <int D>
auto BlockSteps<D>::start_active_steps(Particles<D>& p, const std::vector<TimeStep>& dt, const PairList& pairs,
                                       const Box<D>& box) -> long {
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

// (2): an inactive neighbour j of an active particle on level L with L_j < L - 2 ends its step
// at the next boundary of level L - 2 (2 = limiter_levels); its half kick and its drift so
// far become those of the shorter step.
template <int D>
void BlockSteps<D>::wake_neighbours(Particles<D>& p, const PairList& pairs, const Box<D>& box) {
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
template <int D>
void BlockSteps<D>::half_kick_active(Particles<D>& p) {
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
template <int D>
template <class F>
void BlockSteps<D>::for_each_evolved(Particles<D>& p, F&& f) {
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

template class BlockSteps<1>;
template class BlockSteps<2>;
template class BlockSteps<3>;

}  // namespace shatter
