// hugoniot.hpp -- the shocked state of a solid in uniaxial strain (a planar impact), from
// the Rankine-Hugoniot jump conditions with any EOS P(rho, u) and a yield strength.
//
// A steady shock of speed U (relative to the material ahead) into material at rest, at
// zero stress, with density rho0 and u = 0, leaves it moving at the particle speed u_p:
//   mass      rho0 U = rho (U - u_p)                  ->  U = u_p rho / (rho - rho0)
//   momentum  -sigma_xx = rho0 U u_p                   (sigma = -P I + S, compression < 0)
//   energy    u = u_p^2 / 2                            (the shock's work, from zero stress)
// At yield in uniaxial strain S = diag(s, -s/2, -s/2) with sqrt(J2) = (sqrt 3 / 2)|s| = Y,
// so -sigma_xx = P(rho, u) + (2/sqrt 3) Y(P, u), with Y the strength of the material at
// the shocked state (the sqrt(J2) measure of strength.hpp): von Mises with melt
// softening, or any Y(P, u) the caller gives (a pressure-dependent one). Given u_p, this
// is one equation for rho, solved by GSL's Brent method between rho0 and the limit of the
// EOS. Valid for an overdriven shock, U above the longitudinal speed c_L, where no
// elastic precursor runs ahead (the caller checks it).
// A symmetric impact at speed v (equal plates) has u_p = v/2 on each side.
#pragma once

#include <algorithm>
#include <cmath>

#include "roots.hpp"
#include "strength.hpp"

namespace shatter {

struct ShockedState {
    double rho;        // [kg/m^3]
    double u;          // specific internal energy [J/kg]
    double P;          // pressure [Pa]
    double sigma_xx;   // normal stress along the shock [Pa], < 0
    double U;          // shock speed relative to the material ahead [m/s]
};

// yield(P, u): the strength Y [Pa] (the sqrt(J2) measure) at pressure P and energy u.
template <class Eos, class Yield>
ShockedState hugoniot_state(const Eos& eos, double rho0, double u_p, Yield&& yield) {
    const double u = 0.5 * u_p * u_p;
    const auto momentum_balance = [&](double rho) {
        const double P = eos.pressure(rho, u);
        return P + 2.0 / std::sqrt(3.0) * yield(P, u) - rho0 * u_p * u_p * rho / (rho - rho0);
    };
    // -sigma_xx grows with rho while the right-hand side falls from +inf at rho0: one crossing.
    double hi = 1.5 * rho0;
    while (momentum_balance(hi) < 0.0 && hi < 100.0 * rho0) hi *= 1.5;
    const double rho = brent_root(momentum_balance, rho0 * (1.0 + 1e-9), hi, 0.0, 1e-13, "hugoniot");
    ShockedState s;
    s.rho = rho;
    s.u = u;
    s.P = eos.pressure(rho, u);
    s.sigma_xx = -(s.P + 2.0 / std::sqrt(3.0) * yield(s.P, u));
    s.U = u_p * rho / (rho - rho0);
    return s;
}

// von Mises: Y = Y0 max(0, 1 - u/u_melt), written out here (not taken from strength.hpp),
// so that the comparison also checks the code's yield strength.
template <class Eos>
ShockedState von_mises_hugoniot_state(const Eos& eos, double rho0, double u_p, const StrengthParameters& strength) {
    return hugoniot_state(eos, rho0, u_p, [&](double, double u) {
        return strength.Y0 * std::max(0.0, 1.0 - u / strength.u_melt);
    });
}

}  // namespace shatter
