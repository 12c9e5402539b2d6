#include "simspace/io/yaml_tree.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "simspace/core/error.hpp"
#include "simspace/core/text.hpp"

namespace simspace::io {
namespace {

/// yaml-cpp marks are 0-based, -1 when unknown; ours are 1-based, 0 when unknown.
int line_of(const YAML::Mark& mark) {
  return mark.line >= 0 ? mark.line + 1 : 0;
}

/// The 1-based line of byte `offset` of `text`.
int line_at(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

/// A limit of the load reached (k_max_config_nodes, k_max_config_depth): it ends the parse at
/// once, where other errors wait for the end of the document (TreeBuilder::deferred).
class LimitReached : public InputError {
 public:
  using InputError::InputError;
};

/// A finished node with the size and height of its subtree (a scalar has height 0).
struct Built {
  ConfigNode node;
  std::size_t nodes = 1;
  std::size_t height = 0;
};

/// A map or sequence whose entries are still arriving.
struct Frame {
  ConfigNode node;
  YAML::anchor_t anchor = YAML::NullAnchor;
  std::size_t nodes = 1;
  std::size_t height = 1;
  bool has_key = false;  ///< maps: a key is waiting for its value
  std::string key;       ///< that key
  int key_line = 0;      ///< and its line (where the entry is located)
  /// Maps: the line of each key so far (duplicates are found in constant time, so that a map
  /// of many keys is read in linear time).
  std::unordered_map<std::string, int> key_lines;
};

/// Turns the events of one document into a ConfigNode tree (see the header).
class TreeBuilder final : public YAML::EventHandler {
 public:
  TreeBuilder(std::string file, bool keep_lines, std::string base_key, NodeBudget& budget)
      : file_(std::move(file)),
        keep_lines_(keep_lines),
        base_key_(std::move(base_key)),
        budget_(budget) {}

  /// The document's root; a null node for an empty document.
  ConfigNode take_root() {
    return root_ ? std::move(*root_) : ConfigNode::make_null(at(0, base_key_));
  }

  void OnDocumentStart(const YAML::Mark& /*mark*/) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    guarded([&] { null_node(mark, anchor); });
  }
  void OnScalar(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                const std::string& value) override {
    guarded([&] { scalar(mark, anchor, value); });
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    guarded([&] { alias(mark, anchor); });
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    guarded([&] { open(mark, anchor, false); });
  }
  void OnSequenceEnd() override {
    guarded([&] { close(); });
  }
  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    guarded([&] { open(mark, anchor, true); });
  }
  void OnMapEnd() override {
    guarded([&] { close(); });
  }

  /// The first error found in the document's content, kept until the parser has read the
  /// whole document: a syntax error later in the text, often its cause, is reported first.
  const std::optional<InputError>& deferred() const { return deferred_; }

 private:
  /// Runs the handling of one event, unless an error was found before: the content errors
  /// are kept (deferred()), the limits (LimitReached) stop the parse at once.
  template <typename F>
  void guarded(F&& handle) {
    if (deferred_) return;
    try {
      std::forward<F>(handle)();
    } catch (const LimitReached&) {
      throw;
    } catch (const InputError& e) {
      deferred_ = e;
    }
  }

  void null_node(const YAML::Mark& mark, YAML::anchor_t anchor) {
    refuse_as_key(mark);
    const SourceLocation where = place(mark);
    charge(1, where);
    complete(Built{ConfigNode::make_null(where)}, anchor);
  }

  void scalar(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string& value) {
    if (expects_key()) {
      take_key(mark, value, anchor);
      return;
    }
    const SourceLocation where = place(mark);
    charge(1, where);
    check_text(value, where, "a value");
    complete(Built{ConfigNode::make_scalar(value, where)}, anchor);
  }

  void alias(const YAML::Mark& mark, YAML::anchor_t anchor) {
    const auto found = anchors_.find(anchor);
    if (found == anchors_.end()) {
      throw InputError(place_or_key(mark), "the alias refers to a node that contains it");
    }
    if (expects_key()) {
      const ConfigNode name = found->second.node;  // read a copy: the anchor's stays unread
      if (!name.is_scalar()) refuse_as_key(mark);
      take_key(mark, name.as_string(), YAML::NullAnchor);
      return;
    }
    Built copy = found->second;
    const SourceLocation where = place(mark);
    charge(copy.nodes, where);
    check_depth(copy.height, where);
    copy.node.relocate(where);
    complete(std::move(copy), YAML::NullAnchor);
  }

  SourceLocation at(int line, std::string key) const {
    return {file_, keep_lines_ ? line : 0, std::move(key)};
  }

  bool expects_key() const {
    return !stack_.empty() && stack_.back().node.is_map() && !stack_.back().has_key;
  }

  std::string child_key(const std::string& name) const {
    const std::string& parent = stack_.back().node.where().key;
    return parent.empty() ? name : parent + "." + name;
  }

  /// Where the next node goes: the root, the next element of a sequence, or the value of the
  /// waiting key of a map (an entry is located at its key).
  SourceLocation place(const YAML::Mark& mark) const {
    if (stack_.empty()) return at(line_of(mark), base_key_);
    const Frame& top = stack_.back();
    if (top.node.is_sequence()) {
      return at(line_of(mark), top.node.where().key + "[" + std::to_string(top.node.size()) + "]");
    }
    return at(top.key_line, child_key(top.key));
  }

  /// As place(), also where a key is expected (located at the map).
  SourceLocation place_or_key(const YAML::Mark& mark) const {
    return expects_key() ? at(line_of(mark), stack_.back().node.where().key) : place(mark);
  }

  void refuse_as_key(const YAML::Mark& mark) const {
    if (expects_key()) {
      throw InputError(at(line_of(mark), stack_.back().node.where().key),
                       "map keys must be plain names");
    }
  }

