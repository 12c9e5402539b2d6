#pragma once
/// Fixed-size linear-algebra types used across simspace (Eigen 3.4).

#include <Eigen/Dense>

namespace simspace {

using Vec3 = Eigen::Vector3d;     ///< a 3-vector; its frame is in the variable's name
using Mat3 = Eigen::Matrix3d;     ///< a 3x3 matrix (direction-cosine matrix, inertia tensor)
using Quat = Eigen::Quaterniond;  ///< a unit quaternion (Hamilton convention, w first)
using VecX = Eigen::VectorXd;     ///< a state vector of run-time size
using MatX = Eigen::MatrixXd;     ///< a matrix of run-time size (a sensitivity dx/dp: n x m)
using RowVecX = Eigen::RowVectorXd;  ///< a row of run-time size (a gradient dt/dp: 1 x m)

/// A 3-vector of scalar type T (double, or an automatic-differentiation scalar: the equations of
/// dynamics/ are templates on T, as Drake's systems are, so that their derivatives are exact).
template <typename T>
using Vec3T = Eigen::Matrix<T, 3, 1>;
/// A 3x3 matrix of scalar type T.
template <typename T>
using Mat3T = Eigen::Matrix<T, 3, 3>;

}  // namespace simspace
