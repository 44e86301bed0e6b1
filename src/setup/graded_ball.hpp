// graded_ball.hpp -- a ball of particles whose spacing grows with the distance from a point
// on its surface: fine where a small projectile hits, the ball's own coarse spacing far from
// it. A target then resolves the projectile at the projectile's particle mass (the impact's
// energy is carried by particles of the same mass on both sides of the contact) at a cost
// that grows with the logarithm of the refinement, not with its cube.
//
// The construction (lecture note 09 sec. 9.7), for a ball |x| < R and a surface point c
// (|c| = R), fine spacing dx_f, coarse spacing dx_c >= dx_f, grading kappa:
//   - the core: the cubic lattice of spacing dx_f within 2 dx_f of c; its N_0 points fill the
//     ball out to the radius r_0 about c where V_c(r_0) = N_0 dx_f^3 (G1 below), so that a
//     core point carries the lattice's own volume dx_f^3;
//   - shells about c from r_0: shell k spans [r_k, r_k+1], r_k+1 = r_k + t_k, of thickness
//       t_k = min(max(kappa r_k, dx_f), dx_c)                                          (G2)
//     dx_f out to r = dx_f/kappa, then growing by the factor 1 + kappa from one shell to the
//     next (the ratio between neighbouring spacings is bounded by it) until it reaches dx_c;
//     the shells end at the far side of the ball, r = 2R;
//   - shell k holds N_k = round(V_k / t_k^3) points (spacing t_k along the shell as across
//     it), spread evenly (a Fibonacci spiral, G3) over the part of the sphere of radius
//     (r_k + r_k+1)/2 about c that lies in the ball: the cap of directions n with
//     n . (-c/R) >= r / (2R);
//   - V_k is the exact volume of the ball between the two spheres about c, from
//       V_c(r) = pi r^3 (8R - 3r) / (12 R),  0 <= r <= 2R,                                (G1)
//     the volume of the ball within r of the surface point c (half a ball of radius r for
//     small r, the ball at r = 2R); every point of a shell, and of the core, carries the same
//     share of its volume, so the volumes add up to (4 pi/3) R^3 exactly.
// The SPH density sum over such a lattice has a second-order bias where the spacing grows,
// about +0.7% at kappa = 0.1 and +1.6% at 0.15 (measured with the cubic spline at h = 1.3 dx;
// a lattice of one spacing: 0.15%); the problems set the density, they do not sum it, and
// the target at rest is what a grading has to pass (tests/test_remnant.cpp).
// Units: lengths [m], volumes [m^3]. kappa (1) in (0, 1].
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/errors.hpp"
#include "core/roots.hpp"
#include "setup/setup.hpp"
#include "core/vectors.hpp"

