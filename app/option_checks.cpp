#include "option_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace previs::app {

namespace {

// 240, 0.5, 1e+06: as short as it reads.
std::string shortest(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// What the user typed, quoted and cut short, for a message.
std::string typed(const std::string& text) {
    return "\"" + (text.size() > 24 ? text.substr(0, 21) + "..." : text) + "\"";
}

}  // namespace

CLI::Validator number_in(double lo, double hi) {
    const std::string range = "a number from " + shortest(lo) + " to " + shortest(hi);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            double v = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v < lo || v > hi)
                return typed(text) + " is not " + range;
            return {};
        },
        range.substr(2), "number_in");
}

CLI::Validator whole_number_in(long long lo, long long hi) {
    const std::string range = "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            long long v = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
            if (ec != std::errc() || end != text.data() + text.size() || v < lo || v > hi)
                return typed(text) + " is not " + range;
            return {};
        },
        range.substr(2), "whole_number_in");
}

}  // namespace previs::app