  void take_key(const YAML::Mark& mark, const std::string& name, YAML::anchor_t anchor);
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map);
  void close();
  void complete(Built built, YAML::anchor_t anchor);
  void charge(std::size_t nodes, const SourceLocation& where);
  void check_depth(std::size_t height, const SourceLocation& where) const;
  static void check_text(const std::string& text, const SourceLocation& where, const char* what);

  std::string file_;
  bool keep_lines_;
  std::string base_key_;
  NodeBudget& budget_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, Built> anchors_;
  std::optional<ConfigNode> root_;
  std::optional<InputError> deferred_;
};

void TreeBuilder::take_key(const YAML::Mark& mark, const std::string& name, YAML::anchor_t anchor) {
  Frame& top = stack_.back();
  const int line = line_of(mark);
  const SourceLocation where = at(line, child_key(printable(name)));
  charge(1, where);
  check_text(name, where, "a key");
  const auto [first, is_new] = top.key_lines.emplace(name, where.line);
  if (!is_new) {
    throw InputError(where, "duplicate key " + quoted_value(name) + " (first defined on line " +
                                std::to_string(first->second) + ", again on line " +
                                std::to_string(line) + ")");
  }
  if (anchor != YAML::NullAnchor) anchors_[anchor] = Built{ConfigNode::make_scalar(name, where)};
  top.has_key = true;
  top.key = name;
  top.key_line = line;
}

void TreeBuilder::open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
  refuse_as_key(mark);
  const SourceLocation where = place(mark);
  charge(1, where);
  check_depth(1, where);
  Frame frame;
  frame.node = map ? ConfigNode::make_map(where) : ConfigNode::make_sequence(where);
  frame.anchor = anchor;
  stack_.push_back(std::move(frame));
}

void TreeBuilder::close() {
  Frame top = std::move(stack_.back());
  stack_.pop_back();
  complete(Built{std::move(top.node), top.nodes, top.height}, top.anchor);
}

void TreeBuilder::complete(Built built, YAML::anchor_t anchor) {
  if (anchor != YAML::NullAnchor) {
    charge(built.nodes, built.node.where());  // the copy kept for the aliases
    anchors_[anchor] = built;
  }
  if (stack_.empty()) {
    root_ = std::move(built.node);
    return;
  }
  Frame& top = stack_.back();
  top.nodes += built.nodes;
  top.height = std::max(top.height, built.height + 1);
  if (top.node.is_sequence()) {
    top.node.append(std::move(built.node));
  } else {
    top.node.append_entry(std::move(top.key), std::move(built.node));
    top.has_key = false;
  }
}

void TreeBuilder::charge(std::size_t nodes, const SourceLocation& where) {
  budget_.used += nodes;
  if (budget_.used > k_max_config_nodes) {
    throw LimitReached(where, "more than " + std::to_string(k_max_config_nodes) +
                                  " YAML nodes (k_max_config_nodes) in this file, its includes "
                                  "and their expanded aliases: far more than any mission needs "
                                  "(an alias bomb?)");
  }
}

void TreeBuilder::check_depth(std::size_t height, const SourceLocation& where) const {
  if (stack_.size() + height > k_max_config_depth) {
    throw LimitReached(where, "maps and sequences nested more than " +
                                  std::to_string(k_max_config_depth) +
                                  " levels deep (k_max_config_depth)");
  }
}

void TreeBuilder::check_text(const std::string& text, const SourceLocation& where,
                             const char* what) {
  const std::size_t bad = invalid_utf8_offset(text);
  if (bad != std::string::npos) {
    throw InputError(where, std::string(what) + " that is not UTF-8 (byte " +
                                std::to_string(bad + 1) + " of " + quoted_value(text) +
                                "): text must be UTF-8");
  }
  const std::size_t nul = text.find('\0');
  if (nul != std::string::npos) {
    throw InputError(where, std::string(what) + " with a NUL character (byte " +
                                std::to_string(nul + 1) + " of " + quoted_value(text) + ")");
  }
}

/// Refuses a second document: its start throws.
class SecondDocument final : public YAML::EventHandler {
 public:
  SecondDocument(SourceLocation where, bool keep_lines)
      : where_(std::move(where)), keep_lines_(keep_lines) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    where_.line = keep_lines_ ? line_of(mark) : 0;
    throw InputError(where_,
                     "a second YAML document starts here: a file holds one document "
                     "(remove the '---' and merge the keys, or move them to an "
                     "included file)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  SourceLocation where_;
  bool keep_lines_;
};

}  // namespace

ConfigNode parse_yaml_tree(std::string_view text, const std::string& file, bool keep_lines,
                           const std::string& base_key, NodeBudget& budget) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string_view::npos) {
    throw InputError(SourceLocation{file, keep_lines ? line_at(text, nul) : 0, base_key},
                     "a NUL byte: the file is binary data, not YAML text");
  }
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  TreeBuilder builder(file, keep_lines, base_key, budget);
  try {
    parser.HandleNextDocument(builder);
    if (builder.deferred()) throw *builder.deferred();
    SecondDocument second(SourceLocation{file, 0, base_key}, keep_lines);
    parser.HandleNextDocument(second);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(SourceLocation{file, keep_lines ? line_of(e.mark) : 0, base_key},
                     "maps and sequences nested too deep for the YAML parser (the limit is " +
                         std::to_string(k_max_config_depth) + " levels, k_max_config_depth)");
  } catch (const YAML::Exception& e) {
    throw InputError(SourceLocation{file, keep_lines ? line_of(e.mark) : 0, base_key},
                     "YAML syntax error: " + e.msg);
  }
  return builder.take_root();
}

}  // namespace simspace::io
