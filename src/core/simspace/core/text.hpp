#pragma once
/// Text that came from an input file, made safe to show in a message: user values are echoed
/// in errors, and a value can be megabytes long, hold control bytes or not be UTF-8 at all.

#include <cstddef>
#include <string>
#include <string_view>

namespace simspace {

/// The most characters of a user value that an error message echoes (longer values are cut,
/// with "..." and the count of characters left out).
inline constexpr std::size_t k_max_echoed_chars = 80;

/// The offset of the first byte of `text` that is not part of a well-formed UTF-8 sequence
/// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or npos if it is
/// all well formed.
std::size_t invalid_utf8_offset(std::string_view text) noexcept;

/// `text` as printable UTF-8: control bytes and bytes of malformed sequences become \xNN (a
/// tab \t, a newline \n), and after `max_chars` characters the rest is replaced by
/// "... (N more bytes)".
std::string printable(std::string_view text, std::size_t max_chars = k_max_echoed_chars);

/// printable(text, max_chars) in single quotes: how a message echoes a value the user wrote.
std::string quoted_value(std::string_view text, std::size_t max_chars = k_max_echoed_chars);

/// `text` with the XML special characters &, <, >, " and ' written as the predefined entities
/// (XML 1.0 §4.6): safe as element content and as a quoted attribute value.
std::string xml_escaped(std::string_view text);

/// The most characters of a file path that a message shows (paths are echoed whole).
inline constexpr std::size_t k_max_echoed_path_chars = 1024;

}  // namespace simspace
