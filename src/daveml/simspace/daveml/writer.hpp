#pragma once
/// Writing DAVE-ML (DAVEfunc) files: constants, inputs, MathML calculations and gridded-table
/// functions, in the subset daveml::read_document reads back (docs/dave-ml.md). Numbers are
/// written in the shortest form that reads back to the same double, so a model written and
/// read again computes the same values.

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace simspace::daveml {

/// MathML `<ci>id</ci>`.
std::string ci(std::string_view var_id);
/// MathML `<cn>value</cn>`, round-trip exact.
std::string cn(double value);
/// MathML `<apply><op/>args...</apply>`.
std::string apply(std::string_view op, std::initializer_list<std::string> args);

/// One axis of a written table.
struct WrittenAxis {
  std::string var_id;               ///< the independent variable
  std::string units;                ///< its units (the breakpoints' units)
  std::vector<double> breakpoints;  ///< strictly increasing
  bool extrapolate = false;         ///< extrapolate="both" (linear) instead of "neither" (hold)
  bool floor = false;               ///< interpolationType="floor" (step) instead of linear
};

/// A DAVEfunc document under construction; see the file comment.
class Writer {
 public:
  /// A model called `name` (fileHeader name) with `description`.
  Writer(std::string name, std::string description);

  /// A constant (initialValue), marked isOutput.
  void constant(const std::string& var_id, std::string_view units, double value);
  /// An input (isInput): a value the caller sets.
  void input(const std::string& var_id, std::string_view units);
  /// A variable calculated by the MathML content expression `mathml` (apply/ci/cn...).
  void calculation(const std::string& var_id, std::string_view units, const std::string& mathml);
  /// A variable tabulated over `axes` (row-major `data`, the last axis fastest).
  void table(const std::string& var_id, std::string_view units,
             const std::vector<WrittenAxis>& axes, const std::vector<double>& data);

  /// The document's text.
  std::string xml() const;
  /// Writes the document to `file`; InputError naming the file if it cannot.
  void save(const std::filesystem::path& file) const;

 private:
  std::string name_;
  std::string description_;
  std::string variables_;
  std::string breakpoints_;
  std::string functions_;
  int breakpoint_sets_ = 0;
};

}  // namespace simspace::daveml
