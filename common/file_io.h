// Whole files in and out: reading one into a string, and writing one so that a reader
// never sees half of it (write a temporary beside it, then rename over it).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace skyroute {

// The file's bytes; nullopt when it cannot be opened or read.
std::optional<std::string> readFile(const std::string& path);

// Why `path` cannot be read as a data file of at most `max_bytes` ("does not exist",
// "is a folder, not a
// file", "is not a regular file (a device, a pipe)", "is 70 MB, more than the 16 MB
// allowed"); nullopt when it can. A device such as /dev/zero would be read forever.
std::optional<std::string> unreadableDataFile(const std::string& path, std::uintmax_t max_bytes);

// The whole of a data file that passes unreadableDataFile; throws InputError
// "PATH: why" otherwise.
std::string readDataFile(const std::string& path, std::uintmax_t max_bytes);

// Writes `content` to `path` + ".tmp" and renames it to `path`; the temporary is removed
// when the write fails. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::string& content);

// The same for a file too large to hold in memory: `write` streams it into the
// temporary, which is renamed to `path` only when `write` returned and every byte was
// written; on any failure the temporary is removed and the exception passes on (an
// exception of `write` as it was; std::runtime_error naming the file for the write).
void writeStreamAtomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

// Writes a set of files that belong together (path, content): every one to a temporary
// name first, and only when all are written are they renamed into place, so a full disk
// never leaves a new file beside an old one; what a failed write left is removed.
// SIGINT, SIGTERM and SIGHUP wait until the set is complete. Throws std::runtime_error.
void writeFilesAtomically(const std::vector<std::pair<std::string, std::string>>& files);

// Where a write to `path` lands: `path` itself when nothing is there or a regular file
// is, the regular file a symlink points to (written through, the link kept). Anything
// else that exists there (a folder, a pipe, a device such as /dev/full, a dangling
// link) is refused with std::runtime_error: a temporary renamed over it would replace
// it with a regular file.
std::string writeTarget(const std::string& path);

// Throws UsageError ("OPTION PATH: is also an input (INPUT): ...") when `output` names
// the same file as one of `inputs` that exists (through links too), so that no command
// overwrites what it reads before it has read it.
void checkOutputIsNoInput(const std::string& output, const std::vector<std::string>& inputs,
                          const std::string& option);

// Throws UsageError ("OPTION PATH: why") unless `directory` is, or can be made as, a
// folder this process can write in: every part of it that exists is a folder, and the
// deepest existing one is writable. For checking outputs before any work is done.
void checkOutputDirectory(const std::string& directory, const std::string& option);
// The same for the folder that will hold the file `path`, and `path` itself must be
// something writeTarget accepts.
void checkOutputFile(const std::string& path, const std::string& option);

}  // namespace skyroute
