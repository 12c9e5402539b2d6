#include "simspace/vehicle/mass_properties.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "simspace/core/error.hpp"

namespace simspace::vehicle {

Mat3 parallel_axis_term(double mass_kg, const Vec3& d_m) {
  // Written out (six distinct entries of a symmetric tensor): it runs for every part at every
  // evaluation of the mass properties and of their rate.
  const double x = d_m.x(), y = d_m.y(), z = d_m.z();
  const double xx = x * x, yy = y * y, zz = z * z;
  const double ixy = -(mass_kg * (x * y));
  const double ixz = -(mass_kg * (x * z));
  const double iyz = -(mass_kg * (y * z));
  Mat3 out;
  out << mass_kg * (yy + zz), ixy, ixz,  //
      ixy, mass_kg * (xx + zz), iyz,     //
      ixz, iyz, mass_kg * (xx + yy);
  return out;
}

Mat3 parallel_axis_rate_term(double mass_kg, const Vec3& d_m, const Vec3& d_rate_m_s) {
  return mass_kg * (2.0 * d_m.dot(d_rate_m_s) * Mat3::Identity() - d_rate_m_s * d_m.transpose() -
                    d_m * d_rate_m_s.transpose());
}

Mat3 inertia_rate_contribution(const MassProperties& part, double mass_rate_kg_s,
                               const Vec3& cg_rate_m_s, const Mat3& inertia_rate_kg_m2_s,
                               const Vec3& assembly_cg_m) {
  const Vec3 d_m = part.cg_body_m - assembly_cg_m;
  return inertia_rate_kg_m2_s + parallel_axis_term(mass_rate_kg_s, d_m) +
         parallel_axis_rate_term(part.mass_kg, d_m, cg_rate_m_s);
}

void MassAccumulator::add(const MassProperties& part) {
  mass_kg_ += part.mass_kg;
  first_moment_kg_m_ += part.mass_kg * part.cg_body_m;
  inertia_origin_kg_m2_ +=
      part.inertia_cg_body_kg_m2 + parallel_axis_term(part.mass_kg, part.cg_body_m);
}

void MassAccumulator::add_scaled(double mass_kg, const Vec3& cg_body_m,
                                 const Mat3& inertia_origin_per_kg) {
  mass_kg_ += mass_kg;
  first_moment_kg_m_ += mass_kg * cg_body_m;
  inertia_origin_kg_m2_ += mass_kg * inertia_origin_per_kg;
}

MassProperties MassAccumulator::result() const {
  MassProperties out;
  if (!(mass_kg_ > 0.0)) {
    return out;
  }
  out.mass_kg = mass_kg_;
  out.cg_body_m = first_moment_kg_m_ / mass_kg_;
  out.inertia_cg_body_kg_m2 = inertia_origin_kg_m2_ - parallel_axis_term(mass_kg_, out.cg_body_m);
  // The tensor is symmetric by construction; remove the rounding asymmetry of the subtraction.
  out.inertia_cg_body_kg_m2 =
      0.5 * (out.inertia_cg_body_kg_m2 + out.inertia_cg_body_kg_m2.transpose()).eval();
  return out;
}

MassProperties combine(std::span<const MassProperties> parts) {
  MassAccumulator acc;
  for (const MassProperties& part : parts) {
    acc.add(part);
  }
  return acc.result();
}

namespace {

/// Why `inertia` is not a physical inertia tensor, or nullptr when it is one.
const char* inertia_problem(const Mat3& inertia, double rel_tol) {
  if (!inertia.allFinite()) {
    return "inertia tensor has a non-finite entry";
  }
  const double scale = inertia.cwiseAbs().maxCoeff();
  if (scale == 0.0) {
    return nullptr;  // a point mass
  }
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > rel_tol * scale) {
    return "inertia tensor is not symmetric";
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(inertia, Eigen::EigenvaluesOnly);
  const Vec3 principal = solver.eigenvalues();  // ascending
  const double tol = rel_tol * std::max(principal(2), scale);
  if (!(principal(0) > tol)) {
    return "inertia tensor is not positive definite";
  }
  if (principal(0) + principal(1) < principal(2) - tol) {
    return "principal moments violate the triangle inequality I_a + I_b >= I_c";
  }
  return nullptr;
}

}  // namespace

bool is_physical_inertia(const Mat3& inertia_kg_m2, double rel_tol) {
  return inertia_problem(inertia_kg_m2, rel_tol) == nullptr;
}

void require_valid(const MassProperties& props, std::string_view key) {
  const std::string k(key);
  if (!std::isfinite(props.mass_kg) || props.mass_kg < 0.0) {
    throw InputError(k, "mass_kg must be finite and >= 0, got " + std::to_string(props.mass_kg));
  }
  if (!props.cg_body_m.allFinite()) {
    throw InputError(k, "cg_body_m must be finite");
  }
  if (const char* problem = inertia_problem(props.inertia_cg_body_kg_m2, 1e-9)) {
    const Mat3& i = props.inertia_cg_body_kg_m2;
    const Vec3 principal =
        i.allFinite()
            ? Vec3(Eigen::SelfAdjointEigenSolver<Mat3>(i, Eigen::EigenvaluesOnly).eigenvalues())
            : Vec3::Constant(std::nan(""));
    throw InputError(k, fmt::format("{} (principal moments {:g}, {:g}, {:g} kg m^2)", problem,
                                    principal(0), principal(1), principal(2)));
  }
}

}  // namespace simspace::vehicle
