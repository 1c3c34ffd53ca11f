#include "previs/core/fixture_numbers.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <string_view>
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

Result<std::vector<std::size_t>> select_numbered(const Rig& rig, std::string_view text) {
    const auto numbers = parse_fixture_numbers(std::string(text));
    if (!numbers || numbers->empty())
        return fail(in_quotes(text) + " is not a list of fixture numbers such as \"101-104, 201\"");
    std::unordered_set<int> in_rig;
    for (const Fixture& f : rig.fixtures) in_rig.insert(f.number);
    std::vector<int> missing;
    for (const int n : *numbers)
        if (!in_rig.contains(n)) missing.push_back(n);
    if (!missing.empty()) {
        const std::string list = format_fixture_numbers(missing);
        const bool one = list.find_first_of(",-") == std::string::npos;
        return fail("no fixture" + std::string(one ? " " : "s ") + excerpt(list, kQuotedBytes) + " in the rig");
    }
    return fixtures_numbered(rig, *numbers);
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
