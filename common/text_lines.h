// Lines of a data file that may be huge and may be hostile (a tower list of the whole
// world's cells, plain or gzip-compressed; zlib reads a plain file as it is): ended by
// \n, \r\n or a lone \r, a UTF-8 byte-order mark dropped from the first. A line may have
// at most kMaxLineBytes, so one endless line costs no more memory than that; a gzip
// stream must end whole and pass its CRC (zlib reports a cut stream only through
// gzerror, RFC 1952's trailer). Devices, pipes and folders are refused before reading.
#pragma once

#include <zlib.h>

#include <cstddef>
#include <string>

namespace skyroute {

class TextLines {
 public:
  static constexpr std::size_t kMaxLineBytes = 4096;

  // `name` says what the file is in messages ("the tower list"), `kind` what a line
  // longer than the bound shows it is not ("a tower list (a row has 14 short fields)").
  // Throws InputError naming the file when it cannot be read.
  TextLines(const std::string& path, std::string name, std::string kind);
  ~TextLines();
  TextLines(const TextLines&) = delete;
  TextLines& operator=(const TextLines&) = delete;

  // Line `number` (1-based, for messages) into `line`; false at the end of the file.
  // Throws ConfigError at the line for one too long, InputError for a damaged stream.
  bool next(std::string& line, long long number);

 private:
  bool fill();
  bool dropMark(std::string& line, long long number) const;

  std::string path_, name_, kind_;
  gzFile file_ = nullptr;
  char buffer_[1 << 16];
  std::size_t at_ = 0, size_ = 0;
  bool after_cr_ = false;
};

}  // namespace skyroute
