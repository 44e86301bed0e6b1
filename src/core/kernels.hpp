// kernels.hpp -- SPH smoothing kernels W(r, h) in 1, 2 and 3 dimensions.
//
// Models: the interpolating kernel of SPH, W(r, h) = sigma_D / h^D * f(q), q = r / h.
// Convention (all kernels): compact support at r = 2h, i.e. q in [0, 2]. The Wendland
//   functions are usually written in s = r / H with support radius H; here H = 2h, so
//   sigma_D below already contains the factor 2^-D. One h means the same support for
//   every kernel; a Wendland kernel wants a larger h / dx than the cubic spline for the
//   same accuracy (Dehnen & Aly 2012, Table 1), which is a parameter of the problem.
// Kernels:
//   cubic      M4 cubic B-spline (Monaghan & Lattanzio 1985), sigma = 2/3, 10/(7 pi), 1/pi.
//   wendland2  Wendland C2 (Wendland 1995; Dehnen & Aly 2012 eq. 5 and Table 1):
//              1-D (1-s)^3 (1+3s), 2-D/3-D (1-s)^4 (1+4s).
//   wendland4  Wendland C4: 1-D (1-s)^5 (1+5s+8s^2), 2-D/3-D (1-s)^6 (1+6s+35/3 s^2).
// Interface of every kernel type K<D>:
//   K::name, K::W(r, h), K::dW_dr(r, h) (<= 0), K::dW_dr_inverse_h(r, 1/h); support 2h.
// A kernel is chosen at run time by name (`kernel=cubic`), and the driver is compiled
// once per kernel type, so the pair loop calls an inlined function, not a switch.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace shatter {

// h^N for a small compile-time N (std::pow is not constexpr and slower in the pair loop).
template <int N>
constexpr double power(double h) {
    if constexpr (N == 0) return 1.0;
    else return h * power<N - 1>(h);
}

// W, dW/dr and dW/dr with 1/h given, from a kernel's shape f, f' and sigma_D
// (CRTP: every kernel derives from KernelFrom<itself, D>).
template <class Kernel, int D>
struct KernelFrom {
    static double W(double r, double h) {
        return Kernel::sigma / power<D>(h) * Kernel::shape(r / h);
    }
    static double dW_dr(double r, double h) { return dW_dr_inverse_h(r, 1.0 / h); }
    // The same with 1/h given: the pair loop needs no division for the kernel.
    static double dW_dr_inverse_h(double r, double inv_h) {
        return Kernel::sigma * power<D + 1>(inv_h) * Kernel::shape_derivative(r * inv_h);
    }
};

template <int D>
struct CubicSpline : KernelFrom<CubicSpline<D>, D> {
    static constexpr const char* name = "cubic";
    static constexpr double sigma = D == 1 ? 2.0 / 3.0
                                  : D == 2 ? 10.0 / (7.0 * std::numbers::pi)
                                           : 1.0 / std::numbers::pi;
    static double shape(double q) {
        if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
        if (q < 2.0) return 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
        return 0.0;
    }
    static double shape_derivative(double q) {
        // both branches computed and selected: the pair loop meets q < 1 and q > 1 about
        // equally often, and a branch there mispredicts
        const double inner = -3.0 * q + 2.25 * q * q;
        const double t = std::max(2.0 - q, 0.0);
        const double outer = -0.75 * t * t;
        return q < 1.0 ? inner : outer;
    }
};

template <int D>
struct WendlandC2 : KernelFrom<WendlandC2<D>, D> {
    static constexpr const char* name = "wendland2";
    // Normalisation for support H: 5/(4H) (1-D), 7/(pi H^2) (2-D), 21/(2 pi H^3) (3-D); H = 2h.
    static constexpr double sigma = D == 1 ? 5.0 / 8.0
                                  : D == 2 ? 7.0 / (4.0 * std::numbers::pi)
                                           : 21.0 / (16.0 * std::numbers::pi);
    static double shape(double q) {
        const double s = 0.5 * q;
        if (s >= 1.0) return 0.0;
        const double t = 1.0 - s;
        if constexpr (D == 1) return t * t * t * (1.0 + 3.0 * s);
        else return t * t * t * t * (1.0 + 4.0 * s);
    }
    static double shape_derivative(double q) {  // d f / d q = 0.5 d f / d s
        const double s = 0.5 * q;
        if (s >= 1.0) return 0.0;
        const double t = 1.0 - s;
        if constexpr (D == 1) return 0.5 * (-12.0 * s * t * t);
        else return 0.5 * (-20.0 * s * t * t * t);
    }
};

template <int D>
struct WendlandC4 : KernelFrom<WendlandC4<D>, D> {
    static constexpr const char* name = "wendland4";
    // Normalisation for support H: 3/(2H) (1-D), 9/(pi H^2) (2-D), 495/(32 pi H^3) (3-D).
    static constexpr double sigma = D == 1 ? 3.0 / 4.0
                                  : D == 2 ? 9.0 / (4.0 * std::numbers::pi)
                                           : 495.0 / (256.0 * std::numbers::pi);
    static double shape(double q) {
        const double s = 0.5 * q;
        if (s >= 1.0) return 0.0;
        const double t = 1.0 - s;
        if constexpr (D == 1) {
            return t * t * t * t * t * (1.0 + 5.0 * s + 8.0 * s * s);
        } else {
            return t * t * t * t * t * t * (1.0 + 6.0 * s + 35.0 / 3.0 * s * s);
        }
    }
    static double shape_derivative(double q) {
        const double s = 0.5 * q;
        if (s >= 1.0) return 0.0;
        const double t = 1.0 - s;
        if constexpr (D == 1) {
            // d/ds (1-s)^5 (1+5s+8s^2) = -14 s (1-s)^4 (1+4s)
            return 0.5 * (-14.0 * s * t * t * t * t * (1.0 + 4.0 * s));
        } else {
            // d/ds (1-s)^6 (1+6s+35/3 s^2) = -56/3 s (1-s)^5 (1+5s)
            return 0.5 * (-56.0 / 3.0 * s * t * t * t * t * t * (1.0 + 5.0 * s));
        }
    }
};

inline const std::vector<std::string>& kernel_names() {
    static const std::vector<std::string> names = {"cubic", "wendland2", "wendland4"};
    return names;
}

// Calls f(K<D>{}) with the kernel type named `name` (one of kernel_names()).
template <int D, class F>
decltype(auto) with_kernel(const std::string& name, F&& f) {
    if (name == "wendland2") return f(WendlandC2<D>{});
    if (name == "wendland4") return f(WendlandC4<D>{});
    return f(CubicSpline<D>{});  // names are validated when parameters are read
}

}  // namespace shatter
