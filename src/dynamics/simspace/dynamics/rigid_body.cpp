#include "simspace/dynamics/rigid_body.hpp"

namespace simspace::dynamics {

// The double overloads, compiled once; the equations are the templates of the header.

Vec3 solve_symmetric_3x3(const Mat3& a, const Vec3& b) { return solve_symmetric_3x3<double>(a, b); }

Vec3 angular_acceleration_body(const Mat3& inertia, const Mat3& inertia_rate, const Vec3& omega,
                               const Vec3& moment) {
  return angular_acceleration_body<double>(inertia, inertia_rate, omega, moment);
}

Vec3 jet_damping_moment(double mdot_out, const Vec3& r_exit, const Vec3& omega) {
  return jet_damping_moment<double>(mdot_out, r_exit, omega);
}

Vec3 jet_damping_force(double mdot_out, const Vec3& r_exit, const Vec3& omega) {
  return jet_damping_force<double>(mdot_out, r_exit, omega);
}

}  // namespace simspace::dynamics
