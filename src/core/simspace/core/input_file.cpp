#include "simspace/core/input_file.hpp"

#include <fstream>
#include <system_error>

#include "simspace/core/text.hpp"

namespace simspace {
namespace {

namespace fs = std::filesystem;

std::string quoted_path(const fs::path& file) {
  return quoted_value(file.string(), k_max_echoed_path_chars);
}

/// What kind of file `status` describes, for a message about a file that is not regular.
std::string kind_of(const fs::file_status& status) {
  switch (status.type()) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

/// Throws InputError at `asked_from` unless `file` is a regular file of a readable size.
void check_regular_file(const fs::path& file, const SourceLocation& asked_from) {
  const std::string shown = quoted_path(file);
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec || !fs::exists(status)) {
    throw InputError(asked_from,
                     "cannot open file " + shown + ": " + (ec ? ec.message() : "no such file"));
  }
  if (!fs::is_regular_file(status)) {
    throw InputError(asked_from, "cannot read " + shown + ": it is " + kind_of(status) +
                                     "; only regular files are read");
  }
  const std::uintmax_t bytes = fs::file_size(file, ec);
  if (!ec && bytes > k_max_input_file_bytes) {
    throw InputError(asked_from, "cannot read " + shown + ": it has " + std::to_string(bytes) +
                                     " bytes, more than the limit of " +
                                     std::to_string(k_max_input_file_bytes) +
                                     " bytes (64 MiB, k_max_input_file_bytes)");
  }
}

}  // namespace

std::string read_input_file(const fs::path& file, const SourceLocation& asked_from) {
  check_regular_file(file, asked_from);
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw InputError(asked_from, "cannot open file " + quoted_path(file));
  }
  // Read in pieces and stop one piece past the limit: a file that grows while it is read (or a
  // special file that reports a size of 0) is still bounded.
  std::string text;
  std::string piece(std::size_t{1} << 16, '\0');
  while (in && text.size() <= k_max_input_file_bytes) {
    in.read(piece.data(), static_cast<std::streamsize>(piece.size()));
    text.append(piece.data(), static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    throw InputError(asked_from, "cannot read file " + quoted_path(file));
  }
  if (text.size() > k_max_input_file_bytes) {
    throw InputError(asked_from, "cannot read " + quoted_path(file) +
                                     ": it grew past the limit of " +
                                     std::to_string(k_max_input_file_bytes) +
                                     " bytes (64 MiB, k_max_input_file_bytes) while being read");
  }
  return text;
}

}  // namespace simspace
