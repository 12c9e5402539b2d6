#pragma once
/// Named variables of the per-step computation and the flat workspace that holds their values
/// (paper §2.6: the set M of all variables the functions S_j involve). A registry is built once,
/// before a run, and is then immutable; a Workspace is the mutable per-run data sized from it
/// (the Pinocchio model/data split), so many workspaces can share one registry.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace simspace::flow {

class DiscreteState;

/// Handle to one variable of a VariableRegistry: its position in declaration order. Cheap to
/// copy; meaningful only with the registry (or a Workspace built from it) that issued it.
struct VarId {
  /// Declaration index, 0-based; k_invalid for a handle that names no variable.
  std::size_t index = k_invalid;
  /// Index of a default-constructed handle.
  static constexpr std::size_t k_invalid = static_cast<std::size_t>(-1);

  /// Same variable (same index).
  friend bool operator==(VarId, VarId) = default;
  /// Declaration order, so handles can be sorted and kept in ordered sets.
  friend auto operator<=>(VarId, VarId) = default;
};

/// What a registry knows about one variable.
struct VariableInfo {
  std::string name;         ///< unique name, no white space, e.g. "v_rel_body_m_s"
  std::size_t offset = 0;   ///< first slot in the workspace array
  std::size_t size = 0;     ///< number of doubles (1 scalar, 3 vector, 4 quaternion, 9 matrix)
  std::string unit;         ///< SI unit as text, e.g. "m/s"; "1" for dimensionless
  std::string description;  ///< one line, including the frame when the value has one
  /// NaN is a legitimate value (the quantity is undefined there: the speed of sound and the
  /// Mach number in vacuum); the run's finiteness checks skip it.
  bool may_be_undefined = false;
};

/// Named slots in one flat array of doubles, in declaration order (offsets are contiguous).
class VariableRegistry {
 public:
  /// Declares a variable of `size` doubles. Throws InputError (key = name) when the name is
  /// empty, contains white space or is already declared, or when size < 1.
  VarId add(std::string name, int size, std::string unit, std::string description);

  /// Marks `id` as a variable whose value may be NaN where it is undefined (VariableInfo).
  void allow_undefined(VarId id);
  /// Whether `id` was marked by allow_undefined. Throws InputError for a foreign id.
  bool may_be_undefined(VarId id) const { return info(id).may_be_undefined; }

  /// The variable called `name`. Throws InputError naming the unknown variable and, when the
  /// registry is not empty, the declared name closest to it (Levenshtein distance).
  VarId find(std::string_view name) const;

  /// True when a variable called `name` is declared.
  bool contains(std::string_view name) const noexcept;

  /// First slot of the variable in the workspace array. Throws InputError for a foreign id.
  std::size_t offset(VarId id) const { return info(id).offset; }
  /// Number of doubles of the variable. Throws InputError for a foreign id.
  std::size_t size(VarId id) const { return info(id).size; }
  /// Name of the variable. Throws InputError for a foreign id.
  const std::string& name(VarId id) const { return info(id).name; }
  /// SI unit text of the variable. Throws InputError for a foreign id.
  const std::string& unit(VarId id) const { return info(id).unit; }
  /// One-line description of the variable. Throws InputError for a foreign id.
  const std::string& description(VarId id) const { return info(id).description; }
  /// Everything known about the variable. Throws InputError when `id` is not from this registry.
  const VariableInfo& info(VarId id) const;

  /// Number of declared variables.
  std::size_t count() const noexcept { return variables_.size(); }
  /// Number of doubles of all variables together (the workspace length).
  std::size_t total_size() const noexcept { return total_size_; }

  /// Iteration over the variables in declaration order; the i-th element has VarId{i}.
  std::vector<VariableInfo>::const_iterator begin() const noexcept { return variables_.begin(); }
  /// End of the iteration over the variables.
  std::vector<VariableInfo>::const_iterator end() const noexcept { return variables_.end(); }

 private:
  std::vector<VariableInfo> variables_;
  std::size_t total_size_ = 0;
};

/// The context of one flight's evaluations: the values of every variable of one registry in
/// one flat array, allocated once at construction (no accessor allocates), and the discrete
/// state the blocks read (attached parts, ignitions, cut-offs, the phase), whose version the
/// flight's memo compares. Every value starts as quiet NaN so that a variable read before
/// anything wrote it (a missing initial value) shows up in the results.
class Workspace {
 public:
  /// A workspace laid out as `registry` is (the registry need not outlive it).
  explicit Workspace(const VariableRegistry& registry);

  /// Sets the discrete state the blocks read (not owned: it outlives the evaluations).
  void set_discrete(const DiscreteState& discrete) noexcept { discrete_ = &discrete; }
  /// The discrete state set by set_discrete; NumericalError when none is.
  const DiscreteState& discrete() const {
    if (!discrete_) [[unlikely]]
      throw_no_discrete();
    return *discrete_;
  }

  /// The value of a scalar variable. Throws InputError when `id` is foreign or not of size 1.
  double& scalar(VarId id) { return values_[scalar_offset(id)]; }
  /// The value of a scalar variable (read only). Same checks as the mutable overload.
  double scalar(VarId id) const { return values_[scalar_offset(id)]; }

  /// The slots of a variable of any size. Throws InputError when `id` is foreign.
  std::span<double> view(VarId id) {
    const Slot s = slot(id);
    return {values_.data() + s.offset, s.size};
  }
  /// The slots of a variable of any size (read only). Throws InputError when `id` is foreign.
  std::span<const double> view(VarId id) const {
    const Slot s = slot(id);
    return {values_.data() + s.offset, s.size};
  }

  /// The whole array, in the registry's layout (for recorders and state copies).
  std::span<double> values() noexcept { return values_; }
  /// The whole array, read only.
  std::span<const double> values() const noexcept { return values_; }

  /// Number of variables of the registry this workspace was built from.
  std::size_t count() const noexcept { return slots_.size(); }
  /// Number of doubles in the array.
  std::size_t total_size() const noexcept { return values_.size(); }

 private:
  struct Slot {
    std::size_t offset;
    std::size_t size;
  };
  // Inline: every block reads and writes through these, several times per evaluation, so the
  // checks stay but the calls do not; the throwing paths are out of line.
  Slot slot(VarId id) const {
    if (id.index >= slots_.size()) [[unlikely]]
      throw_foreign(id);
    return slots_[id.index];
  }
  std::size_t scalar_offset(VarId id) const {
    const Slot s = slot(id);
    if (s.size != 1) [[unlikely]]
      throw_not_scalar(id, s.size);
    return s.offset;
  }
  [[noreturn]] void throw_foreign(VarId id) const;
  [[noreturn]] static void throw_not_scalar(VarId id, std::size_t size);
  [[noreturn]] static void throw_no_discrete();

  std::vector<Slot> slots_;
  std::vector<double> values_;
  const DiscreteState* discrete_ = nullptr;
};

}  // namespace simspace::flow
