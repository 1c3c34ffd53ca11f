#include "previs/control/slot_writes.hpp"

#include <algorithm>
#include <charconv>
#include <string_view>

#include "previs/core/text.hpp"

namespace previs::control {

namespace {

bool parse_int(std::string_view text, int& out) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc{} && end == text.data() + text.size();
}

}  // namespace

Result<std::vector<SlotWrite>> parse_slot_writes(const std::string& text) {
    std::vector<SlotWrite> writes;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        const std::string item = text.substr(at, comma - at);
        const auto dot = item.find('.'), eq = item.find('=');
        SlotWrite w;
        if (dot == std::string::npos || eq == std::string::npos || eq < dot ||
            !parse_int(std::string_view(item).substr(0, dot), w.universe) ||
            !parse_int(std::string_view(item).substr(dot + 1, eq - dot - 1), w.slot) ||
            !parse_int(std::string_view(item).substr(eq + 1), w.value))
            return fail("--set: " + in_quotes(item) + ": expected UNIVERSE.SLOT=VALUE, e.g. 1.5=255");
        if (w.universe < 1 || w.universe > 128)
            return fail("--set: " + in_quotes(item) + ": universe " + std::to_string(w.universe) + " is not 1..128");
        if (w.slot < 1 || w.slot > 512)
            return fail("--set: " + in_quotes(item) + ": slot " + std::to_string(w.slot) + " is not 1..512");
        if (w.value < 0 || w.value > 255)
            return fail("--set: " + in_quotes(item) + ": value " + std::to_string(w.value) + " is not 0..255");
        writes.push_back(w);
        at = comma + 1;
    }
    return writes;
}

}  // namespace previs::control
