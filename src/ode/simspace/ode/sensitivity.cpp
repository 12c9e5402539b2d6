#include "simspace/ode/sensitivity.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/ode/crossing.hpp"
#include "simspace/ode/one_step.hpp"
#include "simspace/ode/stepper.hpp"

namespace simspace::ode {

TangentPoint TangentPoint::fixed(double t, const VecX& x, int m) {
  return TangentPoint{t, x, RowVecX::Zero(m), MatX::Zero(x.size(), m)};
}

HermiteTangent hermite_tangent(double t, const TangentPoint& a, const VecX& fa, const MatX& dfa,
                               const TangentPoint& b, const VecX& fb, const MatX& dfb) {
  const double h = b.t - a.t;
  const double theta = (t - a.t) / h;
  const double u = 1.0 - theta;
  // Basis of one_step.hpp's hermite_cubic (the slope ones without their factor h) and their
  // derivatives in theta.
  const double h00 = (1.0 + 2.0 * theta) * u * u;
  const double b10 = theta * u * u;
  const double h01 = theta * theta * (3.0 - 2.0 * theta);
  const double b11 = -theta * theta * u;
  const double h00_d = -6.0 * theta * u;
  const double b10_d = u * (1.0 - 3.0 * theta);
  const double h01_d = 6.0 * theta * u;
  const double b11_d = theta * (3.0 * theta - 2.0);

  HermiteTangent out;
  out.x = h00 * a.x + (b10 * h) * fa + h01 * b.x + (b11 * h) * fb;
  out.x_t = (h00_d / h) * a.x + b10_d * fa + (h01_d / h) * b.x + b11_d * fb;
  const RowVecX dh = b.dt - a.dt;
  out.dx = h00 * a.dx + h01 * b.dx + h * (b10 * dfa + b11 * dfb) + (b10 * fa + b11 * fb) * dh -
           out.x_t * (a.dt + theta * dh);
  return out;
}

namespace {

/// The slope of a point and its tangent: f(t, x) and f_t dt + f_x dx + f_p.
struct Slope {
  VecX f;
  MatX df;
};

/// The rk4 of rk4.cpp (same expressions, so the same values to the bit) with the tangents of
/// each stage.
class TangentRk4 {
 public:
  TangentRk4(SensitivitySystem& sys, int n, int m) : sys_(sys), n_(n), m_(m) {}

  /// The slope at p into `out` (its storage reused from step to step).
  void slope(const TangentPoint& p, Slope& out) { evaluate(p.t, p.x, p.dt, p.dx, out); }

  /// The step of size h (tangent dh) from a, whose slope is sa, into b.
  void step(const TangentPoint& a, const Slope& sa, double h, const RowVecX& dh, TangentPoint& b) {
    const VecX& k1 = sa.f;
    const MatX& dk1 = sa.df;
    const double t_half = a.t + 0.5 * h;
    const RowVecX dt_half = a.dt + 0.5 * dh;
    x_ = a.x + (0.5 * h) * k1;
    dx_ = a.dx + (0.5 * h) * dk1 + 0.5 * k1 * dh;
    evaluate(t_half, x_, dt_half, dx_, k2_);
    x_ = a.x + (0.5 * h) * k2_.f;
    dx_ = a.dx + (0.5 * h) * k2_.df + 0.5 * k2_.f * dh;
    evaluate(t_half, x_, dt_half, dx_, k3_);
    x_ = a.x + h * k3_.f;
    dx_ = a.dx + h * k3_.df + k3_.f * dh;
    evaluate(a.t + h, x_, a.dt + dh, dx_, k4_);
    const VecX sum = k1 + 2.0 * (k2_.f + k3_.f) + k4_.f;
    const MatX dsum = dk1 + 2.0 * (k2_.df + k3_.df) + k4_.df;
    b.t = a.t + h;
    b.dt = a.dt + dh;
    b.x = a.x + (h / 6.0) * sum;
    b.dx = a.dx + (h / 6.0) * dsum + (sum / 6.0) * dh;
  }

