// Reads typed fields out of parsed JSON, turning every mismatch into a one-line error that names
// the file, the JSON path and the offending value.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "previs/core/fixture_type.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

// Parses a whole file; a syntax error names the line and column.
Result<nlohmann::json> parse_json_file(const std::filesystem::path& file);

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
    Result<std::string> as_string() const;
    Result<float> as_number() const;
    Result<glm::vec3> as_vec3() const;
    Result<glm::vec2> as_vec2() const;

    // Optional fields keep `fallback` when absent.
    Result<float> number(const char* key, float fallback) const;
    Result<float> number_in(const char* key, float fallback, float lo, float hi,
                            bool open_interval) const;
    Result<glm::vec3> vec3(const char* key, glm::vec3 fallback) const;
    Result<glm::vec3> unit_vec3(const char* key, glm::vec3 fallback) const;  // each in [0, 1]
    Result<std::string> string(const char* key) const;  // required

private:
    const nlohmann::json* value_;
    std::string file_;
    std::string path_;
};

// Shortest decimal form of a number for messages ("190", "0.5").
std::string format_number(double value);

// A value as messages show it: its JSON text, cut at 40 characters.
std::string describe(const nlohmann::json& v);
// "name", quoted as messages quote names.
std::string in_quotes(std::string_view s);

// A wheel slot given by its index (0 = open) or its name: "unknown slot "Moon" of the first gobo
// wheel ("Open", "Star", ...)", "9 is out of range [0, 8] of the first gobo wheel".
Result<int> read_wheel_slot(const JsonNode& node, const Wheel& wheel, std::string_view wheel_name);

}  // namespace previs::io

// Unwraps a Result into `var`, or returns its error from the enclosing function.
#define PREVIS_TRY(var, expr)                                           \
    auto var##_result = (expr);                                         \
    if (!var##_result) return std::unexpected(var##_result.error());    \
    auto var = std::move(*var##_result)

// Returns the error of a Result<void> from the enclosing function, if it holds one.
#define PREVIS_CHECK(expr)                                                       \
    do {                                                                         \
        if (auto check_result = (expr); !check_result)                           \
            return std::unexpected(check_result.error());                        \
    } while (false)
