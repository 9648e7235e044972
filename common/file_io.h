// Whole files in and out: reading one into a string, and writing one so that a reader
// never sees half of it (write a temporary beside it, then rename over it).
#pragma once

#include <optional>
#include <string>

namespace skyroute {

// The file's bytes; nullopt when it cannot be opened or read.
std::optional<std::string> readFile(const std::string& path);

// Writes `content` to `path` + ".tmp" and renames it to `path`; the temporary is removed
// when the write fails. Throws std::runtime_error naming the file.
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace skyroute