namespace shatter {

// The points of a ball and the volume each carries [m^3].
struct GradedBall {
    std::vector<Vec<3>> x;
    std::vector<double> volume;
};

// (G1): the volume of the ball of radius R within distance r of a point on its surface.
inline double surface_point_lens_volume(double r, double R) {
    r = std::clamp(r, 0.0, 2.0 * R);
    return std::numbers::pi * r * r * r * (8.0 * R - 3.0 * r) / (12.0 * R);
}

// (G2): the thickness of the shell about the surface point that starts at radius r.
inline double graded_shell_thickness(double r, double dx_fine, double dx_coarse, double kappa) {
    return std::min(std::max(kappa * r, dx_fine), dx_coarse);
}

// The golden angle pi (3 - sqrt 5) [rad]: the turn between consecutive points of a spiral.
inline double golden_angle() { return std::numbers::pi * (3.0 - std::sqrt(5.0)); }

// (G3): n points spread evenly over the cap of the unit sphere about `axis` with
// n . axis >= mu_min (a Fibonacci spiral: equal steps in n . axis are equal areas, and the
// golden angle between consecutive points); `turn` rotates the spiral, so that neighbouring
// shells do not line up.
inline std::vector<Vec<3>> fibonacci_cap(long n, const Vec<3>& axis, double mu_min, double turn) {
    const Vec<3> a = axis.normalized();
    const Vec<3> helper = std::abs(a[0]) < 0.9 ? Vec<3>(1.0, 0.0, 0.0) : Vec<3>(0.0, 1.0, 0.0);
    const Vec<3> e1 = a.cross(helper).normalized(), e2 = a.cross(e1);
    std::vector<Vec<3>> points(static_cast<std::size_t>(n));
    for (long i = 0; i < n; ++i) {
        const double mu = 1.0 - (static_cast<double>(i) + 0.5) / static_cast<double>(n) * (1.0 - mu_min);
        const double s = std::sqrt(std::max(0.0, 1.0 - mu * mu)), phi = turn + golden_angle() * static_cast<double>(i);
        points[static_cast<std::size_t>(i)] = s * std::cos(phi) * e1 + s * std::sin(phi) * e2 + mu * a;
    }
    return points;
}

// The ball |x - centre| < R with its spacing graded from dx_fine at the surface point
// centre + R surface_direction to dx_coarse (G1-G3). dx_fine >= dx_coarse: the ball is one
// lattice of spacing dx_coarse (the core covers it).
inline GradedBall graded_ball(double R, const Vec<3>& centre, const Vec<3>& surface_direction, double dx_fine,
                              double dx_coarse, double kappa) {
    if (!(kappa > 0.0 && kappa <= 1.0)) throw InputError("graded ball: the grading kappa must lie in (0, 1]");
    if (!(dx_fine > 0.0 && dx_fine < 2.0 * R)) throw InputError("graded ball: the fine spacing must lie in (0, 2R)");
    const double dx_f = std::min(dx_fine, dx_coarse);
    const Vec<3> normal = surface_direction.normalized(), c = R * normal;  // c relative to the centre
    GradedBall ball;
    // the core: the lattice of spacing dx_f within 2 dx_f of c, inside the ball, out to the
    // r_0 that holds its volume
    const double r_core = dx_fine >= dx_coarse ? 2.0 * R : std::min(2.0 * dx_f, 2.0 * R);
    for (const Vec<3>& point : lattice_ball<3>(r_core, dx_f, 0.0, c)) {
        if (point.norm() < R) ball.x.push_back(centre + point);
    }
    if (ball.x.empty()) throw InputError("graded ball: no lattice point in the core (dx_fine too coarse for R)");
    const double V_0 =
        std::min(static_cast<double>(ball.x.size()) * dx_f * dx_f * dx_f, surface_point_lens_volume(2.0 * R, R));
    const double r_0 = r_core >= 2.0 * R ? 2.0 * R
                                         : brent_root([&](double r) { return surface_point_lens_volume(r, R) - V_0; },
                                                      0.0, 2.0 * R, 0.0, 1e-14, "graded ball core radius");
    ball.volume.assign(ball.x.size(), surface_point_lens_volume(r_0, R) / static_cast<double>(ball.x.size()));
    // the shells about c
    long shell = 0;
    for (double r = r_0; r < 2.0 * R; ++shell) {
        const double t = graded_shell_thickness(r, dx_f, dx_coarse, kappa);
        double r_next = r + t;
        if (2.0 * R - r_next < 0.5 * t) r_next = 2.0 * R;  // no sliver of a shell at the far side
        const double V = surface_point_lens_volume(r_next, R) - surface_point_lens_volume(r, R);
        const long n = std::max(1L, std::lround(V / (t * t * t)));
        const double r_mid = 0.5 * (r + r_next), turn = golden_angle() * static_cast<double>(shell);
        for (const Vec<3>& direction : fibonacci_cap(n, -normal, r_mid / (2.0 * R), turn)) {
            ball.x.push_back(centre + c + r_mid * direction);
            ball.volume.push_back(V / static_cast<double>(n));
        }
        r = r_next;
    }
    return ball;
}

}  // namespace shatter
