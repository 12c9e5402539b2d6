/// Tangents of the flight's right-hand side through its blocks (flow/tangent.hpp,
/// FlightSystem::tangent_derivatives) and the state transition of whole SLV-3 phases across
/// their end events (ode/sensitivity.hpp with sim/flight_tangent.hpp), against central
/// differences of the simulator itself, in 3-DOF and 6-DOF.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "simspace/io/mission_loader.hpp"
#include "simspace/ode/integrate.hpp"
#include "simspace/ode/methods.hpp"
#include "simspace/ode/sensitivity.hpp"
#include "simspace/sim/flight_model.hpp"
#include "simspace/sim/flight_tangent.hpp"
#include "simspace/sim/phase_runner.hpp"
#include "simspace/sim/run.hpp"
#include "simspace_testing.hpp"
#include "studied_differences.hpp"

namespace simspace::sim {
namespace {

/// Central differences of the right-hand side at a relative move of 1e-6 err by ~1e-12
/// (truncation) and ~1e-10 (rounding); the block-wise tangents, exact or differenced, must
/// agree with them far inside this.
constexpr double k_rhs_rel_tol = 1e-6;
/// Whole phases differenced with a step study (studied_differences): at the step chosen, the
/// rounding of positions of 6.4e6 m and of event times located to 1e-12 s and the
/// truncation are both near 1e-8 relative.
constexpr double k_phase_rel_tol = 1e-6;
constexpr double k_event_tol_s = 1e-12;

/// The SLV-3 mission set up at the start of phase k, as PhaseRunner::fly sets it up.
struct PhaseSetup {
  std::unique_ptr<FlightModel> model;
  std::unique_ptr<DiscreteState> ds;
  std::unique_ptr<PhaseComputation> computation;
  std::unique_ptr<FlightSystem> system;
  double t = 0.0;
  VecX x;
  const PhaseConfig& phase() const { return model->mission().phases.at(ds->phase()); }
};

PhaseSetup at_phase(int dof, std::size_t k) {
  PhaseSetup s;
  const std::vector<std::string> set = {"simulation.dof=" + std::to_string(dof)};
  s.model = std::make_unique<FlightModel>(
      io::load_mission(testing::source_dir() / "examples/slv3/mission.yaml", set));
  RunOptions ro;
  ro.keep_checkpoints = true;
  const RunResult run = run_mission(*s.model, ro);
  const PhaseCheckpoint& cp = run.checkpoints.at(k);
  s.ds = std::make_unique<DiscreteState>(cp.discrete);
  s.ds->begin_phase(k, cp.t_s, cp.start_attitude);
  apply_transitions(*s.model->mission().vehicle, s.model->mission().phases.at(k), cp.t_s, *s.ds);
  s.computation = std::make_unique<PhaseComputation>(*s.model, s.model->mission().phases.at(k),
                                                     *s.ds);
  s.system = std::make_unique<FlightSystem>(*s.model);
  s.system->set_phase(s.computation.get(), cp.t_s);
  s.t = cp.t_s;
  s.x = cp.x;
  return s;
}

/// Flies s from its point for `seconds` with rk4 at 0.01 s (a point inside the phase).
void advance(PhaseSetup& s, double seconds) {
  ode::StepperOptions so;
  so.step_s = 0.01;
  auto rk4 = ode::make_rk4(so);
  rk4->initialize(*s.system, s.t, s.x);
  ode::IntegrateOptions io;
  io.t_end = s.t + seconds;
  const ode::IntegrateResult r = ode::integrate(*s.system, *rk4, {}, io);
  s.t = r.t;
  s.x = r.x;
}

/// Three directions: a random state move scaled by each component (column 0), the time alone
/// (column 1), and a random state move with time (column 2).
void directions(const VecX& x, RowVecX& dt, MatX& dx) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dt = RowVecX{{0.0, 1.0, 0.5}};
  dx = MatX::Zero(x.size(), 3);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double scale = 1e-2 * std::max(std::abs(x[i]), 1.0);
    dx(i, 0) = u(rng) * scale;
    dx(i, 2) = u(rng) * scale;
  }
}

