#pragma once
/// N-dimensional look-up tables of the interpolation bank (paper §2.7: thrust, aerodynamic
/// coefficients, inertia and centre of pressure as functions of Mach number, angle of attack
/// or time). A table is immutable after construction; lookups are const, allocate nothing
/// and keep no state, so one table serves many threads. A caller that looks up a slowly
/// moving point keeps a Hint, which makes the interval search start from the last interval.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/math/interp/method.hpp"

namespace simspace::interp {

/// A lookup outside an axis whose policy is Extrapolation::error, or a NaN coordinate (on
/// any axis, whatever its policy). A numerical outcome of a run, not an input error: the
/// message names the table, the axis, the value and the axis range.
class OutOfRange : public NumericalError {
 public:
  /// `lower`/`upper` are the axis range and `value` the offending coordinate, in axis units.
  OutOfRange(const std::string& table, const std::string& axis, const std::string& unit,
             double value, double lower, double upper);

  const std::string& table() const noexcept { return table_; }  ///< the table's name
  const std::string& axis() const noexcept { return axis_; }    ///< the axis's name
  double value() const noexcept { return value_; }              ///< the rejected coordinate

 private:
  std::string table_;
  std::string axis_;
  double value_;
};

/// Caller-owned search state for one table: index[k] is the interval [b_i, b_{i+1}] of axis k
/// found by the previous lookup. Any value is valid (a stale or out-of-range index only costs a
/// full binary search); results never depend on it.
template <std::size_t N>
struct Hint {
  std::array<std::size_t, N> index{};  ///< last interval per axis
};

/// A table of one value over N axes (N = 1, 2, 3), interpolated by the tensor product of a
/// 1-D method per axis (multilinear when every axis is linear).
///
/// Per-axis method semantics (see Method):
/// - step: the value of the breakpoint at or below x (zero-order hold).
/// - linear: the chord of the interval containing x.
/// - lagrangeN: the degree-N polynomial through N + 1 consecutive breakpoints around the
///   interval [b_i, b_{i+1}] containing x: (N - 1) / 2 extra points each side for odd N; for
///   even N the odd extra point goes to the side whose candidate point is nearer the interval's
///   midpoint (left on a tie). The stencil is shifted inward near the ends. Because it depends
///   only on the interval and not on x within it, the interpolant is continuous at breakpoints.
/// - akima: Akima's (1970) piecewise cubic, C1, on the window b_{i-2} .. b_{i+3}, with his
///   end-point extension of the chords; on a 2-point axis it is linear.
/// In N-D the method of the last axis is applied first along each needed slice of the data,
/// then the next axis to the left on the results, and so on (for Akima the result depends on
/// that order; for the others it does not).
///
/// Outside an axis range the axis's Extrapolation applies: clamp evaluates at the end
/// breakpoint; linear adds (x - end) times the end slope of that axis's interpolant (the end
/// chord for linear, the derivative of the end polynomial for lagrangeN, Akima's end node
/// slope for akima, zero for step, which therefore holds its end value); error throws
/// OutOfRange. An axis with a single breakpoint is a constant along it for every coordinate.
template <std::size_t N>
class Table {
  static_assert(N >= 1 && N <= 3, "tables have 1, 2 or 3 axes");

 public:
  using Point = std::array<double, N>;  ///< one coordinate per axis, in the axes' units

  /// A table named `name` (used as the key of every error it raises) over `axes`, with
  /// `data` in row-major order (last axis fastest) and size = product of the axis sizes, in
  /// `value_unit`. Every axis is interpolated by `method`. Throws InputError(name, ...) when
  /// the name is empty, an axis is empty, not strictly increasing or not finite, the data
  /// size is wrong or holds NaN/inf, or an axis with more than one point has fewer than
  /// min_points(method).
  Table(std::string name, std::array<Axis, N> axes, std::vector<double> data, Method method,
        std::string value_unit = {});
  /// As above with one method per axis.
  Table(std::string name, std::array<Axis, N> axes, std::vector<double> data,
        std::array<Method, N> methods, std::string value_unit = {});