  long evaluations() const { return evaluations_; }

 private:
  void evaluate(double t, const VecX& x, const RowVecX& dt, const MatX& dx, Slope& out) {
    out.f.resize(n_);
    out.df.resize(n_, m_);
    sys_.tangent_derivatives(t, x, dt, dx, out.f, out.df);
    ++evaluations_;
    if (!out.f.allFinite() || !out.df.allFinite()) {
      throw NumericalError(fmt::format("the right-hand side or its tangent is not finite at "
                                       "t = {} s",
                                       t));
    }
  }

  SensitivitySystem& sys_;
  int n_;
  int m_;
  long evaluations_ = 0;
  VecX x_;
  MatX dx_;
  Slope k2_, k3_, k4_;
};

void check(const SensitivitySystem& sys, const TangentPoint& start,
           std::span<const SensitivityEvent> events, const SensitivityOptions& o) {
  const int n = sys.dimension();
  const int m = sys.parameters();
  if (start.x.size() != n || start.dt.size() != m || start.dx.rows() != n || start.dx.cols() != m) {
    throw InputError("start", fmt::format("expected a state of {} and tangents of {} "
                                          "parameters, got {} and {} x {}",
                                          n, m, start.x.size(), start.dx.rows(), start.dx.cols()));
  }
  if (!(o.step_s > 0.0) || !std::isfinite(o.step_s)) {
    throw InputError("step_s", fmt::format("expected a step > 0 s, got {}", o.step_s));
  }
  if (!(o.t_end >= start.t) || !std::isfinite(o.t_end)) {
    throw InputError("t_end", fmt::format("expected a finite time >= the start's {} s, got {} s",
                                          start.t, o.t_end));
  }
  if (o.dt_end.size() != 0 && o.dt_end.size() != m) {
    throw InputError("dt_end", fmt::format("expected {} derivatives, got {}", m,
                                           o.dt_end.size()));
  }
  if (!(o.event_time_tol_s > 0.0) || !(o.output_interval_s >= 0.0) || o.max_steps <= 0) {
    throw InputError("event_time_tol_s",
                     "expected an event tolerance > 0 s, an output interval >= 0 s and "
                     "max_steps > 0");
  }
  for (const SensitivityEvent& e : events) {
    if (!e.g || !e.partials) {
      throw InputError("events", fmt::format("event '{}' has no function or no partials",
                                             e.name));
    }
  }
}

/// The end of an event at t_e on the step [a, b]: the dense output there with the tangent of
/// the event time (the implicit function theorem on g(t_e, H(t_e)) = 0).
TangentPoint event_point(const SensitivityEvent& event, double t_e, const TangentPoint& a,
                         const Slope& sa, const TangentPoint& b, const Slope& sb) {
  const HermiteTangent hermite = hermite_tangent(t_e, a, sa.f, sa.df, b, sb.f, sb.df);
  const EventPartials p = event.partials(t_e, hermite.x);
  const double rate = p.g_t + p.g_x.dot(hermite.x_t);
  if (!(std::abs(rate) > 0.0) || !std::isfinite(rate)) {
    throw NumericalError(fmt::format("event '{}' at t = {} s: the crossing is tangential "
                                     "(dg/dt = {}), its time has no derivative",
                                     event.name, t_e, rate));
  }
  RowVecX numerator = p.g_x.transpose() * hermite.dx;
  if (p.g_p.size() != 0) numerator += p.g_p;
  TangentPoint out;
  out.t = t_e;
  out.dt = -numerator / rate;
  out.x = t_e == b.t ? b.x : hermite.x;
  out.dx = hermite.dx + hermite.x_t * out.dt;
  return out;
}

}  // namespace

SensitivityResult integrate_rk4_sensitivities(SensitivitySystem& sys, const TangentPoint& start,
                                              std::span<const SensitivityEvent> events,
                                              const SensitivityOptions& options) {
  check(sys, start, events, options);
  const int m = sys.parameters();
  const RowVecX dt_end = options.dt_end.size() == m ? options.dt_end : RowVecX::Zero(m);
  TangentRk4 rk4(sys, sys.dimension(), m);
  SensitivityResult result;
  auto finish = [&](IntegrateResult::Reason reason, TangentPoint end, int index) {
    result.reason = reason;
    result.end = std::move(end);
    result.event_index = index;
    result.evaluations = rk4.evaluations();
    if (options.observer && options.observe_end) options.observer(result.end);
    return result;
  };

  TangentPoint a = start;
  Slope sa;
  rk4.slope(a, sa);
  TangentPoint b;
  Slope sb;

  // The grid of integrate(): t0 + k I (k >= 0), or origin + k I strictly after t0.
  const double interval = options.output_interval_s;
  const bool periodic = interval > 0.0 && static_cast<bool>(options.observer);
  const bool anchored = std::isfinite(options.output_origin_s);
  const double origin = anchored ? options.output_origin_s : start.t;
  long k_out = 0;
  if (anchored && periodic) {
    k_out = static_cast<long>(std::floor((start.t - origin) / interval));
    while (origin + k_out * interval <= start.t) ++k_out;
  }
  auto emit_before = [&](double t_stop) {
    if (!periodic) return;
    for (double t_out = origin + k_out * interval; t_out < t_stop && t_out <= b.t;
         t_out = origin + (++k_out) * interval) {
      HermiteTangent hermite = hermite_tangent(t_out, a, sa.f, sa.df, b, sb.f, sb.df);
      TangentPoint sample{t_out, t_out == b.t ? b.x : hermite.x, RowVecX::Zero(m),
                          std::move(hermite.dx)};
      options.observer(sample);
    }
  };

  if (options.t_end == start.t) return finish(IntegrateResult::Reason::reached_end, a, -1);
  std::vector<double> g_start(events.size());
  std::vector<double> g_end(events.size());
  for (std::size_t i = 0; i < events.size(); ++i) g_start[i] = events[i].g(a.t, a.x);
  VecX x_dense(a.x.size());
  const RowVecX no_dh = RowVecX::Zero(m);

  while (result.steps < options.max_steps) {
    const double h = clip_step(a.t, options.step_s, options.t_end);
    const bool lands = h == options.t_end - a.t;
    rk4.step(a, sa, h, lands ? RowVecX(dt_end - a.dt) : no_dh, b);
    if (!b.x.allFinite()) {
      throw NumericalError(fmt::format("the state is not finite at t = {} s", b.t));
    }
    rk4.slope(b, sb);
    ++result.steps;

    int first = -1;
    double t_first = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < events.size(); ++i) {
      g_end[i] = events[i].g(b.t, b.x);
      if (!crossing::crossed(events[i].dir, g_start[i], g_end[i])) continue;
      auto g_of_t = [&](double t) {
        hermite_cubic((t - a.t) / (b.t - a.t), b.t - a.t, a.x, sa.f, b.x, sb.f, x_dense);
        return events[i].g(t, x_dense);
      };
      const double tol = std::max(options.event_time_tol_s,
                                  4.0 * std::numeric_limits<double>::epsilon() * std::abs(b.t));
      const double t_root =
          crossing::locate_crossing(g_of_t, a.t, g_start[i], b.t, g_end[i], tol);
      if (t_root < t_first) {
        t_first = t_root;
        first = static_cast<int>(i);
      }
    }
    if (first >= 0) {
      emit_before(t_first);
      return finish(IntegrateResult::Reason::event,
                    event_point(events[first], t_first, a, sa, b, sb), first);
    }
    emit_before(options.t_end);
    if (b.t >= options.t_end) return finish(IntegrateResult::Reason::reached_end, b, -1);
    std::swap(a, b);
    std::swap(sa, sb);
    g_start.swap(g_end);
  }
  return finish(IntegrateResult::Reason::max_steps, a, -1);
}

}  // namespace simspace::ode
