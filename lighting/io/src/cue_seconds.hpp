// Times in cue files (fades, delays, follows, the back fade, effects' fades), read as Timing holds
// them: as double, since through float 0.1 would come back 0.10000000149.
#pragma once

#include "json_reader.hpp"
#include "previs/core/cue.hpp"

namespace previs::io {

inline constexpr double kMaxSeconds = kMaxCueSeconds;

inline Result<double> seconds(const JsonNode& node) {
    const nlohmann::json& v = node.value();
    if (!v.is_number()) return std::unexpected(node.error("expected a number of seconds, got " + describe(v)));
    const double s = v.get<double>();
    if (s < 0.0) return std::unexpected(node.error(format_number(s) + " is negative (times are seconds, >= 0)"));
    if (s > kMaxSeconds)
        return std::unexpected(node.error(format_number(s) + " is longer than a day (times are seconds, at most " +
                                          format_number(kMaxSeconds) + ")"));
    return s;
}

}  // namespace previs::io
