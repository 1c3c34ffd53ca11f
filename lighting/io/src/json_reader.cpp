#include "json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

std::string at_line(const std::filesystem::path& file, const std::string& text, std::size_t byte) {
    const auto [line, column] = line_and_column(text, byte);
    return file.string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": ";
}

// Where the text first opens a bracket deeper than `max` (brackets in strings do not count), or
// npos. nlohmann parses iteratively, but printing and copying a document recurse: a deep one
// would overflow the stack later, so it is refused before it is parsed.
std::size_t too_deep_at(std::string_view text, int max) {
    int depth = 0;
    bool in_string = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max) return i;
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::string_view::npos;
}

// nlohmann quotes the token it stopped at ("...; last read: 'TOKEN'"), which can be the rest of
// the file (a string never closed): keep its start.
std::string shorten_last_read(const std::string& what) {
    const std::string marker = "last read: '";
    const auto at = what.find(marker);
    const auto end = what.rfind('\'');
    if (at == std::string::npos || end < at + marker.size()) return what;
    const auto start = at + marker.size();
    return what.substr(0, start) + excerpt(std::string_view(what).substr(start, end - start), 40) + what.substr(end);
}

// Builds the document as nlohmann's own parser does, but refuses a key given twice in one object,
// which that parser lets the last one win silently: a typo'd duplicate must fail like an unknown
// field. Paths are kept per open container for that message.
class DocumentBuilder {
public:
    using json = nlohmann::json;

    bool null() { return add(nullptr); }
    bool boolean(bool v) { return add(v); }
    bool number_integer(json::number_integer_t v) { return add(v); }
    bool number_unsigned(json::number_unsigned_t v) { return add(v); }
    bool number_float(json::number_float_t v, const std::string&) { return add(v); }
    bool string(std::string& v) { return add(std::move(v)); }
    bool binary(json::binary_t& v) { return add(json::binary(std::move(v))); }
    bool start_object(std::size_t) { return open(json::object()); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }

    bool key(std::string& k) {
        Frame& top = open_.back();
        if (top.value->contains(k)) {
            duplicate_ = {top.path, k};
            return false;
        }
        top.key = std::move(k);
        return true;
    }

    bool parse_error(std::size_t position, const std::string& token, const json::exception& e) {
        error_position_ = position;
        if (e.id == 406) {  // out_of_range: a number beyond a double, such as 1e999
            error_ = "number " + excerpt(token, 40) + " is out of range";
        } else {
            // Keep nlohmann's explanation, drop its "[json.exception...] parse error at ...:" prefix.
            std::string what = e.what();
            if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
            error_ = "malformed JSON: " + shorten_last_read(what);
        }
        return false;
    }

    json& root() { return root_; }
    const std::optional<std::pair<std::string, std::string>>& duplicate() const { return duplicate_; }
    std::size_t error_position() const { return error_position_; }
    const std::string& error() const { return error_; }

private:
    struct Frame {
        json* value;
        std::string path;
        std::string key;  // of the member being read, in an object
    };

    // Puts `v` where the parser is: the root, the next element of an array or the current key's
    // value.
    json* place(json&& v) {
        if (open_.empty()) {
            root_ = std::move(v);
            return &root_;
        }
        Frame& top = open_.back();
        if (top.value->is_array()) {
            top.value->push_back(std::move(v));
            return &top.value->back();
        }
        json& slot = (*top.value)[top.key];
        slot = std::move(v);
        return &slot;
    }

    bool add(json&& v) {
        place(std::move(v));
        return true;
    }
    bool open(json&& container) {
        std::string path;
        if (!open_.empty()) {
            const Frame& top = open_.back();
            path = top.value->is_array() ? element_path(top.path, top.value->size()) : member_path(top.path, top.key);
        }
        json* value = place(std::move(container));
        open_.push_back({value, std::move(path), {}});
        return true;
    }
    bool close() {
        open_.pop_back();
        return true;
    }

    json root_;
    std::vector<Frame> open_;
    std::optional<std::pair<std::string, std::string>> duplicate_;  // object path, key
    std::size_t error_position_ = 0;
    std::string error_;
};

}  // namespace

