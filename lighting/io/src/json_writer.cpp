#include "json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace previs::io {

Ordered number(double v) {
    if (std::abs(v) < 1e15 && v == std::trunc(v)) return Ordered(std::int64_t(v));
    return Ordered(v);
}

Ordered number(float v) {
    char text[32];
    const auto written = std::to_chars(text, text + sizeof text, v);
    double d = 0.0;
    std::from_chars(text, written.ptr, d);
    return number(d);
}

Ordered vec3_json(glm::vec3 v) { return Ordered::array({number(v.x), number(v.y), number(v.z)}); }

std::string compact(const Ordered& j) {
    const auto text = [](const Ordered& v) { return v.dump(-1, ' ', false, Ordered::error_handler_t::replace); };
    std::string out;
    if (j.is_object()) {
        out = "{";
        for (auto it = j.begin(); it != j.end(); ++it)
            out += (it == j.begin() ? "" : ", ") + text(Ordered(it.key())) + ": " + compact(it.value());
        return out + "}";
    }
    if (j.is_array()) {
        out = "[";
        for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + compact(j[i]);
        return out + "]";
    }
    return text(j);
}

}  // namespace previs::io
