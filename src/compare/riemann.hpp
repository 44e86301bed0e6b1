// riemann.hpp -- exact solution of the Riemann problem for two ideal-gas states
// (Toro 2009, "Riemann Solvers and Numerical Methods for Fluid Dynamics", ch. 4).
//
// Star pressure p* is the root of f(p) = f_L(p) + f_R(p) + (u_R - u_L) = 0 (Toro eq. 4.5),
//   f_K(p) = (p - p_K) sqrt(A_K / (p + B_K)),                     p > p_K (shock)
//          = 2 c_K/(gamma_K - 1) [(p/p_K)^((gamma_K-1)/(2 gamma_K)) - 1],  p <= p_K (rarefaction)
//   A_K = 2/((gamma_K+1) rho_K), B_K = (gamma_K-1)/(gamma_K+1) p_K   (Toro eq. 4.8),
// found with GSL's Brent solver on a bracket (f is monotone increasing), to 1e-15
// relative. u* = (u_L + u_R)/2 + (f_R(p*) - f_L(p*))/2. The solution is sampled in the
// self-similar variable xi = (x - x0)/t (Toro sec. 4.5). Each side keeps its own gamma.
// A pair of states that would open a vacuum (Toro eq. 4.40) is refused with InputError.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"
#include "core/roots.hpp"

namespace shatter {

struct GasState {
    double rho;  // [kg/m^3]
    double u;    // velocity [m/s]
    double p;    // [Pa]
};

class RiemannSolution {
public:
    RiemannSolution(GasState left, GasState right, double gamma_left, double gamma_right)
        : L_(left), R_(right), gL_(gamma_left), gR_(gamma_right) {
        if (!(L_.rho > 0 && R_.rho > 0 && L_.p > 0 && R_.p > 0 && gL_ > 1 && gR_ > 1)) {
            throw InputError("Riemann problem needs rho > 0, p > 0 and gamma > 1 on both sides");
        }
        cL_ = std::sqrt(gL_ * L_.p / L_.rho);
        cR_ = std::sqrt(gR_ * R_.p / R_.rho);
        if (2.0 * cL_ / (gL_ - 1.0) + 2.0 * cR_ / (gR_ - 1.0) <= R_.u - L_.u) {
            throw InputError("these Riemann states generate a vacuum, which is not supported");
        }
        solve_star_state();
    }

    double p_star() const { return p_star_; }
    double u_star() const { return u_star_; }
    double rho_star_left() const { return rho_star(L_, gL_); }
    double rho_star_right() const { return rho_star(R_, gR_); }

    // The state at xi = (x - x0)/t.
    GasState sample(double xi) const {
        if (xi <= u_star_) return sample_side(xi, L_, gL_, cL_, -1.0);
        return sample_side(xi, R_, gR_, cR_, +1.0);
    }

    // Speed of the wave front that bounds the fan or is the shock, on side sign (-1 L, +1 R).
    double shock_or_head_speed(double sign) const {
        const GasState& K = sign < 0 ? L_ : R_;
        const double g = sign < 0 ? gL_ : gR_, c = sign < 0 ? cL_ : cR_;
        if (p_star_ > K.p) return K.u + sign * c * std::sqrt((g + 1) / (2 * g) * p_star_ / K.p + (g - 1) / (2 * g));
        return K.u + sign * c;
    }

private:
    static double pressure_function(double p, const GasState& K, double g, double c) {
        if (p > K.p) {
            const double A = 2.0 / ((g + 1.0) * K.rho), B = (g - 1.0) / (g + 1.0) * K.p;
            return (p - K.p) * std::sqrt(A / (p + B));
        }
        return 2.0 * c / (g - 1.0) * (std::pow(p / K.p, (g - 1.0) / (2.0 * g)) - 1.0);
    }

    double star_function(double p) const {
        return pressure_function(p, L_, gL_, cL_) + pressure_function(p, R_, gR_, cR_) + (R_.u - L_.u);
    }

    void solve_star_state() {
        const double lo = 1e-14 * std::min(L_.p, R_.p);
        double hi = std::max(L_.p, R_.p);
        while (star_function(hi) < 0.0) hi *= 2.0;
        p_star_ = brent_root([this](double p) { return star_function(p); }, lo, hi, 0.0, 1e-15,
                             "Riemann solver (p*)");
        u_star_ = 0.5 * (L_.u + R_.u) +
                  0.5 * (pressure_function(p_star_, R_, gR_, cR_) - pressure_function(p_star_, L_, gL_, cL_));
    }

    double rho_star(const GasState& K, double g) const {
        const double ratio = p_star_ / K.p;
        if (p_star_ > K.p) {  // Rankine-Hugoniot (Toro eq. 4.50)
            const double q = (g - 1.0) / (g + 1.0);
            return K.rho * (ratio + q) / (q * ratio + 1.0);
        }
        return K.rho * std::pow(ratio, 1.0 / g);  // isentrope (Toro eq. 4.53)
    }

    // Toro sec. 4.5 for one side; sign = -1 for the left, +1 for the right wave.
    GasState sample_side(double xi, const GasState& K, double g, double c, double sign) const {
        const double ratio = p_star_ / K.p;
        const GasState star{rho_star(K, g), u_star_, p_star_};
        if (p_star_ > K.p) {  // shock
            const double S = K.u + sign * c * std::sqrt((g + 1) / (2 * g) * ratio + (g - 1) / (2 * g));
            return sign * (xi - S) >= 0.0 ? K : star;
        }
        const double head = K.u + sign * c;                                  // rarefaction head
        const double tail = u_star_ + sign * c * std::pow(ratio, (g - 1) / (2 * g));
        if (sign * (xi - head) >= 0.0) return K;
        if (sign * (xi - tail) <= 0.0) return star;
        const double cf = 2.0 / (g + 1.0) * (c - sign * 0.5 * (g - 1.0) * (K.u - xi));  // inside the fan
        const double uf = 2.0 / (g + 1.0) * (-sign * c + 0.5 * (g - 1.0) * K.u + xi);
        return {K.rho * std::pow(cf / c, 2.0 / (g - 1.0)), uf,
                K.p * std::pow(cf / c, 2.0 * g / (g - 1.0))};
    }

    GasState L_, R_;
    double gL_, gR_, cL_, cR_;
    double p_star_ = 0.0, u_star_ = 0.0;
};

}  // namespace shatter
