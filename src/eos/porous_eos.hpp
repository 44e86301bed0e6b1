// porous_eos.hpp -- the EOS of a porous material: its matrix EOS and its crush curve
// (P-alpha; the equations P1-P7 and their parameters are porosity.hpp's, the module that
// evolves the distention). Here: the crush curve alpha(P) (P2, P3) with alpha_e found once,
// the distention rate of one particle (P4), the sound speed (P5), and Porous, the EOS every
// material holds (material.hpp): the P-alpha pressure (P1) and the return to the curve (P7).
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_interp.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "eos/eos.hpp"
#include "core/errors.hpp"
#include "core/roots.hpp"

namespace shatter {

enum class CrushForm { quadratic, steep };

struct PorosityParameters {
    CrushForm form = CrushForm::quadratic;
    double alpha_0 = 1.0;     // initial distention [1]
    double P_e = 0.0;         // elastic limit [Pa]
    double P_s = 0.0;         // pressure of full compaction [Pa]
    double c_solid = 0.0;     // c_s, sound speed of the matrix [m/s]
    double c_elastic = 0.0;   // c_e, elastic wave speed of the uncrushed porous solid [m/s]
    double rho_solid = 0.0;   // rho_s0, matrix reference density [kg/m^3]
    // steep form only (Jutzi et al. 2009)
    double P_t = 0.0, alpha_E = 1.0, alpha_t = 1.0, n1 = 1.0, n2 = 1.0;
};

// The parameters this module owns: their registration and reading (porosity.cpp).
class Parameters;

// The crush curve of a porous problem (porosity.hpp eqs. P2, P3), its defaults `d`; alpha_0
// and the matrix density are the problem's.
void add_crush_curve_parameters(Parameters& par, const PorosityParameters& d);

PorosityParameters read_crush_curve(const Parameters& par, double alpha_0, double rho_solid);

// Damage from compaction (P8) on or off, for a porous problem with damage.
void add_compaction_damage_parameter(Parameters& par);
bool read_compaction_damage(const Parameters& par);

// The crush curve of one porous material, with alpha_e found once from (P2).
class CrushCurve {
public:
    CrushCurve() = default;
    explicit CrushCurve(const PorosityParameters& q) : q_(q) {
        check();
        tabulate_elastic_branch();
    }
    const PorosityParameters& parameters() const { return q_; }
    double alpha_e() const { return alpha_e_; }

    // H of (P2): the bulk wave speed over the matrix speed at distention alpha.
    double speed_ratio(double alpha) const {
        if (!(q_.alpha_0 > 1.0)) return 1.0;
        return 1.0 + (alpha - 1.0) * (q_.c_elastic - q_.c_solid) / (q_.c_solid * (q_.alpha_0 - 1.0));
    }
    // (P2): dalpha/dP on the elastic branch [1/Pa].
    double elastic_slope(double alpha) const {
        const double H = speed_ratio(alpha);
        return alpha * alpha / (q_.rho_solid * q_.c_solid * q_.c_solid) * (1.0 - 1.0 / (H * H));
    }
    // f of (P3) and its derivative df/dP, for P_e <= P <= P_s.
    double shape(double P) const {
        const double s = (q_.P_s - P) / (q_.P_s - q_.P_e);
        if (q_.form == CrushForm::quadratic) return s * s;
        const double t = P < q_.P_t ? std::pow((q_.P_t - P) / (q_.P_t - q_.P_e), q_.n1) : 0.0;
        return ((q_.alpha_E - q_.alpha_t) * t + (q_.alpha_t - 1.0) * std::pow(s, q_.n2)) / (q_.alpha_E - 1.0);
    }
    double shape_slope(double P) const {
        const double s = (q_.P_s - P) / (q_.P_s - q_.P_e);
        if (q_.form == CrushForm::quadratic) return -2.0 * s / (q_.P_s - q_.P_e);
        const double dt = P < q_.P_t ? -q_.n1 * std::pow((q_.P_t - P) / (q_.P_t - q_.P_e), q_.n1 - 1.0) /
                                           (q_.P_t - q_.P_e)
                                     : 0.0;
        const double ds = -q_.n2 * std::pow(s, q_.n2 - 1.0) / (q_.P_s - q_.P_e);
        return ((q_.alpha_E - q_.alpha_t) * dt + (q_.alpha_t - 1.0) * ds) / (q_.alpha_E - 1.0);
    }
    // (P3): the plastic branch alpha(P) (alpha_e below P_e, 1 above P_s) and its slope.
    double plastic_distention(double P) const {
        if (P <= q_.P_e) return alpha_e_;
        if (P >= q_.P_s) return 1.0;
        return 1.0 + (alpha_e_ - 1.0) * shape(P);
    }
    double plastic_slope(double P) const {
        if (P < q_.P_e || P >= q_.P_s) return 0.0;
        return (alpha_e_ - 1.0) * shape_slope(P);
    }
    // The whole curve alpha(P) of a first loading from (0, alpha_0): (P2), from its table
    // (a cubic spline through the ODE's solution, GSL), then (P3).
    double distention(double P) const {
        if (!(q_.alpha_0 > 1.0)) return 1.0;
        if (P >= q_.P_e) return plastic_distention(P);
        if (P <= 0.0) return q_.alpha_0;
        return gsl_interp_eval(elastic_.get(), elastic_P_.data(), elastic_alpha_.data(), P, nullptr);
    }
    // The slope of the curve at P: (P2) below P_e, (P3) above.
    double curve_slope(double P) const {
        if (P <= 0.0 || P >= q_.P_s || !(q_.alpha_0 > 1.0)) return 0.0;
        return P < q_.P_e ? elastic_slope(distention(P)) : plastic_slope(P);
    }
    // The slope dalpha/dP that (P4) uses in state (alpha, P): the curve's, where the state
    // is on it (or beyond: the return P7 brings it back); 0 inside it, where a state
    // crushed at a higher pressure before keeps its pores (no ratchet: alpha is the curve's
    // value at the largest pressure reached).
    double slope(double alpha, double P) const {
        if (!(alpha > 1.0)) return 0.0;
        return alpha >= distention(P) * (1.0 - 1e-12) ? curve_slope(P) : 0.0;
    }

