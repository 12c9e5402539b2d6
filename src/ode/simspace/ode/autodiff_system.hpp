#pragma once
/// Exact tangents by forward-mode automatic differentiation (Eigen's AutoDiffScalar) of a
/// right-hand side, an event function, a jump map or a terminal quantity written as templates
/// on the scalar type, as the equations of dynamics/ are (Drake's T-templated systems).
///
/// The m directions of a tangent evaluation are seeded at once (vector mode): t carries dt,
/// x_i the row i of dx, p_j the unit vector e_j; one evaluation of the template then gives
/// f_t dt + f_x dx + f_p for all m columns, exact to rounding.
///
/// A Model is a copyable object with
///   int dimension() const;
///   template <class T> void operator()(const T& t, const VecT<T>& x, const VecT<T>& p,
///                                      VecT<T>& dxdt) const;   // dxdt sized n
/// and a scalar function F (event, terminal quantity) has
///   template <class T> T operator()(const T& t, const VecT<T>& x, const VecT<T>& p) const.

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include <string>
#include <utility>

#include "simspace/ode/sensitivity.hpp"

namespace simspace::ode {

/// A vector of run-time size of scalar type T.
template <typename T>
using VecT = Eigen::Matrix<T, Eigen::Dynamic, 1>;

/// The automatic-differentiation scalar of this header.
using AutoDiff = Eigen::AutoDiffScalar<Eigen::VectorXd>;

namespace autodiff_detail {

/// (t, x, p) as AD values carrying the tangent point's total derivatives (m directions).
struct Seeded {
  AutoDiff t;
  VecT<AutoDiff> x;
  VecT<AutoDiff> p;
};

inline Seeded seed_tangent(double t, const VecX& x, const RowVecX& dt, const MatX& dx,
                           const VecX& p) {
  const Eigen::Index m = p.size();
  Seeded s{AutoDiff(t, dt.transpose()), VecT<AutoDiff>(x.size()), VecT<AutoDiff>(m)};
  for (Eigen::Index i = 0; i < x.size(); ++i) s.x[i] = AutoDiff(x[i], dx.row(i).transpose());
  for (Eigen::Index j = 0; j < m; ++j) s.p[j] = AutoDiff(p[j], m, j);
  return s;
}

/// The derivative row of an AD value (zero for a constant, whose derivative vector is empty).
inline RowVecX derivative_row(const AutoDiff& v, Eigen::Index m) {
  if (v.derivatives().size() == 0) return RowVecX::Zero(m);
  return v.derivatives().transpose();
}

}  // namespace autodiff_detail

/// A SensitivitySystem from a Model and its parameter values p.
template <typename Model>
class AutoDiffSystem final : public SensitivitySystem {
 public:
  AutoDiffSystem(Model model, VecX p) : model_(std::move(model)), p_(std::move(p)) {}

  int dimension() const override { return model_.dimension(); }
  int parameters() const override { return static_cast<int>(p_.size()); }
  const VecX& parameter_values() const { return p_; }

  void derivatives(double t, const VecX& x, VecX& dxdt) override {
    VecT<double> out(x.size());
    model_(t, x, p_, out);
    dxdt = out;
  }

  void tangent_derivatives(double t, const VecX& x, const RowVecX& dt, const MatX& dx,
                           VecX& dxdt, MatX& d_dxdt) override {
    const autodiff_detail::Seeded s = autodiff_detail::seed_tangent(t, x, dt, dx, p_);
    VecT<AutoDiff> out(x.size());
    model_(s.t, s.x, s.p, out);
    for (Eigen::Index i = 0; i < x.size(); ++i) {
      dxdt[i] = out[i].value();
      d_dxdt.row(i) = autodiff_detail::derivative_row(out[i], p_.size());
    }
  }

 private:
  Model model_;
  VecX p_;
};

/// The total derivative d F / dp = F_t dt + F_x dx + F_p of a scalar function at a tangent
/// point (a terminal quantity: an orbital element, an altitude, a mass at the end).
template <typename F>
RowVecX total_derivative(const F& f, const TangentPoint& point, const VecX& p) {
  const autodiff_detail::Seeded s =
      autodiff_detail::seed_tangent(point.t, point.x, point.dt, point.dx, p);
  return autodiff_detail::derivative_row(f(s.t, s.x, s.p), p.size());
}

/// A jump of the state at an instant, x+ = phi(t, x-, p) (a jettison, a mass reset), applied
/// to a tangent point: dx+ = phi_t dt + phi_x dx- + phi_p; t and dt unchanged. Phi is a
/// Model-like functor writing x+ (sized n) from (t, x-, p).
template <typename Phi>
TangentPoint apply_jump(const Phi& phi, const TangentPoint& point, const VecX& p) {
  const autodiff_detail::Seeded s =
      autodiff_detail::seed_tangent(point.t, point.x, point.dt, point.dx, p);
  VecT<AutoDiff> out(point.x.size());
  phi(s.t, s.x, s.p, out);
  TangentPoint next = point;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    next.x[i] = out[i].value();
    next.dx.row(i) = autodiff_detail::derivative_row(out[i], p.size());
  }
  return next;
}

/// A SensitivityEvent g(t, x; p) = 0 whose partials come from automatic differentiation of
/// the template G (n + 1 + m directions: t, x, p).
template <typename G>
SensitivityEvent autodiff_event(std::string name, G g, VecX p, Direction dir) {
  SensitivityEvent e;
  e.name = std::move(name);
  e.dir = dir;
  e.g = [g, p](double t, const VecX& x) { return g(t, VecT<double>(x), p); };
  e.partials = [g, p](double t, const VecX& x) {
    const Eigen::Index n = x.size();
    const Eigen::Index m = p.size();
    const Eigen::Index d = 1 + n + m;
    const AutoDiff t_ad(t, d, 0);
    VecT<AutoDiff> x_ad(n);
    VecT<AutoDiff> p_ad(m);
    for (Eigen::Index i = 0; i < n; ++i) x_ad[i] = AutoDiff(x[i], d, 1 + i);
    for (Eigen::Index j = 0; j < m; ++j) p_ad[j] = AutoDiff(p[j], d, 1 + n + j);
    const AutoDiff v = g(t_ad, x_ad, p_ad);
    const RowVecX all = autodiff_detail::derivative_row(v, d);
    EventPartials out;
    out.g_t = all[0];
    out.g_x = all.segment(1, n).transpose();
    out.g_p = all.segment(1 + n, m);
    return out;
  };
  return e;
}

}  // namespace simspace::ode
