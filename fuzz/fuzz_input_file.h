// For the fuzz targets whose reader takes a path: the input written to a file of this
// process's own (under $TMPDIR), rewritten for every input.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace skyroute::fuzz {

// A folder of this process's own, made once.
inline const std::filesystem::path& scratchDirectory() {
  static const std::filesystem::path dir = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("skyroute-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string writeInput(const std::string& file_name, const std::uint8_t* data,
                              std::size_t size) {
  const std::string path = (scratchDirectory() / file_name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace skyroute::fuzz
