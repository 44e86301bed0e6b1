// gravity_split.hpp -- self-gravity on its own time step: the slow force of a
// multiple-time-step leapfrog (gravity_step > 0; lecture note 06 sec. 6.5).
//
// Why: a body's gravitational field changes on its dynamical time t_dyn = (G rho)^(-1/2)
// (3,400 s for a 100 km asteroid of 1300 kg/m^3), its hydrodynamics on the Courant step
// (0.02-0.5 s there); evaluated at every hydrodynamic step, the tree is most of the CPU.
//
// The split (the impulse or r-RESPA form: Tuckerman, Berne & Martyna 1992; Grubmueller et
// al. 1991), one gravity step Delta = n hydrodynamic substeps:
//   v += Delta/2 a_g(x^0)                                             opening kick
//   n kick-drift-kick substeps of leapfrog.hpp with the fast rates only (hydrodynamics,
//     strength, every other module), the last ending at Delta
//   a_g(x^n);  v += Delta/2 a_g(x^n)                                  closing kick
// The kicks are carried by the velocity's rate of the substep that opens (closes) the
// gravity step, with the weight w = Delta/dt_k: dv/dt = a_fast + w a_g, so that with
// Delta = dt (n = 1, w = 1) the split is the single-step leapfrog, bit for bit. The end-of-
// substep prediction of the last substep (the velocity the last rates see) includes the
// closing kick with the old field. The rates of rho, u and S the first substep holds were
// evaluated before the opening kick (tried: a fresh evaluation after it, one more per
// gravity step, made the energy error of the ball of tests/test_conservation.cpp several
// times larger and no longer second order; docs/validation.md). With individual steps, where a
// particle holds those rates for its whole (long) step, the fresh evaluation after the
// opening kick is taken: there it keeps the target at rest's energy far better (docs/validation.md).
// What it costs: within a gravity step the fast system carries the slow impulses. A body
// in equilibrium is kicked inwards by Delta/2 a_g and pushed back by its pressure over
// Delta: its displacement peaks at Delta^2 a_g / 8, a strain of Delta^2 |grad a_g| / 8 =
// (pi/6) G rho Delta^2 in a uniform sphere (|grad a_g| = 4 pi G rho / 3). With
//   Delta <= eta_g t_dyn,  t_dyn = (G rho_max)^(-1/2)                               (G8)
// that strain is (pi/6) eta_g^2: 5e-5 at eta_g = 0.01, whose pressure swing (3 K times it)
// crushes a porous body on its crush curve; 3e-6 at the disruption's eta_g = 0.0025, where
// the target at rest keeps its radius and central density as with gravity at every step
// (docs/validation.md). The viscosity turns the breathing motion into heat every gravity step:
// a small energy drift of the body at rest that the single step does not have. Delta is the
// largest power-of-two multiple 2^k dt of the hydrodynamic step at its start that (G8)
// admits (k <= max_gravity_levels; 1 where (G8) is below dt: gravity at every step), cut to
// end at the next snapshot, so that snapshots and restarts stay on gravity-step
// boundaries. The substeps share what is left of Delta evenly: dt_k = left / ceil(left /
// dt_courant), so that a Courant step that shrinks inside a gravity step is respected.
// With individual time steps (block_steps.hpp) a gravity step is one or more whole blocks:
// the opening kick at the first one's start, where every particle is synchronised, then
// the fresh fast rates, the closing one after the last one's end (gravity_kick); Delta from
// (G8) as 2^k times the smallest particle step; the particles' own steps inside are the
// fast part, as above. The tree is walked only at gravity-step ends, for every particle.
// `stale` (OpenSPH's production setting): the field of the last evaluation is used at every
// substep as a constant force (w = 1 on every kick) and refreshed every Delta: not
// symplectic; the same Delta, measured beside the impulse form (docs/validation.md).
// Parameters: gravity_step eta_g [1] (0: gravity at every step), gravity_kick impulse | stale.
// Fields: a_g in Particles::a_grav (state: the next gravity step opens with it), zeta of
// the h-terms (softening.hpp G6) in Particles::zeta; phi and W are those of the last
// evaluation, so conserved.dat is written at gravity-step boundaries only.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "core/parameters.hpp"
#include "core/particles.hpp"
#include "core/vectors.hpp"

