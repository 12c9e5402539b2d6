#include "simspace/io/config_node.hpp"

#include <fmt/ranges.h>

#include <charconv>
#include <optional>
#include <system_error>
#include <unordered_map>
#include <utility>

#include "simspace/core/text.hpp"

namespace simspace::io {

namespace {

/// A value the user wrote, quoted, cut to its first characters and with control bytes
/// escaped (core/text.hpp).
std::string in_quotes(std::string_view text) {
  return quoted_value(text);
}

std::string join(std::initializer_list<std::string_view> words) {
  return fmt::format("{}", fmt::join(words, ", "));
}

/// Parses the whole of `text` as an int; false if anything is left over or it overflows.
bool parse_int(const std::string& text, int& value) {
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') {
    ++first;
  }
  const auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc{} && ptr == last && first != last;
}

}  // namespace

ConfigNode ConfigNode::make_null(SourceLocation where) {
  return ConfigNode(Kind::null, std::move(where));
}

ConfigNode ConfigNode::make_scalar(std::string text, SourceLocation where) {
  ConfigNode node(Kind::scalar, std::move(where));
  node.scalar_ = std::move(text);
  return node;
}

ConfigNode ConfigNode::make_sequence(SourceLocation where) {
  return ConfigNode(Kind::sequence, std::move(where));
}

ConfigNode ConfigNode::make_map(SourceLocation where) {
  return ConfigNode(Kind::map, std::move(where));
}

// ---- Errors and descriptions ----------------------------------------------------------------

void ConfigNode::fail(const std::string& message) const {
  throw InputError(where_, message);
}

std::string ConfigNode::child_key(std::string_view key) const {
  return where_.key.empty() ? std::string(key) : where_.key + "." + std::string(key);
}

std::string ConfigNode::describe_value() const {
  switch (kind_) {
    case Kind::null:
      return "nothing (null)";
    case Kind::scalar:
      return in_quotes(scalar_);
    case Kind::sequence:
      return "a sequence";
    case Kind::map:
      return "a map";
  }
  return "an unknown node";
}

const std::string& ConfigNode::scalar_for(std::string_view expected) const {
  used_ = true;
  if (kind_ != Kind::scalar) {
    fail("expected " + std::string(expected) + ", got " + describe_value());
  }
  return scalar_;
}

// ---- Maps -----------------------------------------------------------------------------------

const ConfigNode* ConfigNode::lookup(std::string_view key) const {
  if (kind_ != Kind::map && kind_ != Kind::null) {
    fail("expected a map (looking up key " + in_quotes(key) + "), got " + describe_value());
  }
  for (const ConfigNode& child : children_) {
    if (child.name_ == key) {
      return &child;
    }
  }
  return nullptr;
}

const ConfigNode* ConfigNode::find(std::string_view key) const {
  used_ = true;
  const ConfigNode* child = lookup(key);
  if (child != nullptr) {
    child->used_ = true;
  }
  return child;
}

bool ConfigNode::has(std::string_view key) const {
  return lookup(key) != nullptr;
}

const ConfigNode& ConfigNode::at(std::string_view key) const {
  const ConfigNode* child = find(key);
  if (child == nullptr) {
    std::vector<std::string_view> names;
    for (const ConfigNode& c : children_) {
      names.push_back(c.name_);
    }
    const std::string present = fmt::format("{}", fmt::join(names, ", "));
    const std::string hint = present.empty() ? "the map is empty" : "keys present: " + present;
    throw InputError(SourceLocation{where_.file, where_.line, child_key(key)},
                     "missing key " + in_quotes(key) + " (" + hint + ")");
  }
  return *child;
}

const ConfigNode& ConfigNode::at(std::string_view key, std::string_view expected) const {
  const ConfigNode* child = find(key);
  if (child == nullptr) {
    throw InputError(SourceLocation{where_.file, where_.line, child_key(key)},
                     "missing key " + in_quotes(key) + " (expected " + std::string(expected) + ")");
  }
  return *child;
}

std::span<const ConfigNode> ConfigNode::entries() const {
  used_ = true;
  if (kind_ != Kind::map && kind_ != Kind::null) {
    fail("expected a map, got " + describe_value());
  }
  return children_;
}

