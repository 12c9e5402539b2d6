#include "simspace/dynamics/rigid_body.hpp"

namespace simspace::dynamics {

Vec3 solve_symmetric_3x3(const Mat3& a, const Vec3& b) {
  // The cofactors of a symmetric matrix (the adjugate is symmetric too).
  const double c00 = a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2);
  const double c01 = a(0, 2) * a(1, 2) - a(0, 1) * a(2, 2);
  const double c02 = a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1);
  const double c11 = a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2);
  const double c12 = a(0, 1) * a(0, 2) - a(0, 0) * a(1, 2);
  const double c22 = a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1);
  const double det = a(0, 0) * c00 + a(0, 1) * c01 + a(0, 2) * c02;
  return Vec3(c00 * b.x() + c01 * b.y() + c02 * b.z(), c01 * b.x() + c11 * b.y() + c12 * b.z(),
              c02 * b.x() + c12 * b.y() + c22 * b.z()) /
         det;
}

Vec3 angular_acceleration_body(const Mat3& inertia, const Mat3& inertia_rate, const Vec3& omega,
                               const Vec3& moment) {
  const Vec3 rhs = moment - omega.cross(inertia * omega) - inertia_rate * omega;
  return solve_symmetric_3x3(inertia, rhs);
}

Vec3 jet_damping_moment(double mdot_out, const Vec3& r_exit, const Vec3& omega) {
  return -mdot_out * r_exit.cross(omega.cross(r_exit));
}

Vec3 jet_damping_force(double mdot_out, const Vec3& r_exit, const Vec3& omega) {
  return -2.0 * mdot_out * omega.cross(r_exit);
}

}  // namespace simspace::dynamics
