#pragma once
/// Shared set-up of the effect-block tests: every flight variable of a 6-DOF flight declared in
/// one registry, a workspace on it (all values NaN until a test sets them), typed setters and
/// getters, the check that a block declares exactly a given list of reads and writes, and
/// component-wise comparisons of vectors and matrices.

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "simspace/dynamics/flight_variables.hpp"
#include "simspace/flow/access.hpp"
#include "simspace/flow/block.hpp"
#include "simspace/flow/discrete_state.hpp"
#include "simspace/flow/variables.hpp"
#include "simspace/math/types.hpp"
#include "simspace/vehicle/vehicle.hpp"

namespace simspace::dynamics::testing {

/// The flight variables of a 6-DOF flight with `tanks` propellant tanks, declared as the flight
/// declares them (translational variables, rotational state, then the derivatives), and a
/// workspace laid out on them.
class FlightWorkspace {
 public:
  explicit FlightWorkspace(int tanks = 1) : v_(declare_all(registry_, tanks)), ws_(registry_) {}

  const FlightVariables& v() const { return v_; }
  const flow::VariableRegistry& registry() const { return registry_; }
  flow::Workspace& ws() { return ws_; }
  const flow::Workspace& ws() const { return ws_; }

  void set(VarId id, double value) { ws_.scalar(id) = value; }
  /// Sets a 3-vector or a 3x3 matrix (any Eigen expression of that size).
  template <typename Derived>
  void set(VarId id, const Eigen::MatrixBase<Derived>& value) {
    if constexpr (Derived::ColsAtCompileTime == 1) {
      flow::put3(ws_, id) = value;
    } else {
      flow::put33(ws_, id) = value;
    }
  }
  /// Sets a variable of any size from its values in order (a quaternion w, x, y, z; one
  /// value per tank).
  void set(VarId id, std::initializer_list<double> values) {
    auto slots = ws_.view(id);
    ASSERT_EQ(slots.size(), values.size()) << registry_.name(id);
    std::copy(values.begin(), values.end(), slots.begin());
  }

  double scalar(VarId id) const { return ws_.scalar(id); }
  Vec3 vec3(VarId id) const { return flow::get3(ws_, id); }
  Mat3 mat3(VarId id) const { return flow::get33(ws_, id); }
  std::vector<double> values(VarId id) const {
    const auto slots = ws_.view(id);
    return {slots.begin(), slots.end()};
  }

  /// Evaluates `block` at time `t_s` on this workspace.
  void evaluate(const flow::Block& block, double t_s = 0.0) { block.evaluate(t_s, ws_); }

  /// Expects `block` to be called `name` and to read exactly `reads` and write exactly
  /// `writes` (as sets, compared by name: the sequencer plans from the sets, not the order).
  void expect_declares(const flow::Block& block, std::string_view name,
                       const std::vector<VarId>& reads, const std::vector<VarId>& writes) const {
    EXPECT_EQ(block.name(), name);
    EXPECT_EQ(sorted_names(block.reads()), sorted_names(reads)) << block.name() << " reads";
    EXPECT_EQ(sorted_names(block.writes()), sorted_names(writes)) << block.name() << " writes";
  }

 private:
  static FlightVariables declare_all(flow::VariableRegistry& registry, int tanks) {
    FlightVariables v = declare_flight_variables(registry, tanks);
    declare_rotational_state(registry, v);
    declare_derivatives(registry, v);
    declare_rotational_derivatives(registry, v);
    return v;
  }

  std::vector<std::string> sorted_names(const std::vector<VarId>& ids) const {
    std::vector<std::string> names;
    for (VarId id : ids) names.push_back(registry_.name(id));
    std::sort(names.begin(), names.end());
    return names;
  }

  flow::VariableRegistry registry_;
  FlightVariables v_;
  flow::Workspace ws_;
};

/// Expects every component of `actual` within `tol` of `expected`.
inline void expect_near(const Vec3& actual, const Vec3& expected, double tol,
                        const std::string& what = {}) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(actual[i], expected[i], tol) << what << " [" << i << "]";
  }
}

/// Expects every element of `actual` within `tol` of `expected`.
inline void expect_near(const Mat3& actual, const Mat3& expected, double tol,
                        const std::string& what = {}) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(actual(i, j), expected(i, j), tol) << what << " (" << i << ", " << j << ")";
    }
  }
}

/// a x b written out component by component.
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
          a.x() * b.y() - a.y() * b.x()};
}

/// A matrix from its rows, written out as in a text book.
inline Mat3 rows(const Vec3& r0, const Vec3& r1, const Vec3& r2) {
  Mat3 m;
  m.row(0) = r0.transpose();
  m.row(1) = r1.transpose();
  m.row(2) = r2.transpose();
  return m;
}

/// C_body_from_ned of a body pitched 90 deg up (x_body along -down): rows x = (0, 0, -1),
/// y = (0, 1, 0) (east), z = (1, 0, 0) (north).
inline Mat3 pitched_up() {
  return rows({0.0, 0.0, -1.0}, {0.0, 1.0, 0.0}, {1.0, 0.0, 0.0});
}

/// A one-stage vehicle without motors, for blocks that need a discrete state and nothing of
/// the vehicle.
inline vehicle::Vehicle inert_vehicle() {
  vehicle::StageConfig stage;
  stage.name = "stage";
  stage.dry.mass_kg = 1000.0;
  vehicle::VehicleConfig config;
  config.stages.push_back(stage);
  return vehicle::Vehicle(config);
}

}  // namespace simspace::dynamics::testing
