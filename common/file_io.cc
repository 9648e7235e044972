#include "common/file_io.h"

#include <pthread.h>
#include <signal.h>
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

std::optional<std::string> unreadableDataFile(const std::string& path, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return "does not exist";
  if (fs::is_directory(status)) return "is a folder, not a file";
  if (!fs::is_regular_file(status)) return "is not a regular file (a device or a pipe)";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > max_bytes) {
    return "is " + std::to_string(size / 1000000) + " MB, more than the " +
           std::to_string(max_bytes / 1000000) + " MB such a file may have";
  }
  return std::nullopt;
}

std::string readDataFile(const std::string& path, std::uintmax_t max_bytes) {
  if (const auto why = unreadableDataFile(path, max_bytes)) throw InputError(path + ": " + *why);
  const std::optional<std::string> text = readFile(path);
  if (!text) throw InputError(path + ": cannot read it");
  return *text;
}

namespace {

std::string temporaryOf(const std::string& path) {
  return path + ".tmp";
}

bool writeWhole(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << content;
  out.flush();
  return static_cast<bool>(out);
}

// Blocks the signals that end a process from the terminal for its lifetime; one that
// came meanwhile is delivered when it ends.
class SignalsDeferred {
 public:
  SignalsDeferred() {
    sigset_t blocked;
    sigemptyset(&blocked);
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&blocked, signal);
    pthread_sigmask(SIG_BLOCK, &blocked, &previous_);
  }
  ~SignalsDeferred() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

 private:
  sigset_t previous_;
};

}  // namespace

std::string writeTarget(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(path, ec);
  if (ec || !fs::exists(link)) return path;
  if (fs::is_regular_file(link)) return path;
  if (fs::is_symlink(link)) {
    const fs::path target = fs::canonical(path, ec);
    if (!ec && fs::is_regular_file(target, ec)) return target.string();
    if (ec || !fs::exists(target, ec))
      throw std::runtime_error(path +
                               ": a symbolic link to nothing; skyroute writes regular files");
  }
  throw std::runtime_error(path + ": " +
                           (fs::is_directory(path, ec)
                                ? std::string("is a folder, not a file")
                                : "is not a regular file (a device, a pipe or a socket)") +
                           "; skyroute writes only regular files and never replaces another kind");
}

void checkOutputIsNoInput(const std::string& output, const std::vector<std::string>& inputs,
                          const std::string& option) {
  namespace fs = std::filesystem;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (input.empty() || !fs::equivalent(output, input, ec) || ec) continue;
    throw UsageError(option + " " + output + ": is also an input (" + input +
                     "); writing it would destroy what is read: choose another path");
  }
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  writeFilesAtomically({{path, content}});
}

void writeStreamAtomically(const std::string& requested,
                           const std::function<void(std::ostream&)>& write) {
  const std::string path = writeTarget(requested);
  const std::string temporary = temporaryOf(path);
  try {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out)
      throw std::runtime_error("cannot create " + temporary + " (" + std::strerror(errno) + ")");
    write(out);
    out.close();
    if (!out) throw std::runtime_error("cannot write " + path + " (" + std::strerror(errno) + ")");
  } catch (...) {
    std::remove(temporary.c_str());
    throw;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot rename " + temporary + " to " + path);
  }
}

void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& requested) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& [path, content] : requested) files.emplace_back(writeTarget(path), content);
  const SignalsDeferred deferred;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (writeWhole(temporaryOf(files[i].first), files[i].second)) continue;
    for (std::size_t k = 0; k <= i; ++k) std::remove(temporaryOf(files[k].first).c_str());
    throw std::runtime_error("cannot write " + files[i].first + " (" + std::strerror(errno) +
                             "); the files of the set are left as they were");
  }
  for (const auto& [path, content] : files) {
    if (std::rename(temporaryOf(path).c_str(), path.c_str()) != 0)
      throw std::runtime_error("cannot rename " + temporaryOf(path) + " to " + path);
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
  try {
    writeTarget(path);
  } catch (const std::runtime_error& e) {
    throw UsageError(option + " " + e.what());
  }
  const fs::path parent = fs::absolute(path).parent_path();
  checkOutputDirectory(parent.string(), option);
}

}  // namespace skyroute
