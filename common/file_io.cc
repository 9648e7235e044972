#include "common/file_io.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/error.h"

namespace skyroute {

std::optional<std::string> readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  bool written = false;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    written = static_cast<bool>(out);
  }
  if (!written || std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

void checkOutputDirectory(const std::string& directory, const std::string& option) {
  namespace fs = std::filesystem;
  const auto fail = [&](const std::string& why) {
    throw UsageError(option + " " + directory + ": " + why);
  };
  fs::path existing = fs::absolute(directory).lexically_normal();
  // The deepest part of the path that exists; every part above it exists too.
  std::error_code ec;
  while (!fs::exists(existing, ec) && existing.has_relative_path())
    existing = existing.parent_path();
  if (fs::exists(existing, ec) && !fs::is_directory(existing, ec))
    fail(existing.string() + " is a file, not a folder");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    fail("cannot write in " + existing.string() + " (" + std::strerror(errno) + ")");
}

void checkOutputFile(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  if (fs::is_directory(path)) throw UsageError(option + " " + path + ": is a folder, not a file");
  const fs::path parent = fs::absolute(path).parent_path();
  checkOutputDirectory(parent.string(), option);
}

}  // namespace skyroute
