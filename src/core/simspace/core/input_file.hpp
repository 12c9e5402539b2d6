#pragma once
/// Reading an input file (a mission or problem file, an include, a CSV table, a DAVE-ML model)
/// whole and within a bound: only a regular file is read (not a directory, a device such as
/// /dev/zero, a FIFO or a socket; a symbolic link to a regular file is fine), and only up to
/// k_max_input_file_bytes, so that no file can make a load hang or exhaust memory.

#include <cstdint>
#include <filesystem>
#include <string>

#include "simspace/core/error.hpp"

namespace simspace {

/// The largest input file read, in bytes (64 MiB: a thrust curve or aerodynamic table of a
/// million rows fits many times over).
inline constexpr std::uintmax_t k_max_input_file_bytes = std::uintmax_t{64} << 20;

/// The whole text of `file`. Throws InputError at `asked_from` (the key that named the file,
/// or the file itself when it was named on the command line), naming the path, when the file
/// does not exist, is not a regular file, is larger than k_max_input_file_bytes or cannot be
/// read.
std::string read_input_file(const std::filesystem::path& file, const SourceLocation& asked_from);

}  // namespace simspace
