#include "json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace previs::io {

namespace {

// nlohmann reports the byte offset one past the failing character; turn it into line:column.
std::pair<std::size_t, std::size_t> line_and_column(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    const std::size_t end = std::min(byte == 0 ? 0 : byte - 1, text.size());
    for (std::size_t i = 0; i < end; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

}  // namespace

std::string describe(const nlohmann::json& v) {
    std::string s = v.dump();
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

// Appended rather than concatenated from a literal: GCC 12 at -O3 warns (-Wrestrict) wrongly on
// "x" + std::string.
std::string in_quotes(std::string_view s) {
    std::string out(1, '"');
    out += s;
    return out += '"';
}

Result<int> read_wheel_slot(const JsonNode& node, const Wheel& wheel, std::string_view wheel_name) {
    const nlohmann::json& v = node.value();
    const int last = int(wheel.slots.size()) - 1;
    if (v.is_string()) {
        const std::string name = v.get<std::string>();
        std::string list;
        for (std::size_t i = 0; i < wheel.slots.size(); ++i) {
            if (wheel.slots[i].name == name) return int(i);
            list += (list.empty() ? "" : ", ") + in_quotes(wheel.slots[i].name);
        }
        return std::unexpected(node.error("unknown slot " + in_quotes(name) + " of the " + std::string(wheel_name) +
                                          " (" + list + ")"));
    }
    if (!v.is_number_integer())
        return std::unexpected(node.error("expected a slot number or name, got " + describe(v)));
    // Compared as double: no unsigned wrap-around.
    const double slot = v.get<double>();
    if (slot < 0 || slot > last)
        return std::unexpected(node.error(v.dump() + " is out of range [0, " + std::to_string(last) + "] of the " +
                                          std::string(wheel_name)));
    return int(v.get<std::int64_t>());
}

std::string format_number(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

Result<nlohmann::json> parse_json_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return fail(file.string() + ": cannot open file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        const auto [line, column] = line_and_column(text, e.byte);
        // Keep nlohmann's explanation, drop its "[json.exception...] parse error at ...:" prefix.
        std::string what = e.what();
        if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        return fail(file.string() + ":" + std::to_string(line) + ":" + std::to_string(column) +
                    ": malformed JSON: " + what);
    }
}

JsonNode JsonNode::child(const char* key) const {
    return JsonNode(value_->at(key), file_, path_.empty() ? key : path_ + "." + key);
}

JsonNode JsonNode::element(std::size_t index) const {
    return JsonNode(value_->at(index), file_, path_ + "[" + std::to_string(index) + "]");
}

Error JsonNode::error(const std::string& what) const {
    return Error{file_ + ": " + (path_.empty() ? "" : path_ + ": ") + what};
}

Result<void> JsonNode::expect_object(std::initializer_list<const char*> allowed) const {
    if (!value_->is_object()) return std::unexpected(error("expected an object, got " + describe(*value_)));
    for (const auto& [key, _] : value_->items()) {
        const bool known = std::any_of(allowed.begin(), allowed.end(),
                                       [&](const char* k) { return key == k; });
        if (!known) return std::unexpected(error("unknown field \"" + key + "\""));
    }
    return {};
}

Result<void> JsonNode::expect_array() const {
    if (!value_->is_array()) return std::unexpected(error("expected an array, got " + describe(*value_)));
    return {};
}

Result<std::string> JsonNode::as_string() const {
    if (!value_->is_string()) return std::unexpected(error("expected a string, got " + describe(*value_)));
    return value_->get<std::string>();
}

Result<float> JsonNode::as_number() const {
    if (!value_->is_number()) return std::unexpected(error("expected a number, got " + describe(*value_)));
    const double v = value_->get<double>();
    if (!std::isfinite(v)) return std::unexpected(error("expected a finite number"));
    return float(v);
}

Result<glm::vec3> JsonNode::as_vec3() const {
    if (!value_->is_array() || value_->size() != 3 ||
        !std::all_of(value_->begin(), value_->end(), [](const auto& e) { return e.is_number(); }))
        return std::unexpected(error("expected [x, y, z], got " + describe(*value_)));
    return glm::vec3((*value_)[0].get<float>(), (*value_)[1].get<float>(), (*value_)[2].get<float>());
}

Result<glm::vec2> JsonNode::as_vec2() const {
    if (!value_->is_array() || value_->size() != 2 ||
        !std::all_of(value_->begin(), value_->end(), [](const auto& e) { return e.is_number(); }))
        return std::unexpected(error("expected [x, y], got " + describe(*value_)));
    return glm::vec2((*value_)[0].get<float>(), (*value_)[1].get<float>());
}

Result<float> JsonNode::number(const char* key, float fallback) const {
    if (!has(key)) return fallback;
    return child(key).as_number();
}

Result<float> JsonNode::number_in(const char* key, float fallback, float lo, float hi,
                                  bool open_interval) const {
    auto v = number(key, fallback);
    if (!v) return v;
    const bool inside = open_interval ? (*v > lo && *v < hi) : (*v >= lo && *v <= hi);
    if (!inside) {
        const std::string range = open_interval ? "(" + format_number(lo) + ", " + format_number(hi) + ")"
                                                : "[" + format_number(lo) + ", " + format_number(hi) + "]";
        return std::unexpected(child(key).error(format_number(*v) + " is out of range " + range));
    }
    return v;
}

Result<glm::vec3> JsonNode::unit_vec3(const char* key, glm::vec3 fallback) const {
    PREVIS_TRY(v, vec3(key, fallback));
    if (glm::any(glm::lessThan(v, glm::vec3(0))) || glm::any(glm::greaterThan(v, glm::vec3(1))))
        return std::unexpected(child(key).error(describe(child(key).value()) + " has a component outside [0, 1]"));
    return v;
}

Result<glm::vec3> JsonNode::vec3(const char* key, glm::vec3 fallback) const {
    if (!has(key)) return fallback;
    return child(key).as_vec3();
}

Result<std::string> JsonNode::string(const char* key) const {
    if (!has(key)) return std::unexpected(error(std::string("missing field \"") + key + "\""));
    return child(key).as_string();
}

}  // namespace previs::io
