// eos.hpp -- equations of state P(rho, u) and sound speeds c(rho, u).
//
// Interface of every EOS form (IdealGas, Murnaghan, Tillotson; a material holds one as an
// Eos, the run-time choice at the end of this file, material.hpp; a porous material its
// matrix's, with a crush curve, porosity.hpp Porous, whose evaluate() also takes the
// distention):
//   double pressure(double rho, double u) const;       // [Pa]
//   double sound_speed(double rho, double u) const;    // [m/s]
//   void   evaluate(double rho, double u, double& P, double& cs) const;  // both at once
//   static constexpr const char* name;
//   State state(double rho, double u) const;           // {P, dP/drho, dP/du}: the matrix of
//                                                      // a porous solid (Murnaghan, Tillotson)
// Inputs: density rho [kg/m^3], specific internal energy u [J/kg].
//
// Murnaghan: P = K/n ((rho/rho0)^n - 1) (n = 1: linear), for the elastic tests.
//
// IdealGas:  P = (gamma - 1) rho u,  c = sqrt(gamma (gamma - 1) u).
//   Parameter gamma > 1 [1]. A negative u gives a NaN sound speed, which the run's
//   non-finite guard reports (the integrator must not silently clip it).
//
// Tillotson (Tillotson 1962; Melosh 1989 App. II; Benz & Asphaug 1999 eqs. 6-8):
//   eta = rho/rho0, mu = eta - 1, z = rho0/rho - 1, omega = u/(E0 eta^2) + 1
//   compressed   P_c = (a + b/omega) rho u + A mu + B mu^2
//   expanded     P_e = a rho u + [b rho u/omega + A mu exp(-beta z)] exp(-alpha z^2)
//   regions      rho >= rho0, or u <= Eiv              -> P_c (cold expanded: tension)
//                rho <  rho0 and u >= Ecv               -> P_e
//                rho <  rho0 and Eiv < u < Ecv          -> ((u-Eiv) P_e + (Ecv-u) P_c)/(Ecv-Eiv)
//   The blend makes P continuous in u; at rho = rho0 (mu = z = 0) P_c = P_e, so P is
//   continuous in rho as well.
//   Sound speed from the thermodynamic identity (adiabatic: du = P/rho^2 drho)
//       c^2 = dP/drho|_u + P/rho^2 dP/du|_rho,
//   with the partial derivatives of each branch written out below, and floored at
//   c_min = cs_floor_fraction * sqrt(A/rho0) (default 0.01), because c^2 -> 0 or < 0 in
//   strongly expanded or tensile states where the formula stops being a wave speed; the
//   floor keeps the artificial viscosity and the Courant step finite there.
//   Valid for u >= 0; omega -> 0 (u -> -E0 eta^2) is outside the form.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

#include "core/errors.hpp"
#include "eos/materials.hpp"