/// |a - b| <= tol |b| column by column (norms); a column whose reference is below 1e-3 of the
/// largest (the time direction in a coast: the differences' rounding alone) is judged against
/// that 1e-3.
void expect_columns_near(const MatX& a, const MatX& b, double tol, const std::string& what) {
  ASSERT_EQ(a.cols(), b.cols());
  const double largest = b.colwise().norm().maxCoeff();
  for (Eigen::Index j = 0; j < a.cols(); ++j) {
    const double scale = std::max({b.col(j).norm(), 1e-3 * largest, 1e-300});
    EXPECT_LE((a.col(j) - b.col(j)).norm(), tol * scale)
        << what << " column " << j << ": " << a.col(j).transpose() << "\n vs "
        << b.col(j).transpose();
  }
}

/// The right-hand side's tangents at s's point against central differences of derivatives().
void check_rhs_tangent(PhaseSetup& s, const std::string& what) {
  RowVecX dt;
  MatX dx;
  directions(s.x, dt, dx);
  const Eigen::Index n = s.x.size();
  VecX f(n);
  MatX df(n, 3), df_differences(n, 3);
  s.system->tangent_derivatives(s.t, s.x, dt, dx, flow::DiscreteTangent::zero(0, 3), f, df);
  flow::TangentOptions all_differences;
  all_differences.exact_blocks = false;
  s.system->tangent_derivatives(s.t, s.x, dt, dx, flow::DiscreteTangent::zero(0, 3), f,
                                df_differences,
                                all_differences);
  MatX fd(n, 3);
  constexpr double h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    VecX hi(n), lo(n);
    s.system->derivatives(s.t + h * dt[j], s.x + h * dx.col(j), hi);
    s.system->derivatives(s.t - h * dt[j], s.x - h * dx.col(j), lo);
    fd.col(j) = (hi - lo) / (2.0 * h);
  }
  expect_columns_near(df, fd, k_rhs_rel_tol, what + " (exact blocks)");
  expect_columns_near(df_differences, fd, k_rhs_rel_tol, what + " (every block differenced)");
  EXPECT_GT(fd.col(0).norm(), 0.0);
}

TEST(FlightTangent, RightHandSideMatchesCentralDifferencesIn3DofAnd6Dof) {
  for (int dof : {3, 6}) {
    // gravity_turn (thrust, drag, incidence in the atmosphere), stage2_burn, coast.
    for (std::size_t k : {2u, 4u, 8u}) {
      PhaseSetup s = at_phase(dof, k);
      advance(s, 3.0);
      check_rhs_tangent(s, std::to_string(dof) + "-DOF " + s.phase().name);
    }
  }
}

TEST(FlightTangent, SomeBlocksAreExact) {
  PhaseSetup s = at_phase(6, 2);
  std::vector<std::string> exact;
  for (const flow::Block* b : s.computation->sequence().blocks()) {
    if (b->has_exact_tangent()) exact.push_back(b->name());
  }
  EXPECT_EQ(exact, (std::vector<std::string>{"air_data", "incidence", "translational_motion"}));
}

// ---------------------------------------------------------------------------------------
// Whole phases: the state at the phase's end event and its time, against central differences
// of flying the phase with integrate() from a moved start.

struct PhaseEnd {
  double t = 0.0;
  VecX x;
};

/// The directions of the phase tests: 1 m along r, 1 m/s along v, 1 kg of the propellant of
/// the tank that drains fastest (the first tank when none drains).
MatX phase_directions(PhaseSetup& s) {
  const StateLayout& l = s.model->layout();
  VecX f(s.x.size());
  s.system->derivatives(s.t, s.x, f);
  Eigen::Index tank = 0;
  f.segment(l.propellant, l.tanks).minCoeff(&tank);
  MatX dx = MatX::Zero(s.x.size(), 3);
  dx.block<3, 1>(l.r, 0) = s.x.segment<3>(l.r).normalized();
  dx.block<3, 1>(l.v, 1) = s.x.segment<3>(l.v).normalized();
  dx(l.propellant + tank, 2) = 1.0;
  return dx;
}

