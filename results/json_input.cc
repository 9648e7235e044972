#include "results/json_input.h"

#include "common/error.h"

namespace skyroute {

nlohmann::json parseBoundedJson(const std::string& text, const std::string& source) {
  using Event = nlohmann::json::parse_event_t;
  const auto bounded = [&](int depth, Event event, const nlohmann::json&) {
    if ((event == Event::object_start || event == Event::array_start) && depth >= kMaxJsonDepth) {
      throw InputError(source + ": nests deeper than " + std::to_string(kMaxJsonDepth) +
                       " levels: no document skyroute reads does");
    }
    return true;
  };
  return nlohmann::json::parse(text, bounded, false);
}

std::string describeJson(const nlohmann::json& value) {
  if (value.is_string()) return quotedExcerpt(value.get<std::string>());
  if (value.is_number() || value.is_boolean() || value.is_null()) return value.dump();
  return value.is_object() ? "an object" : "an array";
}

}  // namespace skyroute