// ---- Sequences ------------------------------------------------------------------------------

const ConfigNode& ConfigNode::element(std::size_t index) const {
  const std::span<const ConfigNode> all = items();
  if (index >= all.size()) {
    fail("index " + std::to_string(index) + " out of range (the sequence has " +
         std::to_string(all.size()) + " elements)");
  }
  all[index].used_ = true;
  return all[index];
}

std::span<const ConfigNode> ConfigNode::items() const {
  used_ = true;
  if (kind_ != Kind::sequence && kind_ != Kind::null) {
    fail("expected a sequence, got " + describe_value());
  }
  return children_;
}

// ---- Scalars --------------------------------------------------------------------------------

double ConfigNode::as_double() const {
  const std::string& text = scalar_for("a number");
  const std::optional<double> value = parse_number(text);
  if (!value) {
    fail("expected a finite number, got " + in_quotes(text));
  }
  return *value;
}

int ConfigNode::as_int() const {
  const std::string& text = scalar_for("an integer");
  int value = 0;
  if (!parse_int(text, value)) {
    fail("expected an integer, got " + in_quotes(text));
  }
  return value;
}

bool ConfigNode::as_bool() const {
  const std::string& text = scalar_for("true or false");
  if (text == "true" || text == "True" || text == "TRUE") {
    return true;
  }
  if (text == "false" || text == "False" || text == "FALSE") {
    return false;
  }
  fail("expected true or false, got " + in_quotes(text));
}

const std::string& ConfigNode::as_string() const {
  return scalar_for("a string");
}

std::filesystem::path ConfigNode::as_path() const {
  const std::filesystem::path path(scalar_for("a file path"));
  const bool from_file = !where_.file.empty() && where_.file.front() != '<';
  if (path.is_absolute() || !from_file) {
    return path;
  }
  return (std::filesystem::path(where_.file).parent_path() / path).lexically_normal();
}

double ConfigNode::quantity(const Dimension& dim) const {
  return parse_quantity(scalar_for(describe(dim)), dim, where_);
}

std::string ConfigNode::as_one_of(std::initializer_list<std::string_view> choices) const {
  const std::string& text = scalar_for("one of: " + join(choices));
  for (std::string_view choice : choices) {
    if (text == choice) {
      return text;
    }
  }
  fail("unknown value " + in_quotes(text) + "; expected one of: " + join(choices));
}

std::vector<double> ConfigNode::as_vector_double() const {
  std::vector<double> out;
  out.reserve(size());
  for (const ConfigNode& item : items()) {
    out.push_back(item.as_double());
  }
  return out;
}

std::vector<double> ConfigNode::quantity_vector(const Dimension& dim) const {
  std::vector<double> out;
  out.reserve(size());
  for (const ConfigNode& item : items()) {
    out.push_back(item.quantity(dim));
  }
  return out;
}

// ---- Keyed conveniences ---------------------------------------------------------------------

double ConfigNode::quantity(std::string_view key, const Dimension& dim) const {
  return at(key, describe(dim)).quantity(dim);
}

double ConfigNode::quantity_or(std::string_view key, const Dimension& dim,
                               double fallback_si) const {
  const ConfigNode* node = find(key);
  return node == nullptr ? fallback_si : node->quantity(dim);
}

std::string ConfigNode::one_of(std::string_view key,
                               std::initializer_list<std::string_view> choices) const {
  return at(key, "one of: " + join(choices)).as_one_of(choices);
}

// ---- Usage tracking -------------------------------------------------------------------------

void ConfigNode::mark_used() const {
  used_ = true;
  for (const ConfigNode& child : children_) {
    child.mark_used();
  }
}

void ConfigNode::ignore(std::string_view key) const {
  used_ = true;
  if (const ConfigNode* child = lookup(key)) {
    child->mark_used();
  }
}

void ConfigNode::collect_unused(std::vector<SourceLocation>& out) const {
  for (const ConfigNode& child : children_) {
    if (!child.used_) {
      out.push_back(child.where_);
    } else {
      child.collect_unused(out);
    }
  }
}

