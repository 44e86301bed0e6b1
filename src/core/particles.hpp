// particles.hpp -- the particle data of a scene, as a struct of arrays, and the one list
// that declares every per-particle field.
//
// Each field is declared once, in for_each_field() below, with what the rest of the code
// needs to know of it (FieldSpec): its name and unit, whether the scene (or a run option)
// allocates it, whether it is part of the state (what a snapshot or a restart must keep;
// the rest is recomputed from it), whether it is a snapshot column, the values allowed at
// t = 0, and, for an evolved field, its rate, the clamp after each integrator stage and
// the time-step limiter on it. Sizing, reordering, the memory count, the non-finite guard
// (diagnostics.hpp), the snapshot columns, the check of the initial state (run_checks.hpp)
// and the integrator (leapfrog.hpp, timestep.hpp) all walk this list, so a new field is one member
// and one line here (lecture note 03, exercise 6).
//
// Fields (SI):
//   id      [-]       label given at set-up; arrays are reordered for cache locality,
//                     the id follows the particle
//   x, v    [m, m/s]  position, velocity (v evolved with dv_dt)
//   m       [kg]      mass
//   rho     [kg/m^3]  density (evolved with the continuity equation, drho_dt)
//   u       [J/kg]    specific internal energy (evolved, du_dt)
//   h       [m]       smoothing length (support radius 2h, kernels.hpp); evolved with dh_dt
//                     only when h_evolution=divergence, else set from the density
//   P       [Pa]      pressure of the EOS (the damaged tension rule applied), each evaluation
//   cs      [m/s]     sound speed of the EOS
//   c_signal [m/s]    longitudinal (elastic) wave speed of a solid, sqrt(cs^2 + 4G/(3 rho)),
//                     for the Courant step (hydro.hpp); strength scenes only, a gas's
//                     signal speed is cs (signal_speed())
//   mu_max  [m/s]     max_j |mu_ij| of the artificial viscosity, for the Courant step
//   c_neighbours [m/s] max_j of the neighbours' signal speeds, for the Courant step of
//                     individual time steps only (block_steps.hpp)
//   balsara [-]       Balsara (1995) factor, only when the switch is on
//   alpha_visc [-]    the artificial viscosity's alpha of the particle, evolved with
//                     dalpha_visc_dt (viscosity.hpp eq. H13): alpha_switch=true only;
//                     starts at alpha_min, clamped to [alpha_min, alpha_max]
//   grad_norm [-]     kernel-gradient normalisation c_i (gradients.hpp eq. H6), when it is on;
//                     lagged by one evaluation, so it is part of the state
//   material [-]      the material index into the run's Materials (material.hpp):
//                     multi_material scenes only
//   fixed   [-]       1 for a particle held in place (a clamped boundary: it takes part
//                     in every sum, but its acceleration is zero); set by the problem,
//                     empty if none is
//   S       [Pa]      deviatoric stress (3x3 in every dimension, strength.hpp), evolved
//                     with dS_dt; strength scenes only
//   damage  [-]       D in [0, 1]: set by the problem in friction scenes; in damage
//                     scenes (damage.hpp) recomputed from D^(1/3) after every stage
//   damage_cbrt [-]   D^(1/3), evolved with ddamage_cbrt_dt (damage.hpp eq. W4); damage
//                     scenes only
//   flaws_active [-]  n_max, the most flaws active so far (damage.hpp eq. W5)
//   crack_a1, crack_a2 [m, m^2]  the sums of the crack radii and of their squares, evolved:
//                     the volume growth law only (damage.hpp eq. W4')
//   distention [-]    alpha = rho_s / rho >= 1 of a porous solid (porosity.hpp), evolved with
//                     ddistention_dt (eq. P4); porosity scenes only
//   distention_start [-]  alpha at t = 0, from which compaction damage counts (porosity.hpp
//                     eq. P8): porosity scenes with damage and that option only
//   shear_rate [1/s]  |gamma_dot| of the last rate evaluation, for mu(I) (friction.hpp)
//   phi     [J/kg]    gravitational potential (gravity.hpp), self-gravity scenes only
//   a_grav  [m/s^2]   self-gravity's acceleration of the last evaluation (self-gravity
//                     scenes); part of the state when gravity has its own step
//                     (gravity_split.hpp: the next gravity step opens with it)
//   zeta    [m/s^2]   (1/m) dW/dh of the h-terms (softening.hpp G6): kernel softening with
//                     its h-terms only
// Not a field: `flaws`, the activation thresholds of every particle by id (damage.hpp
// FlawTable), set by the problem in damage scenes and empty otherwise.
// Fields of physics a scene does not use are never sized, so a hydro-only scene carries
// none of their memory (bytes_per_particle() reports it; tests/test_core.cpp
// checks it).
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "core/flaws.hpp"
#include "core/scene.hpp"
#include "core/vectors.hpp"

