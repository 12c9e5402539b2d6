#include "simspace/ode/dopri5_tableau.hpp"
#include "simspace/ode/methods.hpp"
#include "simspace/ode/one_step.hpp"

namespace simspace::ode {
namespace {

using namespace dopri5_tableau;  // c, a, b, e, d of the pair (dopri5_tableau.hpp)

/// Dormand-Prince 5(4): six new evaluations per attempt (the seventh stage is the end
/// derivative, reused as the next step's first), local extrapolation (the fifth-order result is
/// kept), PI step control with Hairer's DOPRI5 exponents (alpha = 0.2 - 0.75 beta, beta = 0.04),
/// and a dense output of order 4 from the stages already computed.
class Dopri5 final : public AdaptiveStepMethod {
 public:
  explicit Dopri5(const StepperOptions& options)
      : AdaptiveStepMethod(
            options,
            StepController{.alpha = 0.17, .beta = 0.04, .min_factor = 0.1, .max_factor = 10.0}) {}
  std::string_view name() const override { return "dopri5"; }
  int order() const override { return 5; }

 private:
  void on_initialize(int n) override {
    for (VecX* k : {&k2_, &k3_, &k4_, &k5_, &k6_, &tmp_, &err_}) k->resize(n);
  }

  double attempt(System& sys, double h, bool& have_derivative) override {
    const VecX& k1 = f_;
    tmp_ = x_ + h * (a21 * k1);
    evaluate(sys, t_ + c2 * h, tmp_, k2_);
    tmp_ = x_ + h * (a31 * k1 + a32 * k2_);
    evaluate(sys, t_ + c3 * h, tmp_, k3_);
    tmp_ = x_ + h * (a41 * k1 + a42 * k2_ + a43 * k3_);
    evaluate(sys, t_ + c4 * h, tmp_, k4_);
    tmp_ = x_ + h * (a51 * k1 + a52 * k2_ + a53 * k3_ + a54 * k4_);
    evaluate(sys, t_ + c5 * h, tmp_, k5_);
    tmp_ = x_ + h * (a61 * k1 + a62 * k2_ + a63 * k3_ + a64 * k4_ + a65 * k5_);
    evaluate(sys, t_ + h, tmp_, k6_);
    x_next_ = x_ + h * (b1 * k1 + b3 * k3_ + b4 * k4_ + b5 * k5_ + b6 * k6_);
    evaluate(sys, t_ + h, x_next_, f_next_);
    err_ = h * (e1 * k1 + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * f_next_);
    have_derivative = true;
    return scaled_error(err_);
  }

  // After acceptance f_prev_ is k1 and f_ is k7 of the last step; k2..k6 are untouched until
  // the next attempt, so the dense output reads them directly.
  void do_interpolate(double t, VecX& x_out) const override {
    const double h = t_ - t_prev_;
    if (h == 0.0) {
      x_out = x_;
      return;
    }
    const double theta = (t - t_prev_) / h;
    const double theta1 = 1.0 - theta;
    // x(theta) = x0 + theta (dx + theta1 (b + theta (dx - h k7 - b + theta1 q))), where
    // dx = x1 - x0, b = h k1 - dx and q = h sum(d_i k_i): Hairer et al.'s CONTD5 arrangement.
    for (Eigen::Index i = 0; i < x_out.size(); ++i) {
      const double dx = x_[i] - x_prev_[i];
      const double b = h * f_prev_[i] - dx;
      const double q = h * (d1 * f_prev_[i] + d3 * k3_[i] + d4 * k4_[i] + d5 * k5_[i] +
                            d6 * k6_[i] + d7 * f_[i]);
      const double c = dx - h * f_[i] - b;
      x_out[i] = x_prev_[i] + theta * (dx + theta1 * (b + theta * (c + theta1 * q)));
    }
  }

  VecX k2_, k3_, k4_, k5_, k6_, tmp_, err_;
};

}  // namespace

std::unique_ptr<Stepper> make_dopri5(const StepperOptions& options) {
  return std::make_unique<Dopri5>(options);
}

}  // namespace simspace::ode
