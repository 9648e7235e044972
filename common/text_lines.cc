#include "common/text_lines.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <limits>

#include "common/error.h"
#include "common/file_io.h"

namespace skyroute {

TextLines::TextLines(const std::string& path, std::string name, std::string kind)
    : path_(path), name_(std::move(name)), kind_(std::move(kind)) {
  if (const auto why = unreadableDataFile(path, std::numeric_limits<std::uintmax_t>::max()))
    throw InputError(path + ": " + name_ + " " + *why);
  file_ = gzopen(path.c_str(), "rb");
  if (!file_) throw InputError(path + ": cannot open " + name_ + ": " + std::strerror(errno));
  gzbuffer(file_, 1 << 18);
}

TextLines::~TextLines() {
  gzclose(file_);
}

bool TextLines::next(std::string& line, long long number) {
  line.clear();
  for (;;) {
    if (at_ == size_ && !fill()) return !line.empty() && dropMark(line, number);
    const char c = buffer_[at_++];
    if (after_cr_ && c == '\n') {
      after_cr_ = false;
      continue;
    }
    after_cr_ = c == '\r';
    if (c == '\n' || c == '\r') return dropMark(line, number);
    if (line.size() == kMaxLineBytes) {
      throw ConfigError(
          {path_, number, 0}, "",
          "a line longer than " + std::to_string(kMaxLineBytes) + " bytes: not " + kind_);
    }
    line += c;
  }
}

bool TextLines::fill() {
  const int n = gzread(file_, buffer_, sizeof buffer_);
  int code = Z_OK;
  std::string why = gzerror(file_, &code);  // "PATH: what"
  if (why.rfind(path_ + ": ", 0) == 0) why.erase(0, path_.size() + 2);
  if (n < 0 || (n == 0 && code != Z_OK)) {
    throw InputError(path_ + ": " +
                     (code == Z_BUF_ERROR ? std::string("the gzip stream is cut short (the file "
                                                        "is truncated)")
                                          : "the gzip stream is damaged: " + why));
  }
  at_ = 0;
  size_ = static_cast<std::size_t>(n);
  return n > 0;
}

bool TextLines::dropMark(std::string& line, long long number) const {
  if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
  return true;
}

}  // namespace skyroute
