// sedov.hpp -- the Sedov-Taylor point-blast similarity solution for a uniform, cold
// ideal gas in planar (nu = 1), cylindrical (nu = 2) and spherical (nu = 3) geometry.
//
// Closed parametric form (Sedov 1959; Kamm & Timmes 2007, LA-UR-07-2849, "standard"
// case, uniform density w = 0), for 1 < gamma, gamma != 2. With j = nu:
//   a = (j+2)(g+1)/4, b = (g+1)/(g-1), c = (j+2) g/2, e = (2 + j(g-1))/2,
//   d = (j+2)(g+1) / ((j+2)(g+1) - 2(2 + j(g-1)))
//   alpha0 = 2/(j+2), alpha2 = -(g-1)/(2(g-1)+j), alpha3 = j/(2(g-1)+j),
//   alpha1 = (j+2) g/(2+j(g-1)) [2 j(2-g)/(g (j+2)^2) - alpha2],
//   alpha4 = (j+2) alpha1 / (2-g), alpha5 = -2/(2-g)
//   x1 = a V, x2 = b(cV - 1), x3 = d(1 - eV), x4 = b(1 - cV/g),  V in (1/c, 4/((j+2)(g+1))]
//   lambda = r/R   = x1^-alpha0 x2^-alpha2 x3^-alpha1
//   u/u2           = x1 lambda
//   rho/rho2       = x2^alpha3 x3^alpha4 x4^alpha5
//   p/p2           = x1^(2 alpha0) ... written as  x1^(alpha0 j) x3^(alpha4 - 2 alpha1) x4^(1 + alpha5)
// with the post-shock values rho2 = rho0 (g+1)/(g-1), u2 = 2 Rdot/(g+1),
// p2 = 2 rho0 Rdot^2/(g+1), Rdot = 2R/((j+2) t). The parameter used here is s = x2 in
// (0, 1] (x2 = 1 at the shock), which resolves the centre, where V -> 1/c, in double
// precision.
// Energy: E = alpha rho0 R^(j+2) / t^2, i.e. R = xi0 (E t^2/rho0)^(1/(j+2)), xi0 = alpha^(-1/(j+2)),
//   alpha = sigma_j 8 I / ((g^2 - 1)(j+2)^2),  I = int_0^1 (rho/rho2 (u/u2)^2 + p/p2) lambda^(j-1) dlambda,
//   sigma_j = 2 (planar: both sides of the slab), 2 pi, 4 pi;  I by GSL QAGS in s.
// Points are located (lambda -> s) by GSL's Brent solver on ln lambda(ln s).
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/errors.hpp"
#include "compare/riemann.hpp"
#include "core/roots.hpp"

namespace shatter {

class SedovSolution {
public:
    SedovSolution(int nu, double gamma) : j_(nu), g_(gamma) {
        if (nu < 1 || nu > 3) throw InputError("Sedov solution: nu must be 1, 2 or 3");
        if (!(gamma > 1.0) || std::abs(gamma - 2.0) < 1e-9) {
            throw InputError("Sedov solution: needs gamma > 1 and gamma != 2 (singular case)");
        }
        const double j = nu, g = gamma;
        a_ = (j + 2) * (g + 1) / 4;
        b_ = (g + 1) / (g - 1);
        c_ = (j + 2) * g / 2;
        e_ = (2 + j * (g - 1)) / 2;
        d_ = (j + 2) * (g + 1) / ((j + 2) * (g + 1) - 2 * (2 + j * (g - 1)));
        alpha0_ = 2 / (j + 2);
        alpha2_ = -(g - 1) / (2 * (g - 1) + j);
        alpha1_ = (j + 2) * g / (2 + j * (g - 1)) * (2 * j * (2 - g) / (g * (j + 2) * (j + 2)) - alpha2_);
        alpha3_ = j / (2 * (g - 1) + j);
        alpha4_ = (j + 2) * alpha1_ / (2 - g);
        alpha5_ = -2 / (2 - g);
        energy_constant_ = compute_energy_constant();
    }

    double alpha() const { return energy_constant_; }
    double xi0() const { return std::pow(energy_constant_, -1.0 / (j_ + 2)); }
    double shock_radius(double E, double rho0, double t) const {
        return xi0() * std::pow(E * t * t / rho0, 1.0 / (j_ + 2));
    }