    // alpha on the elastic branch (P2) at pressure P in [0, P_e], by GSL's ODE solver.
    double elastic_distention(double P) const {
        if (!(q_.alpha_0 > 1.0) || P <= 0.0) return q_.alpha_0;
        gsl_odeiv2_system system{
            [](double, const double y[], double dydt[], void* self) -> int {
                dydt[0] = static_cast<const CrushCurve*>(self)->elastic_slope(y[0]);
                return GSL_SUCCESS;
            },
            nullptr, 1, const_cast<CrushCurve*>(this)};
        gsl_odeiv2_driver* driver =
            gsl_odeiv2_driver_alloc_y_new(&system, gsl_odeiv2_step_rkf45, 1e-3 * P, 1e-14, 1e-12);
        double pressure = 0.0, y[1] = {q_.alpha_0};
        gsl_error_handler_t* handler = gsl_set_error_handler_off();  // a failure is a status here
        const int status = gsl_odeiv2_driver_apply(driver, &pressure, P, y);
        gsl_set_error_handler(handler);
        gsl_odeiv2_driver_free(driver);
        if (status != GSL_SUCCESS) throw InputError("porosity: the elastic branch (P2) could not be integrated");
        return y[0];
    }

private:
    // alpha on the elastic branch at 65 pressures in [0, P_e], in one pass of the ODE; alpha_e.
    void tabulate_elastic_branch() {
        if (!(q_.alpha_0 > 1.0)) return;
        if (!(q_.P_e > 0.0)) {  // no elastic branch: crushing starts at once
            alpha_e_ = q_.alpha_0;
            return;
        }
        const int n = 65;
        elastic_P_.resize(n), elastic_alpha_.resize(n);
        elastic_P_[0] = 0.0, elastic_alpha_[0] = q_.alpha_0;
        for (int k = 1; k < n; ++k) {
            elastic_P_[k] = q_.P_e * k / (n - 1);
            elastic_alpha_[k] = elastic_distention(elastic_P_[k]);
        }
        alpha_e_ = elastic_alpha_.back();
        elastic_.reset(gsl_interp_alloc(gsl_interp_cspline, n), gsl_interp_free);
        gsl_interp_init(elastic_.get(), elastic_P_.data(), elastic_alpha_.data(), n);
    }

    // The bounds the physics asks for: a clear error, before anything runs.
    void check() const {
        const auto fail = [](const std::string& why) { throw InputError("porosity: " + why); };
        if (!(q_.alpha_0 >= 1.0 && std::isfinite(q_.alpha_0))) fail("alpha_0 must be >= 1 (alpha_0 = " + show(q_.alpha_0) + ")");
        if (!(q_.P_e >= 0.0 && q_.P_s > q_.P_e && std::isfinite(q_.P_s))) {
            fail("the crush curve needs 0 <= P_e < P_s (P_e = " + show(q_.P_e) + " Pa, P_s = " + show(q_.P_s) + " Pa)");
        }
        if (!(q_.c_solid > 0.0 && q_.c_elastic > 0.0 && q_.c_elastic <= q_.c_solid)) {
            fail("the speeds need 0 < c_e <= c_s (c_e = " + show(q_.c_elastic) + " m/s, c_s = " + show(q_.c_solid) +
                 " m/s): pores make a solid softer, not stiffer");
        }
        if (!(q_.rho_solid > 0.0)) fail("the matrix density must be > 0");
        if (q_.form == CrushForm::steep) {
            if (!(q_.P_t >= q_.P_e && q_.P_t <= q_.P_s)) fail("the steep curve needs P_e <= P_t <= P_s");
            if (!(q_.alpha_E > q_.alpha_t && q_.alpha_t >= 1.0)) fail("the steep curve needs a_E > a_t >= 1");
            if (!(q_.n1 >= 1.0 && q_.n2 >= 1.0)) fail("the steep curve needs n1, n2 >= 1");
        }
    }

