// leapfrog.cpp -- the kick-drift-kick leapfrog of leapfrog.hpp (the scheme is written out
// there), compiled once for 1, 2 and 3 dimensions into the library.
#include "time/leapfrog.hpp"

#include "physics/modules.hpp"
#include "time/yield.hpp"

namespace shatter {

// First half kick, drift, and prediction of the end-of-step state.
template <int D>
void Leapfrog<D>::kick_drift_predict(Particles<D>& p, double dt, const Box<D>& box, const GravityKickWeights* slow) {
    for_each_evolved(p, [&](const FieldSpec& s, auto& q, const auto& rate, auto& half) {
        half.resize(q.size());
        if (s.velocity && slow) kick_with_gravity(p, q, rate, half, dt, slow->open);
        else for (std::size_t i = 0; i < q.size(); ++i) half[i] = q[i] + 0.5 * dt * rate[i];
    });
    const std::vector<Vec<D>>& v_half = halves_.template next<Vec<D>>();  // v: the first
    for (std::size_t i = 0; i < p.size(); ++i) {
        p.x[i] += dt * v_half[i];
        box.wrap(p.x[i]);
    }
    half_kick(p, dt, slow ? slow->predict : 0.0, slow != nullptr);
}

// Second half kick with the rates at the new positions (with `slow`: its closing weight).
template <int D>
void Leapfrog<D>::kick(Particles<D>& p, double dt, const GravityKickWeights* slow) {
    half_kick(p, dt, slow ? slow->close : 0.0, slow != nullptr);
}

// The clamps the fields declare (density floor, bounds of an evolved h), h from the density,
// each module's closure (the damage cap, the crush curve), then the yield step.
template <int D>
void Leapfrog<D>::finish_stage(Particles<D>& p) const {
    apply_field_clamps(p);
    if (!p.options.evolve_h) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            p.h[i] = std::clamp(h_factor_ * std::pow(p.m[i] / p.rho[i], 1.0 / D), p.options.h_min,
                                p.options.h_max);
        }
    }
    close_module_stages(p, materials_);
    yield_step(p, materials_, strength_, friction_);
}

// q = q_half + dt/2 dq/dt for every evolved field (with the split, w a_grav added to the
// velocity's rate), then the stage is finished.
template <int D>
void Leapfrog<D>::half_kick(Particles<D>& p, double dt, double w, bool split) {
    for_each_evolved(p, [&](const FieldSpec& s, auto& q, const auto& rate, const auto& half) {
        if (s.velocity && split) kick_with_gravity(p, half, rate, q, dt, w);
        else for (std::size_t i = 0; i < q.size(); ++i) q[i] = half[i] + 0.5 * dt * rate[i];
    });
    finish_stage(p);
}

// With gravity on its own step, the velocity's kick: out = from + dt/2 (dv/dt + w a_grav) (the
// velocity only: a vector field).
template <int D>
template <class From, class Rate, class Out>
void Leapfrog<D>::kick_with_gravity(const Particles<D>& p, const From& from, const Rate& rate, Out& out, double dt,
                                    double w) {
    if constexpr (std::is_same_v<From, std::vector<Vec<D>>>) {
        for (std::size_t i = 0; i < from.size(); ++i) out[i] = from[i] + 0.5 * dt * (rate[i] + w * p.a_grav[i]);
    }
}

template <int D>
void Leapfrog<D>::apply_field_clamps(Particles<D>& p) {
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

// f(spec, q, rate, half) for every evolved field of this run, in the order of particles.hpp (v
// first).
template <int D>
template <class F>
void Leapfrog<D>::for_each_evolved(Particles<D>& p, F&& f) {
    halves_.restart();
    p.for_each_field([&](const FieldSpec& s, auto& q, auto&... rate) {
        if constexpr (sizeof...(rate) == 1) {
            if (!s.evolved) return;
            using T = typename std::decay_t<decltype(q)>::value_type;
            f(s, q, (rate, ...), halves_.template next<T>());
        }
    });
    halves_.restart();
}

template class Leapfrog<1>;
template class Leapfrog<2>;
template class Leapfrog<3>;

}  // namespace shatter
