// Times as UTC text (ISO 8601 / xs:dateTime), the one way run files and security
// documents write them.
#pragma once

#include <ctime>
#include <string>

namespace skyroute {

// `t` in UTC by strftime's `format`; the default is ISO 8601 with a Z.
inline std::string utcText(std::time_t t, const char* format = "%Y-%m-%dT%H:%M:%SZ") {
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[64];
  std::strftime(text, sizeof text, format, &utc);
  return text;
}

}  // namespace skyroute