    PorosityParameters q_;
    double alpha_e_ = 1.0;
    std::vector<double> elastic_P_, elastic_alpha_;  // the table of (P2)
    std::shared_ptr<gsl_interp> elastic_;            // its spline (shared by copies: it does not change)
};

// (P4): dalpha/dt of one particle (<= 0: pores only close).
inline double distention_rate(double alpha, double slope, double P, double rho, double dPs_drho_s,
                              double dPs_du, double drho_dt, double du_dt) {
    if (slope == 0.0) return 0.0;
    const double rate = slope * (alpha * dPs_drho_s * drho_dt + dPs_du * du_dt) /
                        (alpha + slope * (P - rho * dPs_drho_s));
    return std::min(rate, 0.0);
}

// (P5): the sound speed of the porous solid from the matrix speed.
inline double porous_sound_speed(const CrushCurve& curve, double alpha, double c_matrix) {
    return curve.speed_ratio(alpha) * c_matrix;
}

// The EOS of a material in a porosity scene: its matrix EOS (eos.hpp Eos, whose state()
// gives the derivatives of P4) and its crush curve. A solid of the same matrix (a
// projectile among porous targets) is Porous(matrix) without a curve: its distention stays
// 1. Every material's EOS is one (material.hpp); evaluate() with a distention is the P-alpha
// pressure (P1), without one the matrix's own (scenes without porosity).
class Porous {
public:
    static constexpr const char* name = "p_alpha";
    Porous(Eos matrix, const PorosityParameters& q) : matrix_(std::move(matrix)), crush_(q), porous_(true) {}
    Porous(Eos matrix) : matrix_(std::move(matrix)) {}  // compact: no crush curve
    template <class Form>
    Porous(Form matrix) requires std::is_constructible_v<Eos, Form> : matrix_(Eos(std::move(matrix))) {}
    const Eos& matrix() const { return matrix_; }
    const CrushCurve& crush() const { return crush_; }
    bool porous() const { return porous_; }
    double initial_distention() const { return porous_ ? crush_.parameters().alpha_0 : 1.0; }

    // The matrix's own P and cs (a scene without porosity).
    void evaluate(double rho, double u, double& P, double& cs) const { matrix_.evaluate(rho, u, P, cs); }
    // (P1) and (P5) at bulk density rho and distention alpha.
    void evaluate(double rho, double u, double alpha, double& P, double& cs) const {
        double P_s, c_matrix;
        matrix_.evaluate(alpha * rho, u, P_s, c_matrix);
        P = P_s / alpha;
        cs = porous_ ? porous_sound_speed(crush_, alpha, c_matrix) : c_matrix;
    }
    // (P4) from the rates of rho and u, with the bulk pressure P the particle carries.
    double distention_rate(double rho, double u, double alpha, double P, double drho_dt, double du_dt) const {
        if (!porous_) return 0.0;
        const double slope = crush_.slope(alpha, P);
        if (slope == 0.0) return 0.0;
        const auto s = matrix_.state(alpha * rho, u);
        return shatter::distention_rate(alpha, slope, P, rho, s.dP_drho, s.dP_du, drho_dt, du_dt);
    }

    // (P7): the state on the crush curve. Where the step has left (rho, u, alpha) beyond
    // the curve (alpha > alpha(P(alpha)): more pores than the pressure allows),
    // alpha is returned to the curve at fixed rho and u, the largest alpha' <= alpha with
    // alpha' = alpha(P(alpha')) (Brent), as a yield limit returns S to its surface.
    // It removes the drift of (P4) and sets alpha = 1 wherever P >= P_s.
    double crushed_distention(double rho, double u, double alpha) const {
        if (!porous_ || !(alpha > 1.0)) return alpha;
        const auto beyond = [&](double a) {
            double P, cs;
            evaluate(rho, u, a, P, cs);
            return a - crush_.distention(P);
        };
        if (!(beyond(alpha) > 0.0)) return alpha;
        if (beyond(1.0) >= 0.0) return 1.0;
        return brent_root(beyond, 1.0, alpha, 1e-13, 0.0, "crush curve");
    }

private:
    Eos matrix_;
    CrushCurve crush_;
    bool porous_ = false;
};

}  // namespace shatter
