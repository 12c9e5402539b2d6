#pragma once
/// The input of the fuzz targets: a mission file's text, optionally preceded by a first line
/// `#dir=<folder>` naming, relative to the source tree, the folder it is read from (so that its
/// `include:` and CSV `file:` entries resolve, as for the example it was seeded from). Only
/// folders of the source tree's examples/ (short names of lower-case letters, digits, '_' and
/// '/') are accepted; with any other first line the folder is tests/corpus/base.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace simspace::fuzz {

struct FuzzInput {
  std::string yaml;
  std::filesystem::path file;  ///< where the text is reported as read from
};

inline FuzzInput split_input(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path root(SIMSPACE_SOURCE_DIR);
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::filesystem::path dir = root / "tests/corpus/base";
  constexpr std::string_view k_prefix = "#dir=";
  if (text.substr(0, k_prefix.size()) == k_prefix) {
    const std::size_t end = text.find('\n');
    const std::string_view name = text.substr(k_prefix.size(), end - k_prefix.size());
    const bool allowed = name.size() <= 64 && name.substr(0, 9) == "examples/" &&
                         name.find("..") == std::string_view::npos &&
                         name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_/") ==
                             std::string_view::npos;
    if (allowed) dir = root / std::string(name);
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
  }
  return {std::string(text), dir / "fuzz.yaml"};
}

}  // namespace simspace::fuzz