/// Central differences of (x_end, t_end) along `d` with a step study: the steps 1, 0.1, ...,
/// 1e-4 (of the unit moves of phase_directions); of two neighbouring steps whose estimates
/// agree best, the finer one's. Large steps see the flight's nonlinearity (and the knots of
/// its linearly interpolated tables), small ones the rounding of the end state and time.
template <typename Fly>
VecX studied_differences(const Fly& fly, const VecX& x0, const VecX& d) {
  std::vector<VecX> estimates;
  for (double h : {1.0, 1e-1, 1e-2, 1e-3, 1e-4}) {
    const PhaseEnd hi = fly(x0 + h * d);
    const PhaseEnd lo = fly(x0 - h * d);
    VecX e(x0.size() + 1);
    e.head(x0.size()) = (hi.x - lo.x) / (2.0 * h);
    e[x0.size()] = (hi.t - lo.t) / (2.0 * h);
    estimates.push_back(e);
  }
  return testing::studied_estimate(estimates);
}

void check_phase_transition(PhaseSetup& s, const ode::SensitivityEvent& event,
                            const std::string& what) {
  const MatX dx0 = phase_directions(s);
  const ode::Event plain{event.name, event.g, event.dir};
  auto fly = [&](const VecX& x0) {
    ode::StepperOptions so;
    so.step_s = 0.01;
    auto rk4 = ode::make_rk4(so);
    rk4->initialize(*s.system, s.t, x0);
    ode::IntegrateOptions io;
    io.t_end = s.t + 2000.0;
    io.event_time_tol_s = k_event_tol_s;
    const ode::IntegrateResult r =
        ode::integrate(*s.system, *rk4, std::span<const ode::Event>(&plain, 1), io);
    EXPECT_EQ(r.reason, ode::IntegrateResult::Reason::event) << what;
    return PhaseEnd{r.t, r.x};
  };
  FlightTangentSystem tangent(*s.system, 3, flow::DiscreteTangent::zero(0, 3));
  ode::TangentPoint start = ode::TangentPoint::fixed(s.t, s.x, 3);
  start.dx = dx0;
  ode::SensitivityOptions o;
  o.step_s = 0.01;
  o.t_end = s.t + 2000.0;
  o.event_time_tol_s = k_event_tol_s;
  const ode::SensitivityResult r =
      ode::integrate_rk4_sensitivities(tangent, start, std::span(&event, 1), o);
  ASSERT_EQ(r.reason, ode::IntegrateResult::Reason::event);
  const PhaseEnd nominal = fly(s.x);
  EXPECT_EQ(r.end.t, nominal.t) << what;  // the same flight to the bit
  EXPECT_EQ(r.end.x, nominal.x) << what;

  MatX fd_x(s.x.size(), 3);
  MatX fd_t(1, 3);
  for (int j = 0; j < 3; ++j) {
    const VecX d = studied_differences(fly, s.x, dx0.col(j));
    fd_x.col(j) = d.head(s.x.size());
    fd_t(0, j) = d[s.x.size()];
  }
  expect_columns_near(r.end.dx, fd_x, k_phase_rel_tol, what + ": state at the end");
  expect_columns_near(r.end.dt, fd_t, k_phase_rel_tol, what + ": end time");
  EXPECT_GT(fd_t.norm(), 1e-3) << what;  // the end time moves: the event term matters
}

TEST(FlightTangent, StateTransitionOfAPhaseEndingOnAnAltitudeMatchesCentralDifferences) {
  PhaseSetup s = at_phase(3, 4);  // stage2_burn, ends on end.altitude
  const EndCondition& end = s.phase().end.at(0);
  ASSERT_EQ(end.kind, EndCondition::Kind::altitude);
  const ode::SensitivityEvent altitude =
      variable_event(*s.system, s.model->vars().altitude, end.value, end.direction);
  check_phase_transition(s, altitude, "stage2_burn to its altitude");
}

TEST(FlightTangent, StateTransitionOfTheCoastToApogeeMatchesCentralDifferences) {
  PhaseSetup s = at_phase(3, 8);  // coast, ends on end.apogee: r . v falls through 0
  const StateLayout l = s.model->layout();
  ode::SensitivityEvent apogee;
  apogee.name = "apogee";
  apogee.dir = ode::Direction::falling;
  apogee.g = [l](double, const VecX& x) { return x.segment<3>(l.r).dot(x.segment<3>(l.v)); };
  apogee.partials = [l](double, const VecX& x) {
    ode::EventPartials p;
    p.g_x = VecX::Zero(x.size());
    p.g_x.segment<3>(l.r) = x.segment<3>(l.v);
    p.g_x.segment<3>(l.v) = x.segment<3>(l.r);
    return p;
  };
  check_phase_transition(s, apogee, "coast to apogee");
}

}  // namespace
}  // namespace simspace::sim
