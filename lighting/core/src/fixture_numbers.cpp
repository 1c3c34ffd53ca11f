#include "previs/core/fixture_numbers.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <string_view>
#include <unordered_map>
#include <unordered_set>

#include "previs/core/text.hpp"

namespace previs {

namespace {
constexpr std::size_t kMaxListedNumbers = 100000;
}

std::optional<std::vector<int>> parse_fixture_numbers(const std::string& text) {
    std::vector<int> numbers;
    std::stringstream in(text);
    std::string part;
    while (std::getline(in, part, ',')) {
        part.erase(0, part.find_first_not_of(' '));
        part.erase(part.find_last_not_of(' ') + 1);
        if (part.empty()) continue;
        int lo = 0, hi = 0;
        const auto dash = part.find('-', 1);
        const auto parse = [](std::string_view s, int& v) {
            const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            return ec == std::errc() && end == s.data() + s.size();
        };
        if (dash == std::string::npos) {
            if (!parse(part, lo)) return std::nullopt;
            hi = lo;
        } else if (!parse(std::string_view(part).substr(0, dash), lo) ||
                   !parse(std::string_view(part).substr(dash + 1), hi) || hi < lo || hi - lo > 10000) {
            return std::nullopt;
        }
        // Bounded in all, not only per range: a pasted list repeating "1-10000" stays small.
        if (numbers.size() + std::size_t(hi - lo) >= kMaxListedNumbers) return std::nullopt;
        for (int n = lo; n <= hi; ++n) numbers.push_back(n);
    }
    return numbers;
}

std::vector<std::size_t> fixtures_numbered(const Rig& rig, const std::vector<int>& numbers) {
    const std::unordered_set<int> wanted(numbers.begin(), numbers.end());
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i)
        if (wanted.contains(rig.fixtures[i].number)) indices.push_back(i);
    return indices;
}

namespace {

// A list's item "N.k" or "N.k-l": fixture N's cells k to l (from 1).
struct CellItem {
    int number = 0;
    int from = 0, to = 0;
};

bool whole(std::string_view s, int& v) {
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size() && v >= 0;
}

// The list's whole-fixture numbers and its cell items; nullopt where an item is neither.
std::optional<std::pair<std::vector<int>, std::vector<CellItem>>> parse_selection(std::string_view text) {
    std::string numbers_text;
    std::vector<CellItem> cells;
    std::size_t at = 0;
    while (at <= text.size()) {
        const std::size_t comma = std::min(text.find(',', at), text.size());
        std::string_view part = text.substr(at, comma - at);
        at = comma + 1;
        const std::size_t dot = part.find('.');
        if (dot == std::string_view::npos) {
            numbers_text += std::string(part) + ",";
            continue;
        }
        while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
        while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
        const std::size_t d = part.find('.');
        CellItem item;
        const std::string_view cell = part.substr(d + 1);
        const std::size_t dash = cell.find('-');
        if (!whole(part.substr(0, d), item.number) || !whole(cell.substr(0, dash), item.from)) return std::nullopt;
        item.to = item.from;
        if (dash != std::string_view::npos && !whole(cell.substr(dash + 1), item.to)) return std::nullopt;
        if (item.from < 1 || item.to < item.from || item.to - item.from > 10000) return std::nullopt;
        if (cells.size() >= kMaxListedNumbers) return std::nullopt;
        cells.push_back(item);
    }
    auto numbers = parse_fixture_numbers(numbers_text);
    if (!numbers) return std::nullopt;
    return std::pair{std::move(*numbers), std::move(cells)};
}

}  // namespace

Result<std::vector<CellRef>> select_cells(const Rig& rig, std::string_view text) {
    const auto parsed = parse_selection(text);
    if (!parsed || (parsed->first.empty() && parsed->second.empty()))
        return fail(in_quotes(text) + " is not a list of fixture numbers such as \"101-104, 201\"");
    const auto& [numbers, cells] = *parsed;
    std::unordered_map<int, std::size_t> in_rig;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) in_rig.emplace(rig.fixtures[i].number, i);
    std::vector<int> missing;
    for (const int n : numbers)
        if (!in_rig.contains(n)) missing.push_back(n);
    for (const CellItem& c : cells)
        if (!in_rig.contains(c.number)) missing.push_back(c.number);
    if (!missing.empty()) {
        const std::string list = format_fixture_numbers(missing);
        const bool one = list.find_first_of(",-") == std::string::npos;
        return fail("no fixture" + std::string(one ? " " : "s ") + excerpt(list, kQuotedBytes) + " in the rig");
    }
    // Per fixture: whole, and which cells; then in rig order.
    std::vector<bool> whole_fixture(rig.fixtures.size(), false);
    std::vector<std::vector<bool>> chosen(rig.fixtures.size());
    for (const int n : numbers) whole_fixture[in_rig.at(n)] = true;
    for (const CellItem& c : cells) {
        const std::size_t i = in_rig.at(c.number);
        const std::size_t count = rig.types[rig.fixtures[i].type].cells.size();
        if (count == 0) return fail("fixture " + std::to_string(c.number) + " has no cells");
        if (std::size_t(c.to) > count)
            return fail("fixture " + std::to_string(c.number) + " has no cell " + std::to_string(c.to) + " (cells 1-" +
                        std::to_string(count) + ")");
        chosen[i].resize(count, false);
        for (int k = c.from; k <= c.to; ++k) chosen[i][std::size_t(k - 1)] = true;
    }
    std::vector<CellRef> out;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        if (whole_fixture[i]) out.push_back({i, std::nullopt});
        for (std::size_t k = 0; k < chosen[i].size(); ++k)
            if (chosen[i][k]) out.push_back({i, k});
    }
    return out;
}

Result<std::vector<std::size_t>> select_numbered(const Rig& rig, std::string_view text) {
    const auto chosen = select_cells(rig, text);
    if (!chosen) return std::unexpected(chosen.error());
    std::vector<std::size_t> fixtures;
    for (const CellRef& c : *chosen)
        if (fixtures.empty() || fixtures.back() != c.fixture) fixtures.push_back(c.fixture);
    return fixtures;
}

std::string format_fixture_numbers(std::vector<int> numbers) {
    std::sort(numbers.begin(), numbers.end());
    numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
    std::ostringstream out;
    for (std::size_t i = 0; i < numbers.size();) {
        std::size_t j = i;
        while (j + 1 < numbers.size() && numbers[j + 1] == numbers[j] + 1) ++j;
        out << (i > 0 ? ", " : "") << numbers[i];
        if (j > i) out << "-" << numbers[j];
        i = j + 1;
    }
    return out.str();
}

}  // namespace previs
