#pragma once
/// One YAML document -> a ConfigNode tree with locations, built from the parser's events
/// (yaml-cpp's event interface), so that what a file can cost is bounded while it is read:
/// the nodes of one load (a file and its includes) and their nesting are counted as they come,
/// and an alias is expanded by copying its anchor's subtree, which counts its nodes again
/// (a "billion laughs" document stops at the limit instead of exhausting memory).
///
/// Also rejected here, with the file, line and key: a duplicate key in a map, a map key that is
/// not a plain name, a value that is not UTF-8 or holds a NUL character, a NUL byte anywhere in
/// the text (a binary file), and a second document in the file (`---` then more keys), which
/// would otherwise be ignored.

#include <cstddef>
#include <string>
#include <string_view>

#include "simspace/io/config_node.hpp"

namespace simspace::io {

/// The most nodes (map entries' keys and values, sequence elements, scalars) that one load of
/// a mission or problem file converts, its includes and expanded aliases together. A large
/// mission has a few thousand.
inline constexpr std::size_t k_max_config_nodes = 1'000'000;

/// The deepest nesting of maps and sequences in a file (the mission format needs about ten).
inline constexpr std::size_t k_max_config_depth = 64;

/// The nodes converted so far by one load; the files of a load share one.
struct NodeBudget {
  std::size_t used = 0;
};

/// Parses the YAML text `text` of `file` into a tree whose root has the key path `base_key`.
/// `keep_lines` false reports line 0 (text from the command line). An empty document is a
/// null node. Throws InputError with file, line and key for a syntax error and for everything
/// listed in the file comment, and when the load's nodes pass k_max_config_nodes or the nesting
/// passes k_max_config_depth.
ConfigNode parse_yaml_tree(std::string_view text, const std::string& file, bool keep_lines,
                           const std::string& base_key, NodeBudget& budget);

}  // namespace simspace::io
