#pragma once
/// Error types. An InputError names where the bad input is (file, line, key) and what was
/// expected; everything the library throws for bad input is one of these.

#include <stdexcept>
#include <string>

namespace simspace {

/// Where a value came from: a file, a 1-based line (0 if unknown) and a dotted key path.
struct SourceLocation {
  std::string file;  ///< file name, or "<command line>", "<config>" when not from a file
  int line = 0;      ///< 1-based line, 0 when unknown
  std::string key;   ///< dotted key path, e.g. "phases[2].end.altitude"
};

/// Formats a location as "file:line: key" (omitting the parts that are empty).
std::string to_string(const SourceLocation& where);

/// Bad input: a missing key, a value out of range, a table that is not monotonic, an unknown
/// model name. `what()` reads "file:line: key: message". A key path longer than 400 bytes and a
/// message longer than 4000 are cut (with "..."): no input makes a message unbounded.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, const std::string& message);
  /// An error with only a key (for input built in code, without a file).
  InputError(const std::string& key, const std::string& message);

  const SourceLocation& where() const noexcept { return where_; }
  const std::string& message() const noexcept { return message_; }

 private:
  /// The constructor proper, from a location and message already cut to their limits.
  InputError(SourceLocation where, std::string message, int clipped);

  SourceLocation where_;
  std::string message_;
};

/// A numerical failure detected at run time (a NaN produced mid-flight, a root not bracketed,
/// a step size underflow). Carries no location in a file.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace simspace
