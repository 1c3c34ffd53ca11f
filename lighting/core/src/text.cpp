#include "previs/core/text.hpp"

#include <charconv>

#include <algorithm>

namespace previs {

std::string excerpt(std::string_view text, std::size_t max) {
    if (text.size() <= max) return std::string(text);
    std::size_t cut = max - 3;
    // Not inside a character: back up over UTF-8 continuation bytes (10xxxxxx).
    while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    std::string out(text.substr(0, cut));
    return out += "...";
}

std::string excerpt_words(std::string_view text, std::size_t max_word) {
    std::string out;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t space = std::min(text.find(' ', at), text.size());
        if (at > 0) out += ' ';
        out += excerpt(text.substr(at, space - at), max_word);
        at = space + 1;
    }
    return out;
}

// Appended rather than concatenated from a literal: GCC 12 at -O3 warns (-Wrestrict) wrongly on
// "x" + std::string.
std::string in_quotes(std::string_view text) {
    std::string out(1, '"');
    out += excerpt(text, kQuotedBytes);
    return out += '"';
}

Result<void> check_length(std::string_view text, std::size_t max) {
    if (text.size() <= max) return {};
    return fail(std::to_string(text.size()) + " bytes " + in_quotes(text) + ": at most " + std::to_string(max));
}

Result<void> check_name(std::string_view what, std::string_view name) {
    auto checked = check_length(name, kMaxNameBytes);
    if (!checked) return fail(std::string(what) + ": " + checked.error().message);
    return checked;
}

std::optional<int> whole_number(std::string_view word, int lo, int hi) {
    int value = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || value < lo || value > hi) return std::nullopt;
    return value;
}

}  // namespace previs
