// vectors.hpp -- the fixed-size vector and tensor types of a D-dimensional scene.
//
// Dimension is a compile-time parameter (1, 2 or 3): every particle quantity is an
// Eigen fixed-size type, so a 1-D shock tube carries one component per vector and a
// 3-D blast wave three, with no run-time branching on the dimension.
#pragma once

#include <Eigen/Dense>

namespace shatter {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

// The stress and velocity-gradient tensors: 3x3 in every dimension (a 1-D or 2-D scene
// embeds its D x D gradient), so that the strength laws are written once.
using Tensor3 = Eigen::Matrix3d;

// Angular momentum of a point mass about the origin: a scalar (z) in 2-D, a vector
// in 3-D, nothing in 1-D. Stored as a 3-vector so that output has fixed columns.
template <int D>
Eigen::Vector3d angular_momentum(double m, const Vec<D>& x, const Vec<D>& v) {
    if constexpr (D == 1) {
        return Eigen::Vector3d::Zero();
    } else if constexpr (D == 2) {
        return Eigen::Vector3d(0.0, 0.0, m * (x[0] * v[1] - x[1] * v[0]));
    } else {
        return m * x.cross(v);
    }
}

}  // namespace shatter
