// Reads typed fields out of parsed JSON, turning every mismatch into a one-line error that names
// the file, the JSON path and the offending value.
#pragma once

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "input.hpp"
#include "previs/core/fixture_state.hpp"
#include "previs/core/fixture_type.hpp"
#include "previs/core/result.hpp"
#include "previs/core/text.hpp"

namespace previs::io {

// What a JSON file may be (docs/show-format.md, "Limits"): the formats nest at most eight deep and
// real files are a few hundred kB.
inline constexpr std::uintmax_t kMaxJsonBytes = std::uintmax_t(16) << 20;
inline constexpr int kMaxJsonDepth = 64;

// Parses a whole file, which must be a regular file of at most kMaxJsonBytes, nested at most
// kMaxJsonDepth deep, with no key twice in an object. A syntax error names the line and column.
Result<nlohmann::json> parse_json_file(const std::filesystem::path& file);

// The values a number may take: [lo, hi], (lo, hi) or (lo, hi]. Messages print it so.
struct Range {
    float lo = 0.0f;
    float hi = 0.0f;
    bool open_lo = false;
    bool open_hi = false;

    static constexpr Range closed(float lo, float hi) { return {lo, hi, false, false}; }
    static constexpr Range open(float lo, float hi) { return {lo, hi, true, true}; }
    static constexpr Range above(float lo, float hi) { return {lo, hi, true, false}; }
    // Tested as the float the field will hold: "zoom": 3.8 is within [3.8, 3.8], although the
    // double 3.8 is above the float 3.8f that bounds it (and so a saved 3.8f reads back).
    bool contains(double v) const {
        if (!(std::abs(v) <= double(std::numeric_limits<float>::max()))) return false;  // beyond any range
        const float f = float(v);
        return (open_lo ? f > lo : f >= lo) && (open_hi ? f < hi : f <= hi);
    }
    std::string text() const;
};

// The physical ranges the file formats share (docs/show-format.md, cue-format.md,
// fixture-type-format.md). Every bound is well inside a float, so a value in range is finite.
inline constexpr Range kCoordinates = Range::closed(-1000, 1000);  // metres: a venue 2 km across
inline constexpr Range kSizes = Range::above(0, 1000);             // metres: above zero
inline constexpr Range kAngles = Range::closed(-kMaxRotationDeg, kMaxRotationDeg);  // degrees: two turns either way
inline constexpr Range kScales = Range::closed(1e-4f, 1e4f);       // a factor: mm to km and back
inline constexpr Range kSpins = Range::closed(-kMaxSpinRpm, kMaxSpinRpm);  // rpm
inline constexpr Range kRates = Range::closed(0, kMaxRateHz);  // Hz: strobe and shake
inline constexpr Range kLevels = Range::closed(0, 1);              // levels, colour components

// JSON paths as messages show them: "spots[2].gobo". A long key is cut.
std::string member_path(std::string_view parent, std::string_view key);
std::string element_path(std::string_view parent, std::size_t index);

// An error at a JSON path of a file: "FILE: PATH: WHAT", or "FILE: WHAT" at the root.
Error error_at(std::string_view file, std::string_view path, const std::string& what);

// A JSON value together with where it came from, for messages.
class JsonNode {
public:
    JsonNode(const nlohmann::json& value, std::string file, std::string path)
        : value_(&value), file_(std::move(file)), path_(std::move(path)) {}

    const nlohmann::json& value() const { return *value_; }
    const std::string& path() const { return path_; }
    bool has(const char* key) const { return value_->is_object() && value_->contains(key); }

    JsonNode child(const char* key) const;  // precondition: has(key)
    JsonNode element(std::size_t index) const;

    // Errors name this node: "FILE: PATH: WHAT".
    Error error(const std::string& what) const;

    Result<void> expect_object(std::initializer_list<const char*> allowed_keys) const;
    Result<void> expect_array() const;
    // Strings hold at most max_bytes (previs/core/text.hpp): kMaxNameBytes for names.
    Result<std::string> as_string(std::size_t max_bytes = kMaxTextBytes) const;
    Result<int> as_int(int lo, int hi) const;  // a whole number in [lo, hi]

    // Numbers are read as floats and must lie in their field's range.
    Result<float> as_number(Range range) const;
    Result<glm::vec3> as_vec3(Range range) const;  // each component in range
    Result<glm::vec2> as_vec2(Range range) const;

    // Optional fields keep `fallback` when absent.
    Result<float> number(const char* key, float fallback, Range range) const;
    Result<glm::vec3> vec3(const char* key, glm::vec3 fallback, Range range) const;
    Result<std::string> string(const char* key, std::size_t max_bytes = kMaxTextBytes) const;  // required
    Result<std::string> non_empty_string(const char* key, std::size_t max_bytes = kMaxTextBytes) const;

private:
    const nlohmann::json* value_;
    std::string file_;
    std::string path_;
};

// A value as messages show it: its JSON text, cut at 40 characters.
std::string describe(const nlohmann::json& v);

// A wheel slot given by its index (0 = open) or its name: "unknown slot "Moon" of the first gobo
// wheel ("Open", "Star", ...)", "9 is out of range [0, 8] of the first gobo wheel".
Result<int> read_wheel_slot(const JsonNode& node, const Wheel& wheel, std::string_view wheel_name);

}  // namespace previs::io