namespace shatter {

// Who sizes a field: the scene's physics, a run option, or the problem.
enum class Sizing { scene, option, problem };

// What the code knows of one per-particle field.
struct FieldSpec {
    const char* name;
    const char* unit;
    Sizing sizing = Sizing::scene;
    bool on = true;           // sized in this scene / with these options
    bool state = false;       // part of the state (the rest is recomputed; a restart stores every array)
    bool snapshot = false;    // a snapshot column (vectors and tensors: one per component)
    // Allowed values at t = 0 (scalar state fields; checked before anything is written):
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false;
    // Evolved fields only (declared with their rate):
    const char* rate_name = nullptr;  // the rate's name, e.g. "drho_dt"
    bool evolved = false;             // integrated by the leapfrog in this run
    const char* limiter = nullptr;    // time-step limiter label ("rate:rho"), nullptr if none
    double limiter_floor = 0.0;       // dt <= C_rate (|q| + floor) / |dq/dt|
    double limiter_step = 0.0;        // > 0: dt <= limiter_step / |dq/dt| instead (a change per step)
    double clamp_lo = -std::numeric_limits<double>::infinity();  // after each stage (scalars)
    double clamp_hi = std::numeric_limits<double>::infinity();
    double start = 0.0;  // the value a scalar field is sized with (vectors and tensors: zero)
    bool velocity = false;  // v: its kick takes self-gravity's impulse too (gravity_split.hpp)

    FieldSpec& starting(double value) {
        start = value;
        return *this;
    }
    FieldSpec& clamped(double lower, double upper) {
        clamp_lo = lower, clamp_hi = upper;
        return *this;
    }
    FieldSpec& limited(const char* label, double floor) {
        limiter = label, limiter_floor = floor;
        return *this;
    }
    FieldSpec& limited_change(const char* label, double step) {
        limiter = label, limiter_step = step;
        return *this;
    }

    FieldSpec& allowed(double lower, double upper, bool open_below = false) {
        lo = lower, hi = upper, lo_open = open_below;
        return *this;
    }
    bool admits(double q) const {
        return (lo_open ? q > lo : q >= lo) && q <= hi;
    }
};

// A field the state is made of (a restart reads it back); a snapshot column unless said.
inline FieldSpec state_field(const char* name, const char* unit, Sizing sizing = Sizing::scene, bool on = true,
                             bool snapshot = true) {
    return FieldSpec{name, unit, sizing, on, true, snapshot};
}

// A field recomputed from the state at every rate evaluation.
inline FieldSpec derived_field(const char* name, const char* unit, Sizing sizing = Sizing::scene, bool on = true,
                               bool snapshot = false) {
    return FieldSpec{name, unit, sizing, on, false, snapshot};
}

// The run options that size fields, and the bounds the integrator applies to them.
struct FieldOptions {
    bool balsara = false;        // the Balsara factor
    bool alpha_switch = false;   // alpha per particle (viscosity.hpp eq. H13)
    double alpha_min = 0.0, alpha_max = 1.0;  // its bounds and (alpha_min) its start
    bool grad_norm = false;      // c_i of the normalised gradient (gradients.hpp eq. H6)
    bool shear_rate = false;     // |gamma_dot| for mu(I)
    bool crack_moments = false;  // A1, A2 of the volume growth law (damage.hpp eq. W4')
    bool compaction_damage = false;  // alpha_start of the damage from compaction (porosity.hpp eq. P8)
    bool evolve_h = false;       // h by dh/dt (else from the density)
    bool individual_steps = false;  // c_neighbours, for the Courant step of individual steps
    bool gravity_split = false;  // gravity on its own step: a_grav is part of the state (gravity_split.hpp)
    bool gravity_h_terms = false;  // zeta of the h-terms (softening.hpp G6)
    double rho_floor = 0.0;      // the density floor rho_min [kg/m^3], also the limiter's floor
    double h_min = 0.0;          // bounds of h [m]
    double h_max = std::numeric_limits<double>::infinity();
    double u_floor = 0.0;        // limiter floor of u [J/kg]; 0: u is not limited
    double delta_alpha = 0.01;   // the largest change of the distention in a step (porosity.hpp)
};

template <int Dim>
struct Particles {
    static_assert(Dim >= 1 && Dim <= 3, "particles live in 1, 2 or 3 dimensions");
    static constexpr int D = Dim;
    using V = Vec<D>;

