// leapfrog.hpp -- second-order kick-drift-kick leapfrog with a predicted state.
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
// floor; the bounds of an evolved h; D^(1/3) in [0, 1]), h from the density, each module's
// closure (modules.hpp: the damage cap, damage.hpp eq. W5; the distention returned to its
// crush curve and the damage of compaction, porosity.hpp eqs. P7, P8), then the yield step
// (yield.hpp: S back onto its yield surface, strength.hpp eq. S5, with the strength of
// friction.hpp in friction scenes, reduced by the damage). The integrator names no module.
// For forces that depend on position only this is the symplectic velocity Verlet; with
// viscosity it stays second order because the predicted v* is first-order accurate.
//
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

#include "core/box.hpp"
#include "time/gravity_split.hpp"
#include "physics/material.hpp"
#include "core/particles.hpp"
#include "physics/strength.hpp"

namespace shatter {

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

template <int D>
class Leapfrog {
public:

    // h_factor: h = h_factor (m/rho)^(1/D) when h is not evolved. The strength, friction and
    // materials are those of the stage closure (the yield strength depends on the pressure
    // of the state just reached).
    // A scene with friction, porosity or several materials needs the materials (its EOS at
    // least); the others may give none.
    explicit Leapfrog(double h_factor, const StrengthParameters& strength = {}, const FrictionParameters& friction = {},
                      const Materials* materials = nullptr)
        : h_factor_(h_factor), strength_(strength), friction_(friction), materials_(materials) {}

    // First half kick, drift, and prediction of the end-of-step state. With `slow` (gravity
    // on its own step, gravity_split.hpp) the velocity's rate is dv_dt + w a_grav, w the
    // weight of the opening kick and of the prediction.
    void kick_drift_predict(Particles<D>& p, double dt, const Box<D>& box,
                            const GravityKickWeights* slow = nullptr);

    // Second half kick with the rates at the new positions (with `slow`: its closing weight).
    void kick(Particles<D>& p, double dt, const GravityKickWeights* slow = nullptr);

    // The clamps the fields declare (density floor, bounds of an evolved h), h from the
    // density, each module's closure (the damage cap, the crush curve), then the yield step.
    // Also applied by the driver to the initial state.
    void finish_stage(Particles<D>& p) const;

private:
    // The members declared inline are defined in leapfrog.cpp, where the compiler inlines
    // them into the public ones, as it does members defined in a class.

    // q = q_half + dt/2 dq/dt for every evolved field (with the split, w a_grav added to the
    // velocity's rate), then the stage is finished.
    inline void half_kick(Particles<D>& p, double dt, double w, bool split);

    // With gravity on its own step, the velocity's kick: out = from + dt/2 (dv/dt + w a_grav)
    // (the velocity only: a vector field).
    template <class From, class Rate, class Out>
    static inline void kick_with_gravity(const Particles<D>& p, const From& from, const Rate& rate, Out& out, double dt,
                                         double w);

    static inline void apply_field_clamps(Particles<D>& p);

    // f(spec, q, rate, half) for every evolved field of this run, in the order of
    // particles.hpp (v first).
    template <class F>
    inline void for_each_evolved(Particles<D>& p, F&& f);

    double h_factor_;
    StrengthParameters strength_;
    FrictionParameters friction_;
    const Materials* materials_;
    HalfSteps<D> halves_;
};

extern template class Leapfrog<1>;
extern template class Leapfrog<2>;
extern template class Leapfrog<3>;

}  // namespace shatter