std::vector<SourceLocation> ConfigNode::unused() const {
  std::vector<SourceLocation> out;
  collect_unused(out);
  return out;
}

void ConfigNode::require_all_used() const {
  const std::vector<SourceLocation> unread = unused();
  if (unread.empty()) {
    return;
  }
  std::string message =
      "unknown key " + in_quotes(unread.front().key) + ": no phase or model uses it";
  if (unread.size() > 1) {
    std::vector<std::string_view> others;
    for (std::size_t i = 1; i < unread.size(); ++i) {
      others.push_back(unread[i].key);
    }
    message += fmt::format(" (also unused: {})", fmt::join(others, ", "));
  }
  throw InputError(unread.front(), message);
}

// ---- Building -------------------------------------------------------------------------------

ConfigNode& ConfigNode::append(ConfigNode element) {
  if (kind_ == Kind::null) {
    kind_ = Kind::sequence;
  }
  if (kind_ != Kind::sequence) {
    fail("cannot append to " + describe_value() + ": not a sequence");
  }
  element.name_.clear();
  children_.push_back(std::move(element));
  return children_.back();
}

ConfigNode& ConfigNode::set(std::string key, ConfigNode value) {
  if (kind_ == Kind::null) {
    kind_ = Kind::map;
  }
  if (kind_ != Kind::map) {
    fail("cannot set key " + in_quotes(key) + " in " + describe_value() + ": not a map");
  }
  value.name_ = std::move(key);
  if (ConfigNode* existing = find_mutable(value.name_)) {
    *existing = std::move(value);
    return *existing;
  }
  children_.push_back(std::move(value));
  return children_.back();
}

ConfigNode& ConfigNode::append_entry(std::string key, ConfigNode value) {
  if (kind_ == Kind::null) {
    kind_ = Kind::map;
  }
  if (kind_ != Kind::map) {
    fail("cannot set key " + in_quotes(key) + " in " + describe_value() + ": not a map");
  }
  value.name_ = std::move(key);
  children_.push_back(std::move(value));
  return children_.back();
}

bool ConfigNode::erase(std::string_view key) {
  const ConfigNode* child = find_mutable(key);
  if (child == nullptr) {
    return false;
  }
  children_.erase(children_.begin() + (child - children_.data()));
  return true;
}

ConfigNode* ConfigNode::find_mutable(std::string_view key) {
  if (kind_ != Kind::map) {
    return nullptr;
  }
  for (ConfigNode& child : children_) {
    if (child.name_ == key) {
      return &child;
    }
  }
  return nullptr;
}

ConfigNode* ConfigNode::element_mutable(std::size_t index) {
  return kind_ == Kind::sequence && index < children_.size() ? &children_[index] : nullptr;
}

void ConfigNode::relocate(SourceLocation where) {
  where_ = std::move(where);
  for (std::size_t i = 0; i < children_.size(); ++i) {
    ConfigNode& child = children_[i];
    SourceLocation at = child.where_;
    at.key =
        kind_ == Kind::map ? child_key(child.name_) : where_.key + "[" + std::to_string(i) + "]";
    child.relocate(std::move(at));
  }
}

void ConfigNode::merge(ConfigNode later) {
  if (kind_ == Kind::map && later.kind_ == Kind::map) {
    // An index of this map's keys (positions, as children_ grows), so that merging two maps
    // of many keys stays linear.
    std::unordered_map<std::string, std::size_t> position;
    position.reserve(children_.size());
    for (std::size_t i = 0; i < children_.size(); ++i) position.emplace(children_[i].name_, i);
    for (ConfigNode& entry : later.children_) {
      const auto mine = position.find(entry.name_);
      if (mine != position.end()) {
        children_[mine->second].merge(std::move(entry));
      } else {
        position.emplace(entry.name_, children_.size());
        children_.push_back(std::move(entry));
      }
    }
    where_ = std::move(later.where_);
    return;
  }
  std::string name = std::move(name_);
  *this = std::move(later);
  name_ = std::move(name);
}

}  // namespace simspace::io