    // The physics of the run (scene.hpp): which fields are sized.
    explicit Particles(const Scene& s = {}) : scene(s) {}
    Scene scene;

    std::vector<long> id;
    std::vector<V> x, v, dv_dt;
    std::vector<double> m, rho, drho_dt, u, du_dt, h, dh_dt;
    std::vector<double> P, cs, c_signal, mu_max;
    std::vector<double> c_neighbours;  // individual time steps only
    std::vector<double> balsara;    // the Balsara switch only
    std::vector<double> alpha_visc, dalpha_visc_dt;  // the viscosity switch only (eq. H13)
    std::vector<double> grad_norm;  // c_i of gradients.hpp eq. H6; the normalised gradient only
    std::vector<Tensor3> S, dS_dt;  // deviatoric stress [Pa] and its rate: strength scenes only
    std::vector<unsigned char> fixed;  // 1: held in place (a clamp); empty if none is
    std::vector<unsigned char> material;  // material index: multi_material scenes only
    std::vector<double> damage;      // D in [0, 1]: friction and damage scenes only
    std::vector<double> damage_cbrt, ddamage_cbrt_dt;  // D^(1/3) and its rate: damage scenes only
    std::vector<int> flaws_active;   // n_max of damage.hpp eq. W5: damage scenes only
    std::vector<double> crack_a1, dcrack_a1_dt, crack_a2, dcrack_a2_dt;  // eq. W4' moments: volume law only
    std::vector<double> distention, ddistention_dt;  // alpha = rho_s/rho and its rate: porosity scenes only
    std::vector<double> distention_start;  // alpha at t = 0: compaction damage only (porosity.hpp P8)
    FlawTable flaws;                 // thresholds by particle id: damage scenes only
    std::vector<double> shear_rate;  // |gamma_dot| [1/s] for mu(I); empty unless that law is used
    std::vector<double> phi;         // gravitational potential [J/kg]: self-gravity scenes only
    std::vector<V> a_grav;           // self-gravity's acceleration [m/s^2]: self-gravity scenes only
    std::vector<double> zeta;        // (1/m) dW/dh [m/s^2]: kernel softening with h-terms only

    FieldOptions options;  // set by configure(); the driver's run options

    std::size_t size() const { return x.size(); }

    // The fastest wave of particle i: the longitudinal speed of a solid, cs of a gas.
    double signal_speed(std::size_t i) const { return scene.strength ? c_signal[i] : cs[i]; }