namespace shatter {

enum class GravityKick { impulse, stale };

struct GravitySplit {
    double eta = 0.0;  // eta_g of (G8); 0: gravity at every step (no split)
    GravityKick kick = GravityKick::impulse;
    bool on() const { return eta > 0.0; }
};

inline constexpr int max_gravity_levels = 12;  // at most 2^12 substeps in a gravity step

// The weights of a substep's velocity kicks: dv/dt = a_fast + w a_g on the opening half
// kick, the prediction and the closing half kick.
struct GravityKickWeights {
    double open = 1.0, predict = 1.0, close = 1.0;
};

// (G8) the longest gravity step the criterion admits: eta_g (G rho_max)^(-1/2).
template <int D>
double gravity_step_limit(const Particles<D>& p, double eta, double G) {
    const double rho_max = *std::max_element(p.rho.begin(), p.rho.end());
    return eta / std::sqrt(G * rho_max);
}

// The gravity step: the largest 2^k dt (k <= max_gravity_levels) not above `limit`; dt
// itself where limit < dt.
inline double gravity_step_length(double dt, double limit) {
    int k = 0;
    while (k < max_gravity_levels && std::ldexp(dt, k + 1) <= limit) ++k;
    return std::ldexp(dt, k);
}

// One substep's share of what is left of the gravity step: left / ceil(left / dt), exactly
// `left` where one Courant step reaches the end.
inline double gravity_substep(double left, double dt) {
    const double n = std::ceil(left / dt);
    return n <= 1.0 ? left : left / n;
}

// The weights of a substep of length dt in a gravity step of length Delta that it opens
// and/or closes (G8's comment above): Delta/dt on the kicks at the gravity step's ends, 0
// inside (impulse); 1 on every kick (stale).
inline GravityKickWeights gravity_kick_weights(GravityKick kick, double Delta, double dt, bool opens, bool closes) {
    if (kick == GravityKick::stale) return {};
    const double w = Delta / dt;
    return {opens ? w : 0.0, closes ? w : 0.0, closes ? w : 0.0};
}

// The gravity step under way: its length Delta, what is left of it, how many have ended.
struct GravityStep {
    double length = 0.0, left = 0.0;
    long ended = 0;
    bool over() const { return left == 0.0; }  // a new one opens at the next step
    // A new one at t: 2^k times the fast step dt under (G8)'s `limit`, cut to end at the
    // next snapshot (at next_out; within t_tiny of it counts as at it).
    void open(double dt, double limit, double t, double next_out, double t_tiny) {
        length = gravity_step_length(dt, limit);
        if (t + length > next_out - t_tiny) length = next_out - t;
        left = length;
    }
};

// The opening or closing kick of a gravity step taken on its own, v += (Delta/2) a_grav:
// with individual time steps (block_steps.hpp), at the blocks' synchronisation points.
template <int D>
void gravity_kick(Particles<D>& p, double Delta) {
    for (std::size_t i = 0; i < p.size(); ++i) p.v[i] += (0.5 * Delta) * p.a_grav[i];
}

// The parameters of a self-gravity problem's split, and reading them.
inline void add_gravity_split_parameters(Parameters& par, double eta_default) {
    par.add_real("gravity_step", eta_default, "1",
                 "gravity step eta_g of (G rho_max)^(-1/2) (gravity_split.hpp G8); 0: gravity at every step",
                 between(0.0, 1.0));
    par.add_choice("gravity_kick", "impulse", {"impulse", "stale"},
                   "the split: kicks at the gravity step's ends (r-RESPA), or the last field at every substep");
}
inline GravitySplit read_gravity_split(const Parameters& par) {
    return {par.real("gravity_step"), par.text("gravity_kick") == "stale" ? GravityKick::stale : GravityKick::impulse};
}

}  // namespace shatter