namespace shatter {

class IdealGas {
public:
    static constexpr const char* name = "ideal_gas";
    explicit IdealGas(double gamma = 5.0 / 3.0) : gamma_(gamma) {
        if (!(gamma > 1.0)) throw InputError("ideal gas needs gamma > 1");
    }
    double gamma() const { return gamma_; }
    double pressure(double rho, double u) const { return (gamma_ - 1.0) * rho * u; }
    double sound_speed(double, double u) const { return std::sqrt(gamma_ * (gamma_ - 1.0) * u); }
    void evaluate(double rho, double u, double& P, double& cs) const {
        P = pressure(rho, u);
        cs = sound_speed(rho, u);
    }
    // u from P: for setting up a state given in pressure.
    double internal_energy(double rho, double P) const { return P / ((gamma_ - 1.0) * rho); }
    // P and its partial derivatives (the matrix of a porous material, porosity.hpp eq. P4).
    struct State {
        double P, dP_drho, dP_du;
    };
    State state(double rho, double u) const { return {pressure(rho, u), (gamma_ - 1.0) * u, (gamma_ - 1.0) * rho}; }

private:
    double gamma_;
};

// Murnaghan (1944) solid: P = K/n ((rho/rho0)^n - 1), c^2 = dP/drho = (K/rho0) (rho/rho0)^(n-1);
// n = 1 is the linear form P = K (rho/rho0 - 1). No dependence on u (a cold solid, for the
// elastic tests). Parameters: rho0 [kg/m^3], bulk modulus K [Pa], n [1] (>= 1).
class Murnaghan {
public:
    static constexpr const char* name = "murnaghan";
    Murnaghan(double rho0, double K, double n = 1.0) : rho0_(rho0), K_(K), n_(n) {
        if (!(rho0 > 0.0 && K > 0.0 && n >= 1.0)) {
            throw InputError("Murnaghan EOS needs rho0 > 0, K > 0 and n >= 1");
        }
    }
    double rho0() const { return rho0_; }
    double bulk_modulus() const { return K_; }
    double pressure(double rho, double) const { return K_ / n_ * (std::pow(rho / rho0_, n_) - 1.0); }
    double sound_speed(double rho, double) const {
        return std::sqrt(K_ / rho0_ * std::pow(rho / rho0_, n_ - 1.0));
    }
    void evaluate(double rho, double u, double& P, double& cs) const {
        P = pressure(rho, u);
        cs = sound_speed(rho, u);
    }
    // P and its partial derivatives (the matrix of a porous solid, porosity.hpp eq. P4).
    struct State {
        double P, dP_drho, dP_du;
    };
    State state(double rho, double u) const {
        const double c = sound_speed(rho, u);
        return {pressure(rho, u), c * c, 0.0};
    }

private:
    double rho0_, K_, n_;
};

class Tillotson {
public:
    static constexpr const char* name = "tillotson";
    explicit Tillotson(const TillotsonMaterial& material, double cs_floor_fraction = 0.01)
        : m_(material), cs_min_(cs_floor_fraction * std::sqrt(material.A / material.rho0)) {}

    const TillotsonMaterial& material() const { return m_; }
    double cs_min() const { return cs_min_; }

    // Pressure and its partial derivatives at (rho, u): the one place the regions are chosen.
    struct State {
        double P, dP_drho, dP_du;
    };
    State state(double rho, double u) const {
        if (rho >= m_.rho0 || u <= m_.Eiv) return compressed(rho, u);
        if (u >= m_.Ecv) return expanded(rho, u);
        const State c = compressed(rho, u), e = expanded(rho, u);
        const double w = (u - m_.Eiv) / (m_.Ecv - m_.Eiv);  // weight of the expanded branch
        return {w * e.P + (1.0 - w) * c.P, w * e.dP_drho + (1.0 - w) * c.dP_drho,
                w * e.dP_du + (1.0 - w) * c.dP_du + (e.P - c.P) / (m_.Ecv - m_.Eiv)};
    }

    double pressure(double rho, double u) const { return state(rho, u).P; }
    double sound_speed(double rho, double u) const {
        return sound_speed_from(state(rho, u), rho);
    }
    void evaluate(double rho, double u, double& P, double& cs) const {
        const State s = state(rho, u);
        P = s.P;
        cs = sound_speed_from(s, rho);
    }
    // The formula without the floor, for tests and for reading the EOS.
    double sound_speed_squared_unfloored(double rho, double u) const {
        const State s = state(rho, u);
        return s.dP_drho + s.P / (rho * rho) * s.dP_du;
    }

    // Compressed (and cold expanded) branch P_c with its derivatives.
    State compressed(double rho, double u) const {
        const double eta = rho / m_.rho0, mu = eta - 1.0;
        const double omega = u / (m_.E0 * eta * eta) + 1.0;
        const double domega_du = 1.0 / (m_.E0 * eta * eta);
        const double domega_drho = -2.0 * (omega - 1.0) / rho;
        const double g = m_.a + m_.b / omega;  // Grueneisen-like factor
        const double P = g * rho * u + m_.A * mu + m_.B * mu * mu;
        const double dg_domega = -m_.b / (omega * omega);
        const double dP_drho = g * u + dg_domega * domega_drho * rho * u +
                               (m_.A + 2.0 * m_.B * mu) / m_.rho0;
        const double dP_du = g * rho + dg_domega * domega_du * rho * u;
        return {P, dP_drho, dP_du};
    }

