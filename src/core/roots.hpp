// roots.hpp -- a bracketed root of f(x) = 0 by GSL's Brent solver, for any callable f.
// Used by the exact solutions (riemann.hpp, sedov.hpp, hugoniot.hpp) and the return to the
// crush curve (porosity.hpp). Throws if f(lo) and f(hi) have the same sign, or if it does
// not converge to |hi - lo| < abs_tol + rel_tol |x| within 300 iterations.
#pragma once

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <stdexcept>
#include <string>

namespace shatter {

template <class F>
double brent_root(F f, double lo, double hi, double abs_tol, double rel_tol, const char* what) {
    gsl_function function;
    function.function = [](double x, void* callable) { return (*static_cast<F*>(callable))(x); };
    function.params = &f;
    const double f_lo = f(lo), f_hi = f(hi);
    if (!(f_lo * f_hi <= 0.0)) {  // (GSL would abort the program on it)
        throw std::runtime_error(std::string(what) + ": the root is not bracketed");
    }
    gsl_root_fsolver* solver = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    gsl_root_fsolver_set(solver, &function, lo, hi);
    int status = GSL_CONTINUE;
    for (int iter = 0; iter < 300 && status == GSL_CONTINUE; ++iter) {
        gsl_root_fsolver_iterate(solver);
        status = gsl_root_test_interval(gsl_root_fsolver_x_lower(solver),
                                        gsl_root_fsolver_x_upper(solver), abs_tol, rel_tol);
    }
    const double root = gsl_root_fsolver_root(solver);
    gsl_root_fsolver_free(solver);
    if (status != GSL_SUCCESS) throw std::runtime_error(std::string(what) + ": root not found");
    return root;
}

}  // namespace shatter
