// JSON that comes from outside (a results folder's summary, a flight plan made by a
// ground station): parsed with its nesting bounded. nlohmann's parser is iterative, but
// printing and walking a value recurse, so a file nesting 100,000 levels would end the
// process with a stack overflow at the first message that shows a part of it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace skyroute {

// Deeper than any document skyroute reads (a QGroundControl plan nests 6, a GeoJSON
// FeatureCollection 5) and far below what a recursive walk can take.
inline constexpr int kMaxJsonDepth = 64;

// The document of `text`; a discarded value (is_discarded()) when it is not JSON.
// Throws InputError "SOURCE: nests deeper than 64 levels" for one nested deeper.
nlohmann::json parseBoundedJson(const std::string& text, const std::string& source);

// A value for an error line: a string as an excerpt, a number as written, anything else
// by its kind ("an object", "an array"), never the whole of it.
std::string describeJson(const nlohmann::json& value);

}  // namespace skyroute