std::string Range::text() const {
    return (open_lo ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (open_hi ? ")" : "]");
}

std::string member_path(std::string_view parent, std::string_view key) {
    std::string path(parent);
    if (!path.empty()) path += '.';
    return path += excerpt(key, 40);
}

std::string element_path(std::string_view parent, std::size_t index) {
    return std::string(parent) + "[" + std::to_string(index) + "]";
}

Error error_at(std::string_view file, std::string_view path, const std::string& what) {
    std::string message(file);
    message += ": ";
    if (!path.empty()) (message += path) += ": ";
    return Error{message + what};
}

std::string describe(const nlohmann::json& v) { return excerpt(v.dump(), 40); }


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
        return std::unexpected(
            node.error("unknown slot " + in_quotes(name) + " of the " + std::string(wheel_name) + " (" + list + ")"));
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

Result<nlohmann::json> parse_json_file(const std::filesystem::path& file) {
    PREVIS_TRY(text, read_input_file(file, "JSON file", kMaxJsonBytes, "cannot open file"));
    if (const std::size_t deep = too_deep_at(text, kMaxJsonDepth); deep != std::string_view::npos)
        return fail(at_line(file, text, deep + 1) + "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    DocumentBuilder builder;
    if (nlohmann::json::sax_parse(text, &builder)) return std::move(builder.root());
    if (const auto& duplicate = builder.duplicate())
        return std::unexpected(
            error_at(file.string(), duplicate->first, "duplicate field " + in_quotes(duplicate->second)));
    return fail(at_line(file, text, builder.error_position()) + builder.error());
}

JsonNode JsonNode::child(const char* key) const { return JsonNode(value_->at(key), file_, member_path(path_, key)); }

JsonNode JsonNode::element(std::size_t index) const {
    return JsonNode(value_->at(index), file_, element_path(path_, index));
}

Error JsonNode::error(const std::string& what) const { return error_at(file_, path_, what); }

Result<void> JsonNode::expect_object(std::initializer_list<const char*> allowed) const {
    if (!value_->is_object()) return std::unexpected(error("expected an object, got " + describe(*value_)));
    for (const auto& [key, _] : value_->items()) {
        const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* k) { return key == k; });
        if (!known) return std::unexpected(error("unknown field " + in_quotes(key)));
    }
    return {};
}

Result<void> JsonNode::expect_array() const {
    if (!value_->is_array()) return std::unexpected(error("expected an array, got " + describe(*value_)));
    return {};
}

Result<std::string> JsonNode::as_string(std::size_t max_bytes) const {
    if (!value_->is_string()) return std::unexpected(error("expected a string, got " + describe(*value_)));
    const auto& text = value_->get_ref<const std::string&>();
    if (auto bounded = check_length(text, max_bytes); !bounded) return std::unexpected(error(bounded.error().message));
    return text;
}

Result<int> JsonNode::as_int(int lo, int hi) const {
    if (!value_->is_number_integer())
        return std::unexpected(error("expected a whole number, got " + describe(*value_)));
    // Compared as double: exact far beyond any range asked for here, and no unsigned wrap-around.
    const double d = value_->get<double>();
    if (d < lo || d > hi)
        return std::unexpected(
            error(value_->dump() + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"));
    return int(value_->get<std::int64_t>());
}

// Compared as the double JSON holds: 1e308 is finite there but would become an infinite float.
Result<float> JsonNode::as_number(Range range) const {
    if (!value_->is_number()) return std::unexpected(error("expected a number, got " + describe(*value_)));
    const double v = value_->get<double>();
    if (!range.contains(v)) return std::unexpected(error(format_number(v) + " is out of range " + range.text()));
    return float(v);
}

namespace {

// [x, y] or [x, y, z]: N numbers, each in `range`; `shape` names the form in messages.
template <int N>
Result<glm::vec<N, float>> read_components(const JsonNode& node, Range range, const char* shape) {
    const nlohmann::json& v = node.value();
    if (!v.is_array() || v.size() != N || !std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_number(); }))
        return std::unexpected(node.error(std::string("expected ") + shape + ", got " + describe(v)));
    if (!std::all_of(v.begin(), v.end(), [&](const auto& e) { return range.contains(e.template get<double>()); }))
        return std::unexpected(node.error(describe(v) + " has a component outside " + range.text()));
    glm::vec<N, float> out;
    for (int c = 0; c < N; ++c) out[c] = v[std::size_t(c)].get<float>();
    return out;
}

}  // namespace

Result<glm::vec3> JsonNode::as_vec3(Range range) const { return read_components<3>(*this, range, "[x, y, z]"); }

Result<glm::vec2> JsonNode::as_vec2(Range range) const { return read_components<2>(*this, range, "[x, y]"); }

Result<float> JsonNode::number(const char* key, float fallback, Range range) const {
    if (!has(key)) return fallback;
    return child(key).as_number(range);
}

Result<glm::vec3> JsonNode::vec3(const char* key, glm::vec3 fallback, Range range) const {
    if (!has(key)) return fallback;
    return child(key).as_vec3(range);
}

Result<std::string> JsonNode::string(const char* key, std::size_t max_bytes) const {
    if (!has(key)) return std::unexpected(error("missing field " + in_quotes(key)));
    return child(key).as_string(max_bytes);
}

Result<std::string> JsonNode::non_empty_string(const char* key, std::size_t max_bytes) const {
    PREVIS_TRY(text, string(key, max_bytes));
    if (text.empty()) return std::unexpected(child(key).error("expected a non-empty string, got \"\""));
    return text;
}

}  // namespace previs::io