  /// The interpolated value at `x` (value_unit). Throws OutOfRange as described above.
  double operator()(const Point& x) const { return evaluate(x, nullptr, N); }
  /// As above, starting each axis's search from `hint` and updating it.
  double operator()(const Point& x, Hint<N>& hint) const {
    return evaluate(x, hint.index.data(), N);
  }
  /// 1-D lookup.
  template <std::size_t M = N>
    requires(M == 1)
  double operator()(double x) const { return evaluate(Point{x}, nullptr, N); }
  /// 1-D lookup with a hint.
  template <std::size_t M = N>
    requires(M == 1)
  double operator()(double x, Hint<N>& hint) const {
    return evaluate(Point{x}, hint.index.data(), N);
  }
  /// 2-D lookup; x on axis 0, y on axis 1.
  template <std::size_t M = N>
    requires(M == 2)
  double operator()(double x, double y) const {
    return evaluate(Point{x, y}, nullptr, N);
  }
  /// 2-D lookup with a hint.
  template <std::size_t M = N>
    requires(M == 2)
  double operator()(double x, double y, Hint<N>& hint) const {
    return evaluate(Point{x, y}, hint.index.data(), N);
  }
  /// 3-D lookup; x, y, z on axes 0, 1, 2.
  template <std::size_t M = N>
    requires(M == 3)
  double operator()(double x, double y, double z) const {
    return evaluate(Point{x, y, z}, nullptr, N);
  }
  /// 3-D lookup with a hint.
  template <std::size_t M = N>
    requires(M == 3)
  double operator()(double x, double y, double z, Hint<N>& hint) const {
    return evaluate(Point{x, y, z}, hint.index.data(), N);
  }

  /// Partial derivative of the interpolant along `axis` at `x` (value_unit per axis unit):
  /// the derivative of that axis's 1-D method (zero for step, the chord slope for linear, the
  /// right-hand interval's slope at a breakpoint), zero outside a clamped range, the end slope
  /// outside a linearly extrapolated range. Throws InputError if axis >= N.
  double partial(const Point& x, std::size_t axis) const;
  /// 1-D derivative df/dx, e.g. a thrust rate from a thrust-versus-time table.
  template <std::size_t M = N>
    requires(M == 1)
  double derivative(double x) const { return evaluate(Point{x}, nullptr, 0); }
  /// 1-D derivative with a hint.
  template <std::size_t M = N>
    requires(M == 1)
  double derivative(double x, Hint<N>& hint) const {
    return evaluate(Point{x}, hint.index.data(), 0);
  }

  const std::string& name() const noexcept { return name_; }              ///< table name
  const std::array<Axis, N>& axes() const noexcept { return axes_; }      ///< the axes
  const std::string& value_unit() const noexcept { return value_unit_; }  ///< unit of values
  /// The method of axis 0 (the method of every axis when built with one method).
  Method method() const noexcept { return methods_[0]; }
  const std::array<Method, N>& methods() const noexcept { return methods_; }  ///< per axis
  const std::vector<double>& data() const noexcept { return data_; }          ///< row-major values

 private:
  /// What a lookup needs per axis beyond the breakpoints, computed once at construction.
  struct AxisPlan {
    Method method = Method::linear;  ///< effective method (akima on 2 points -> linear)
    std::size_t width = 1;           ///< Lagrange stencil size (N + 1)
    std::vector<std::size_t> first;  ///< Lagrange: first stencil node per interval
    std::vector<double> inv_denom;   ///< Lagrange: width inverse denominators per interval
  };

  /// Value (derivative_axis == N) or partial derivative along derivative_axis at x.
  double evaluate(const Point& x, std::size_t* hint, std::size_t derivative_axis) const;
  void validate() const;
  void plan_axes();

  std::string name_;
  std::array<Axis, N> axes_;
  std::vector<double> data_;
  std::array<Method, N> methods_;
  std::string value_unit_;
  std::array<AxisPlan, N> plans_;
  std::array<std::size_t, N> strides_{};  ///< data offset of one step along each axis
};

using Table1D = Table<1>;  ///< a table over one axis (e.g. thrust versus time)
using Table2D = Table<2>;  ///< a table over two axes (e.g. drag versus Mach and alpha)
using Table3D = Table<3>;  ///< a table over three axes
using Hint1D = Hint<1>;    ///< search hint of a Table1D
using Hint2D = Hint<2>;    ///< search hint of a Table2D
using Hint3D = Hint<3>;    ///< search hint of a Table3D

extern template class Table<1>;
extern template class Table<2>;
extern template class Table<3>;

}  // namespace simspace::interp
