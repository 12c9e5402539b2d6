#pragma once
/// A DAVE-ML model compiled for evaluation (docs/dave-ml.md): the file's provenance, its
/// variables and the daveml::Program that computes them. Loading a file reads it, resolves
/// every reference, orders the calculations and functions by their dependencies (refusing a
/// cycle), compiles them into the program and, when the file carries checkData, evaluates every
/// static shot and refuses the model if an output misses its tolerance.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "simspace/daveml/document.hpp"
#include "simspace/daveml/program.hpp"

namespace simspace::daveml {

/// A check-case output without a `tol` must agree to this absolute difference (file units):
/// the files print their values to 6-7 significant digits.
inline constexpr double k_default_check_tolerance = 1e-6;

/// One variable of a compiled model.
struct Variable {
  std::string var_id;  ///< varID
  std::string name;    ///< name attribute
  std::string units;   ///< units attribute, as written (values in the slots are in these units)
  /// Its slot in the program; a calculated variable's is its expression's result (a variable
  /// defined as another, or as a constant, shares that slot).
  std::uint32_t slot = 0;
  /// Neither calculated nor tabulated nor given an initialValue: the caller must set it.
  bool free_input = false;
  /// Calculated or tabulated (its value is the program's result); else an input or constant.
  bool computed = false;
  SourceLocation where;  ///< its variableDef
};

/// See the file comment.
class Model {
 public:
  /// Reads, compiles and checks the DAVE-ML file `file`. Throws InputError (file, line,
  /// element) for everything read_document refuses and for: a duplicate varID, a reference to
  /// an unknown varID, bpID or gtID, a variable both calculated and tabulated, a table whose
  /// size is not the product of its breakpoint counts, more than 3 table dimensions, an
  /// unsupported interpolationType, a MathML operator with the wrong number of operands, a
  /// cycle of varIDs, and a check-case output outside its tolerance (naming the shot). A file
  /// that cannot be read is reported at `named_at` when given (read_document).
  static Model load(const std::filesystem::path& file, const SourceLocation& named_at = {});
  /// As load, from a document already read.
  static Model compile(Document document);

  const std::string& file() const noexcept { return file_; }     ///< the source
  const FileHeader& header() const noexcept { return header_; }  ///< provenance
  const Program& program() const noexcept { return program_; }   ///< the compiled code
  std::span<const Variable> variables() const noexcept { return variables_; }  ///< file order
  std::size_t check_shot_count() const noexcept { return check_shots_; }       ///< shots verified

  /// The variable with varID `var_id`, or nullptr.
  const Variable* find(std::string_view var_id) const;

  /// Evaluates the model once with the given (slot, value in file units) inputs and returns
  /// every slot (for loading and checking; a flight uses program() with its own slots). The
  /// inputs must be slots of variables that are not computed: a computed variable's slot is
  /// that of its expression's result, which may be shared.
  std::vector<double> evaluate(std::span<const std::pair<std::uint32_t, double>> inputs) const;

 private:
  Model() = default;
  void verify(const std::vector<CheckShot>& shots) const;

  std::string file_;
  FileHeader header_;
  Program program_;
  std::vector<Variable> variables_;
  std::unordered_map<std::string, std::size_t> index_;
  std::size_t check_shots_ = 0;
};

}  // namespace simspace::daveml
