// tests/test_kernels.cpp -- normalisation (GSL quadrature), dW/dr against the finite
// difference of W, and compact support, for every kernel in 1, 2 and 3 D.
#include <gsl/gsl_integration.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/kernels.hpp"

using namespace shatter;

template <class K, int D>
double kernel_integral(double h) {
    struct Args {
        double h;
    } args{h};
    gsl_function F;
    F.function = [](double r, void* a) {
        const double h = static_cast<Args*>(a)->h;
        const double surface = D == 1 ? 2.0 : D == 2 ? 2.0 * std::numbers::pi * r
                                                     : 4.0 * std::numbers::pi * r * r;
        return surface * K::W(r, h);
    };
    F.params = &args;
    gsl_integration_workspace* w = gsl_integration_workspace_alloc(1000);
    double result, error;
    gsl_integration_qag(&F, 0.0, 2.0 * h, 1e-13, 1e-13, 1000, GSL_INTEG_GAUSS61, w, &result, &error);
    gsl_integration_workspace_free(w);
    return result;
}

template <template <int> class Kernel, int D>
void check_kernel() {
    using K = Kernel<D>;
    for (double h : {0.37, 1.0, 2.5}) {
        EXPECT_NEAR((kernel_integral<K, D>(h)), 1.0, 1e-6) << K::name << " D=" << D << " h=" << h;
        for (double q = 0.01; q < 2.0; q += 0.0731) {
            const double r = q * h, e = 1e-6 * h;
            const double fd = (K::W(r + e, h) - K::W(r - e, h)) / (2 * e);
            const double tolerance = 1e-6 * std::abs(K::W(0, h)) / h + 1e-7 * std::abs(fd);
            EXPECT_NEAR(K::dW_dr(r, h), fd, tolerance) << K::name << " D=" << D << " q=" << q;
            EXPECT_LE(K::dW_dr(r, h), 0.0);
        }
        EXPECT_EQ(K::W(2.0 * h, h), 0.0);
        EXPECT_EQ(K::W(2.0001 * h, h), 0.0);
        EXPECT_EQ(K::dW_dr(2.5 * h, h), 0.0);
        EXPECT_GT(K::W(1.999 * h, h), 0.0);
    }
}

TEST(Kernels, CubicSplineNormalisedDerivativeCompact) {
    check_kernel<CubicSpline, 1>();
    check_kernel<CubicSpline, 2>();
    check_kernel<CubicSpline, 3>();
}
TEST(Kernels, WendlandC2NormalisedDerivativeCompact) {
    check_kernel<WendlandC2, 1>();
    check_kernel<WendlandC2, 2>();
    check_kernel<WendlandC2, 3>();
}
TEST(Kernels, WendlandC4NormalisedDerivativeCompact) {
    check_kernel<WendlandC4, 1>();
    check_kernel<WendlandC4, 2>();
    check_kernel<WendlandC4, 3>();
}
