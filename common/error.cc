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

ConfigError::ConfigError(SourceLocation where, std::string key_path, std::string message)
    : InputError(formatConfigError(where, key_path, message)),
      where_(std::move(where)),
      key_path_(std::move(key_path)),
      message_(std::move(message)) {}

}  // namespace skyroute
