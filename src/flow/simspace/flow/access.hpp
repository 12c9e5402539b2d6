#pragma once
/// Eigen views of a workspace's 3-vectors and 3x3 matrices (stored column-major, as Eigen
/// stores Mat3), so that blocks read and write them without copies.

#include <Eigen/Dense>

#include "simspace/flow/variables.hpp"
#include "simspace/math/types.hpp"

namespace simspace::flow {

/// The 3-vector `id` of `ws`, read only.
inline Eigen::Map<const Vec3> get3(const Workspace& ws, VarId id) {
  return Eigen::Map<const Vec3>(ws.view(id).data());
}
/// The 3x3 matrix `id` of `ws`, read only.
inline Eigen::Map<const Mat3> get33(const Workspace& ws, VarId id) {
  return Eigen::Map<const Mat3>(ws.view(id).data());
}
/// The 3-vector `id` of `ws`, writable.
inline Eigen::Map<Vec3> put3(Workspace& ws, VarId id) { return Eigen::Map<Vec3>(ws.view(id).data()); }
/// The 3x3 matrix `id` of `ws`, writable.
inline Eigen::Map<Mat3> put33(Workspace& ws, VarId id) {
  return Eigen::Map<Mat3>(ws.view(id).data());
}

}  // namespace simspace::flow