    // Every per-particle field, declared once. f(spec, field) for a field, f(spec, q, rate)
    // for an evolved one. The order is the snapshot's column order.
    template <class F>
    void for_each_field(F&& f) { declare_fields(*this, f); }
    template <class F>
    void for_each_field(F&& f) const { declare_fields(*this, f); }

private:
    template <class Self, class F>
    static void declare_fields(Self& p, F&& f) {
        const Scene& scene = p.scene;
        const bool strength = scene.strength, friction = scene.friction, damage = scene.damage;
        const bool self_gravity = scene.self_gravity();
        const FieldOptions& o = p.options;
        const double inf = std::numeric_limits<double>::infinity();
        f(state_field("id", "1"), p.id);
        f(state_field("x", "m"), p.x);
        FieldSpec velocity = evolved_field("v", "m/s", "dv_dt");
        velocity.velocity = true;
        f(velocity, p.v, p.dv_dt);
        f(state_field("m", "kg").allowed(0.0, inf, true), p.m);
        f(evolved_field("rho", "kg/m^3", "drho_dt")
              .allowed(0.0, inf, true).clamped(o.rho_floor, inf).limited("rate:rho", o.rho_floor),
          p.rho, p.drho_dt);
        f(evolved_field("u", "J/kg", "du_dt").limited(o.u_floor > 0.0 ? "rate:u" : nullptr, o.u_floor),
          p.u, p.du_dt);
        f(derived_field("P", "Pa", Sizing::scene, true, true), p.P);
        f(derived_field("cs", "m/s", Sizing::scene, true, true), p.cs);
        if (o.evolve_h) {
            f(evolved_field("h", "m", "dh_dt", Sizing::option).clamped(o.h_min, o.h_max), p.h, p.dh_dt);
        } else {
            f(state_field("h", "m"), p.h);
            f(derived_field("dh_dt", "m/s", Sizing::option, false), p.dh_dt);
        }
        if (damage) {  // D follows D^(1/3) (damage.hpp), limited to a change of C_rate (D^(1/3) + 1)
            f(evolved_field("damage_cbrt", "1", "ddamage_cbrt_dt")
                  .allowed(0.0, 1.0).clamped(0.0, 1.0).limited("rate:damage", 1.0),
              p.damage_cbrt, p.ddamage_cbrt_dt);
            f(derived_field("damage", "1", Sizing::scene, true, true), p.damage);
            f(state_field("flaws_active", "1"), p.flaws_active);
            f(evolved_field("crack_a1", "m", "dcrack_a1_dt", Sizing::option, o.crack_moments), p.crack_a1,
              p.dcrack_a1_dt);
            f(evolved_field("crack_a2", "m^2", "dcrack_a2_dt", Sizing::option, o.crack_moments), p.crack_a2,
              p.dcrack_a2_dt);
        } else {
            f(state_field("damage", "1", Sizing::scene, friction).allowed(0.0, 1.0), p.damage);
        }
        // alpha in [1, alpha_0] (porosity.hpp); a change of at most delta_alpha per step
        f(evolved_field("distention", "1", "ddistention_dt", Sizing::scene, scene.porosity)
              .allowed(1.0, inf).starting(1.0).clamped(1.0, inf).limited_change("rate:alpha", o.delta_alpha),
          p.distention, p.ddistention_dt);
        f(state_field("distention_start", "1", Sizing::option, o.compaction_damage, false)
              .allowed(1.0, inf).starting(1.0),
          p.distention_start);
        f(evolved_field("S", "Pa", "dS_dt", Sizing::scene, strength), p.S, p.dS_dt);
        f(derived_field("c_signal", "m/s", Sizing::scene, strength), p.c_signal);
        f(derived_field("mu_max", "m/s"), p.mu_max);
        f(derived_field("c_neighbours", "m/s", Sizing::option, o.individual_steps), p.c_neighbours);
        f(derived_field("balsara", "1", Sizing::option, o.balsara).starting(1.0), p.balsara);
        f(evolved_field("alpha_visc", "1", "dalpha_visc_dt", Sizing::option, o.alpha_switch)
              .allowed(0.0, inf).clamped(o.alpha_min, o.alpha_max).starting(o.alpha_min),
          p.alpha_visc, p.dalpha_visc_dt);
        // c_i and the shear rate are lagged by one evaluation: part of the state
        f(state_field("grad_norm", "1", Sizing::option, o.grad_norm, false).starting(1.0), p.grad_norm);
        f(state_field("fixed", "1", Sizing::problem, true, false), p.fixed);
        f(state_field("material", "1", Sizing::scene, scene.multi_material), p.material);
        f(state_field("shear_rate", "1/s", Sizing::option, o.shear_rate, false), p.shear_rate);
        f(derived_field("phi", "J/kg", Sizing::scene, self_gravity), p.phi);
        f(FieldSpec{"a_grav", "m/s^2", Sizing::scene, self_gravity, o.gravity_split}, p.a_grav);
        f(FieldSpec{"zeta", "m/s^2", Sizing::option, self_gravity && o.gravity_h_terms, o.gravity_split}, p.zeta);
    }

public:
    // Calls f(spec, field) for every array, rates included (the view of reordering, the
    // memory count and the guard, which treat a rate as one more field).
    template <class F>
    void for_each_array(F&& f) { arrays_of(*this, f); }
    template <class F>
    void for_each_array(F&& f) const { arrays_of(*this, f); }

