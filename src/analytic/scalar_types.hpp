// Eigen types of the analytic core, templated on the scalar type so that one
// source serves double now and extended precision (long double, a
// Boost.Multiprecision quad type) later. Type aliases only: the Lagrangian
// and the Newton–Euler code share nothing else.
//
// Writing code for any Scalar: call functions as `using std::sin; sin(x)` so
// argument-dependent lookup finds a multiprecision type's overloads, and
// build constants from integers (Scalar(1) / 12, not 1.0 / 12), so no double
// literal rounds them.
#pragma once

#include <Eigen/Core>

namespace crossdyn::analytic {

template <class Scalar>
using VectorX = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
template <class Scalar>
using MatrixX = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <class Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
template <class Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

}  // namespace crossdyn::analytic