    // Values relative to the post-shock state, at lambda = r/R (1 outside the shock
    // means: rho = rho0, u = p = 0; see state()).
    struct Scaled {
        double lambda, rho, u, p;  // lambda, rho/rho2, u/u2, p/p2
    };
    Scaled scaled(double lambda) const {
        if (!(lambda > 0.0 && lambda <= 1.0)) throw std::domain_error("Sedov: lambda must be in (0, 1]");
        return at(s_of_lambda(lambda));
    }

    // The dimensional state at radius r and time t of a blast of energy E in rho0.
    GasState state(double r, double t, double E, double rho0) const {
        const double R = shock_radius(E, rho0, t);
        if (r >= R) return {rho0, 0.0, 0.0};
        const double Rdot = 2.0 * R / ((j_ + 2) * t);
        const double rho2 = rho0 * (g_ + 1) / (g_ - 1), u2 = 2 * Rdot / (g_ + 1);
        const double p2 = 2 * rho0 * Rdot * Rdot / (g_ + 1);
        if (r <= 0.0) {
            const Scaled centre = at(1e-300);
            return {rho2 * centre.rho, 0.0, p2 * centre.p};
        }
        const Scaled z = scaled(r / R);
        return {rho2 * z.rho, u2 * z.u, p2 * z.p};
    }

private:
    // Everything at parameter s = x2 in (0, 1].
    Scaled at(double s) const {
        const double V = (1.0 + s / b_) / c_;
        const double x1 = a_ * V, x2 = s, x3 = d_ * (1.0 - e_ * V), x4 = b_ * (1.0 - c_ * V / g_);
        const double lambda = std::pow(x1, -alpha0_) * std::pow(x2, -alpha2_) * std::pow(x3, -alpha1_);
        const double rho = std::pow(x2, alpha3_) * std::pow(x3, alpha4_) * std::pow(x4, alpha5_);
        const double p = std::pow(x1, alpha0_ * j_) * std::pow(x3, alpha4_ - 2.0 * alpha1_) *
                         std::pow(x4, 1.0 + alpha5_);
        return {lambda, rho, x1 * lambda, p};
    }

    double log_lambda(double log_s) const { return std::log(at(std::exp(log_s)).lambda); }

    double s_of_lambda(double lambda) const {
        if (lambda == 1.0) return 1.0;
        const double target = std::log(lambda);
        const auto f = [this, target](double log_s) { return log_lambda(log_s) - target; };
        const double lo = std::log(1e-300);
        if (f(lo) > 0.0) return 1e-300;  // closer to the centre than resolvable
        const double log_s = brent_root(f, lo, 0.0, 1e-15, 1e-14, "Sedov (lambda -> s)");
        return std::exp(log_s);
    }

    // Integrand of I in s: (rho f^2 + p) lambda^(j-1) dlambda/ds.
    double energy_integrand(double s) const {
        const Scaled z = at(s);
        const double V = (1.0 + s / b_) / c_;
        const double x1 = a_ * V, x3 = d_ * (1.0 - e_ * V);
        const double dlnlambda_dV = -alpha0_ * a_ / x1 + alpha1_ * d_ * e_ / x3;
        const double dlambda_ds = z.lambda * (dlnlambda_dV / (b_ * c_) - alpha2_ / s);
        return (z.rho * z.u * z.u + z.p) * std::pow(z.lambda, j_ - 1) * dlambda_ds;
    }

    double compute_energy_constant() const {
        gsl_function F;
        F.function = [](double s, void* self) {
            return static_cast<const SedovSolution*>(self)->energy_integrand(s);
        };
        F.params = const_cast<SedovSolution*>(this);
        gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
        double I = 0.0, error = 0.0;
        gsl_error_handler_t* old = gsl_set_error_handler_off();
        const int status = gsl_integration_qags(&F, 0.0, 1.0, 0.0, 1e-12, 1000, w, &I, &error);
        gsl_set_error_handler(old);
        gsl_integration_workspace_free(w);
        if (status != GSL_SUCCESS && error > 1e-9 * std::abs(I)) {
            throw std::runtime_error("Sedov: energy integral did not converge");
        }
        const double sigma = j_ == 1 ? 2.0 : j_ == 2 ? 2.0 * std::numbers::pi : 4.0 * std::numbers::pi;
        return sigma * 8.0 * I / ((g_ * g_ - 1.0) * (j_ + 2) * (j_ + 2));
    }

    int j_;
    double g_;
    double a_, b_, c_, d_, e_;
    double alpha0_, alpha1_, alpha2_, alpha3_, alpha4_, alpha5_;
    double energy_constant_;
};

}  // namespace shatter
