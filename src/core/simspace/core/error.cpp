#include "simspace/core/error.hpp"

namespace simspace {

std::string to_string(const SourceLocation& where) {
  std::string out = where.file;
  if (where.line > 0) {
    out += (out.empty() ? "line " : ":") + std::to_string(where.line);
  }
  if (!where.key.empty()) {
    out += (out.empty() ? "" : ": ") + where.key;
  }
  return out;
}

namespace {

/// The longest key path and message an InputError keeps, in bytes: a safety net behind the
/// echoing of values (text.hpp), so that no input can make a message megabytes long (a file
/// name is cut at the message limit).
constexpr std::size_t k_max_key_bytes = 400;
constexpr std::size_t k_max_message_bytes = 4000;

/// `text` cut to at most `max_bytes` (at a UTF-8 character boundary), marked "..." when cut.
std::string clipped(std::string text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  text.resize(cut);
  return text + "...";
}

SourceLocation clipped(SourceLocation where) {
  where.key = clipped(std::move(where.key), k_max_key_bytes);
  where.file = clipped(std::move(where.file), k_max_message_bytes);
  return where;
}

std::string compose(const SourceLocation& where, const std::string& message) {
  const std::string at = to_string(where);
  return at.empty() ? message : at + ": " + message;
}
}  // namespace

InputError::InputError(SourceLocation where, const std::string& message)
    : InputError(clipped(std::move(where)), clipped(message, k_max_message_bytes), 0) {}

InputError::InputError(SourceLocation where, std::string message, int /*clipped*/)
    : std::runtime_error(compose(where, message)),
      where_(std::move(where)),
      message_(std::move(message)) {}

InputError::InputError(const std::string& key, const std::string& message)
    : InputError(SourceLocation{"", 0, key}, message) {}

}  // namespace simspace
