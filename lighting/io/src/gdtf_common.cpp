#include "gdtf_common.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "input.hpp"

namespace previs::io::gdtf {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r'))
        s.remove_suffix(1);
    return s;
}

std::optional<double> parse_double(std::string_view s) {
    s = trim(s);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// Comma-separated numbers.
std::optional<std::vector<double>> parse_numbers(std::string_view s) {
    std::vector<double> out;
    while (true) {
        const std::size_t comma = s.find(',');
        auto v = parse_double(s.substr(0, comma));
        if (!v) return std::nullopt;
        out.push_back(*v);
        if (comma == std::string_view::npos) return out;
        s.remove_prefix(comma + 1);
    }
}

// "{a,b,c}{d,e,f}..." into rows.
std::optional<std::vector<std::vector<double>>> parse_rows(std::string_view s) {
    std::vector<std::vector<double>> rows;
    s = trim(s);
    while (!s.empty()) {
        if (s.front() != '{') return std::nullopt;
        const std::size_t close = s.find('}');
        if (close == std::string_view::npos) return std::nullopt;
        auto row = parse_numbers(s.substr(1, close - 1));
        if (!row) return std::nullopt;
        rows.push_back(std::move(*row));
        s = trim(s.substr(close + 1));
        if (rows.size() > 4) return std::nullopt;
    }
    return rows;
}

std::string number_text(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6f", v);
    return buffer;
}

}  // namespace

std::optional<std::uint32_t> parse_dmx_value(std::string_view text, int bytes) {
    text = trim(text);
    const std::size_t slash = text.find('/');
    if (slash == std::string_view::npos || bytes < 1 || bytes > 3) return std::nullopt;
    std::string_view count = text.substr(slash + 1);
    const bool shifting = !count.empty() && count.back() == 's';
    if (shifting) count.remove_suffix(1);
    std::uint64_t value = 0;
    int n = 0;
    const std::string_view digits = text.substr(0, slash);
    if (auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
        digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
        return std::nullopt;
    if (auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
        count.empty() || ec != std::errc() || end != count.data() + count.size() || n < 1 || n > 4)
        return std::nullopt;
    if (value >= (std::uint64_t(1) << (8 * n))) return std::nullopt;
    if (n > bytes) return std::uint32_t(value >> (8 * (n - bytes)));  // the channel's top bytes
    if (n == bytes) return std::uint32_t(value);
    if (shifting) return std::uint32_t(value << (8 * (bytes - n)));
    // Mirroring: the value's bytes repeated into the lower ones (255/1 -> 255/255).
    std::uint64_t out = value;
    for (int filled = n; filled < bytes;) {
        const int take = std::min(n, bytes - filled);
        out = (out << (8 * take)) | (value >> (8 * (n - take)));
        filled += take;
    }
    return std::uint32_t(out);
}

std::string dmx_value_text(std::uint32_t value, int bytes) {
    return std::to_string(value) + "/" + std::to_string(bytes);
}

std::optional<glm::mat4> parse_matrix(std::string_view text) {
    auto rows = parse_rows(text);
    if (!rows || rows->size() != 4) return std::nullopt;
    glm::mat4 m(1.0f);
    for (int r = 0; r < 4; ++r) {
        if ((*rows)[r].size() != 4) return std::nullopt;
        for (int c = 0; c < 4; ++c) m[c][r] = float((*rows)[r][c]);  // stored by rows, glm by columns
    }
    return m;
}

std::string matrix_text(const glm::mat4& m) {
    std::string out;
    for (int r = 0; r < 4; ++r) {
        out += "{";
        for (int c = 0; c < 4; ++c) out += (c ? "," : "") + number_text(m[c][r]);
        out += "}";
    }
    return out;
}

std::optional<glm::mat3> parse_rotation(std::string_view text) {
    auto rows = parse_rows(text);
    if (!rows || rows->size() != 3) return std::nullopt;
    glm::mat3 m(1.0f);
    for (int r = 0; r < 3; ++r) {
        if ((*rows)[r].size() != 3) return std::nullopt;
        for (int c = 0; c < 3; ++c) m[c][r] = float((*rows)[r][c]);
    }
    return m;
}

namespace {
// CIE 1931 XYZ to linear sRGB (D65), IEC 61966-2-1.
const glm::mat3 kXyzToRgb = glm::transpose(glm::mat3(3.2406f, -1.5372f, -0.4986f,  //
                                                     -0.9689f, 1.8758f, 0.0415f,   //
                                                     0.0557f, -0.2040f, 1.0570f));
}  // namespace

std::optional<glm::vec3> parse_cie_color(std::string_view text) {
    auto v = parse_numbers(text);
    if (!v || v->size() != 3) return std::nullopt;
    const double x = (*v)[0], y = (*v)[1], big_y = (*v)[2] / 100.0;
    if (!(x >= 0 && x <= 1 && y > 0 && y <= 1 && big_y >= 0 && big_y <= 10)) return std::nullopt;
    const glm::vec3 xyz(float(x / y * big_y), float(big_y), float((1.0 - x - y) / y * big_y));
    glm::vec3 rgb = glm::max(kXyzToRgb * xyz, glm::vec3(0.0f));
    // A filter passes at most all the light: a colour out of gamut keeps its hue.
    const float top = std::max({rgb.x, rgb.y, rgb.z});
    if (top > 1.0f) rgb /= top;
    return rgb;
}

std::string cie_color_text(const glm::vec3& linear_rgb) {
    const glm::vec3 xyz = glm::inverse(kXyzToRgb) * glm::clamp(linear_rgb, 0.0f, 1.0f);
    const float sum = xyz.x + xyz.y + xyz.z;
    if (!(sum > 0.0f)) return "0.312700,0.329000,0.000000";  // black: the white point at no light
    return number_text(xyz.x / sum) + "," + number_text(xyz.y / sum) + "," + number_text(xyz.y * 100.0);
}

void Losses::add(const std::string& kind, const std::string& what) {
    auto& list = by_kind_[kind];
    if (std::find(list.begin(), list.end(), what) == list.end()) list.push_back(what);
}

std::vector<std::string> Losses::lines() const {
    constexpr std::size_t kShown = 8;
    std::vector<std::string> out;
    for (const auto& [kind, list] : by_kind_) {
        std::string line = kind + " (" + std::to_string(list.size()) + "): ";
        for (std::size_t i = 0; i < list.size() && i < kShown; ++i) line += (i ? ", " : "") + excerpt(list[i], 60);
        if (list.size() > kShown) line += ", ...";
        out.push_back(std::move(line));
    }
    return out;
}

}  // namespace previs::io::gdtf