    // Expanded (hot) branch P_e with its derivatives.
    State expanded(double rho, double u) const {
        const double eta = rho / m_.rho0, mu = eta - 1.0, z = 1.0 / eta - 1.0;
        const double dz_drho = -m_.rho0 / (rho * rho);
        const double omega = u / (m_.E0 * eta * eta) + 1.0;
        const double domega_du = 1.0 / (m_.E0 * eta * eta);
        const double domega_drho = -2.0 * (omega - 1.0) / rho;
        const double decay_alpha = std::exp(-m_.alpha * z * z);
        const double decay_beta = std::exp(-m_.beta * z);
        const double thermal = m_.b * rho * u / omega;   // b rho u / omega
        const double cold = m_.A * mu * decay_beta;      // A mu exp(-beta z)
        const double bracket = thermal + cold;
        const double P = m_.a * rho * u + bracket * decay_alpha;

        const double dthermal_drho = m_.b * u / omega - thermal / omega * domega_drho;
        const double dcold_drho = m_.A / m_.rho0 * decay_beta - m_.beta * dz_drho * cold;
        const double ddecay_alpha_drho = -2.0 * m_.alpha * z * dz_drho * decay_alpha;
        const double dP_drho = m_.a * u + (dthermal_drho + dcold_drho) * decay_alpha +
                               bracket * ddecay_alpha_drho;
        const double dthermal_du = m_.b * rho / omega - thermal / omega * domega_du;
        const double dP_du = m_.a * rho + dthermal_du * decay_alpha;
        return {P, dP_drho, dP_du};
    }

private:
    double sound_speed_from(const State& s, double rho) const {
        const double c2 = s.dP_drho + s.P / (rho * rho) * s.dP_du;
        return std::max(std::sqrt(std::max(c2, 0.0)), cs_min_);
    }

    TillotsonMaterial m_;
    double cs_min_;
};

// The EOS of a material, chosen at run time: one of the forms above (a per-particle branch,
// outside the pair loop), and optionally without tension.
// A fluid that cannot pull (without_tension): the EOS with its tension cut, P -> max(P, 0)
// (the sound speed kept). Fully damaged rock without friction is such a fluid (Benz &
// Asphaug 1994 sec. 3.3: a damaged particle carries (1 - D) P in tension, 0 at D = 1); the
// hydrodynamic target of the disruption (problems/disruption.cpp) is made of it, so that a
// scene without strength still has rubble, not a liquid that holds together in tension.
class Eos {
public:
    using Form = std::variant<IdealGas, Murnaghan, Tillotson>;
    Eos(IdealGas e) : form_(e) {}
    Eos(Murnaghan e) : form_(e) {}
    Eos(Tillotson e) : form_(std::move(e)) {}

    const char* name() const {
        if (no_tension_) return "no_tension";
        return std::visit([](const auto& e) { return std::decay_t<decltype(e)>::name; }, form_);
    }
    bool no_tension() const { return no_tension_; }
    // The form, where it is that one (nullptr otherwise); tillotson() refuses another.
    template <class Form>
    const Form* as() const { return std::get_if<Form>(&form_); }
    const Tillotson& tillotson() const {
        if (const Tillotson* t = as<Tillotson>()) return *t;
        throw InputError(std::string("a Tillotson EOS was expected, not ") + name());
    }

    double pressure(double rho, double u) const {
        const double P = std::visit([&](const auto& e) { return e.pressure(rho, u); }, form_);
        return no_tension_ ? std::max(P, 0.0) : P;
    }
    double sound_speed(double rho, double u) const {
        return std::visit([&](const auto& e) { return e.sound_speed(rho, u); }, form_);
    }
    void evaluate(double rho, double u, double& P, double& cs) const {
        std::visit([&](const auto& e) { e.evaluate(rho, u, P, cs); }, form_);
        if (no_tension_) P = std::max(P, 0.0);
    }
    // P and its partial derivatives (the form's, tension kept): the matrix of a porous material.
    Tillotson::State state(double rho, double u) const {
        return std::visit([&](const auto& e) {
            const auto s = e.state(rho, u);
            return Tillotson::State{s.P, s.dP_drho, s.dP_du};
        }, form_);
    }
    // The same EOS with its tension cut.
    Eos without_tension() const {
        Eos e = *this;
        e.no_tension_ = true;
        return e;
    }

private:
    Form form_;
    bool no_tension_ = false;
};

// A fluid that cannot pull: `eos` with P -> max(P, 0).
inline Eos without_tension(const Eos& eos) { return eos.without_tension(); }

}  // namespace shatter
