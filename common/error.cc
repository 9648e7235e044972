#include "common/error.h"

namespace skyroute {
namespace {

std::string formatConfigError(const SourceLocation& where, const std::string& key_path,
                              const std::string& message) {
  // Parameters given on a command line (`channel probe --model`) come from no file.
  std::string text = where.file;
  if (where.line > 0) {
    text += ":" + std::to_string(where.line);
    if (where.column > 0) text += ":" + std::to_string(where.column);
  }
  if (!text.empty()) text += ": ";
  if (!key_path.empty()) text += key_path + ": ";
  return text + message;
}

}  // namespace

std::string quotedExcerpt(const std::string& text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return "'" + text + "'";
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
  return "'" + text.substr(0, cut) + "...' (" + std::to_string(text.size()) + " bytes)";
}

ConfigError::ConfigError(SourceLocation where, std::string key_path, std::string message)
    : InputError(formatConfigError(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

}  // namespace skyroute