    // Sizes every field the scene and the options (configure()) use; `fixed` is the
    // problem's. Fields left off stay empty.
    void resize(std::size_t n);

    // Takes the run options, and sizes (or frees) the fields they switch.
    void configure(const FieldOptions& o);

    // Permutes every field so that particle order[k] moves to slot k.
    void reorder(const std::vector<int>& order);

    double bytes_per_particle();

private:
    template <class Self, class F>
    static void arrays_of(Self& p, F& f) {
        p.for_each_field([&](const FieldSpec& s, auto& q, auto&... rate) {
            f(s, q);
            (f(derived_field(s.rate_name, "per s", s.sizing, s.on && s.evolved), rate), ...);
        });
    }
    static FieldSpec evolved_field(const char* name, const char* unit, const char* rate_name,
                                   Sizing sizing = Sizing::scene, bool on = true) {
        FieldSpec s = state_field(name, unit, sizing, on);
        s.rate_name = rate_name;
        s.evolved = on;
        return s;
    }
    template <class T>
    static T zero_of(const std::vector<T>&) {
        if constexpr (std::is_arithmetic_v<T>) return T(0);
        else return T::Zero();
    }
    // A scalar starts at its declared value (the Balsara factor and c_i at 1: no limiting,
    // the plain gradient; the distention at 1: compact; the switch's alpha at alpha_min).
    template <class T>
    static T initial_value(const FieldSpec& s, const std::vector<T>& field) {
        if constexpr (std::is_same_v<T, double>) return s.start;
        else return zero_of(field);
    }
};

// The members that walk every field, defined out of the class: compiled once per dimension
// into the library (src/core/particles.cpp), not in every file that holds particles.
template <int Dim>
void Particles<Dim>::resize(std::size_t n) {
    for_each_array([&](const FieldSpec& s, auto& field) {
        if (s.sizing != Sizing::problem && s.on) field.assign(n, initial_value(s, field));
    });
    for (std::size_t i = 0; i < n; ++i) id[i] = static_cast<long>(i);
}

template <int Dim>
void Particles<Dim>::configure(const FieldOptions& o) {
    options = o;
    const std::size_t n = size();
    for_each_array([&](const FieldSpec& s, auto& field) {
        if (s.sizing != Sizing::option) return;
        if (!s.on) {
            field.clear();
            field.shrink_to_fit();
        } else if (field.size() != n) {
            field.assign(n, initial_value(s, field));
        }
    });
}

template <int Dim>
void Particles<Dim>::reorder(const std::vector<int>& order) {
    for_each_array([&](const FieldSpec&, auto& field) {
        if (field.empty()) return;
        auto sorted = field;
        for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = field[order[k]];
        field.swap(sorted);
    });
}

template <int Dim>
double Particles<Dim>::bytes_per_particle() {
    std::size_t bytes = 0;
    for_each_array([&](const FieldSpec&, auto& field) {
        bytes += field.size() * sizeof(typename std::decay_t<decltype(field)>::value_type);
    });
    return size() ? (static_cast<double>(bytes) + flaws.bytes()) / static_cast<double>(size()) : 0.0;
}

extern template struct Particles<1>;
extern template struct Particles<2>;
extern template struct Particles<3>;

}  // namespace shatter
