#include "previs/core/fixture_numbers.hpp"

#include <algorithm>
#include <charconv>
#include <sstream>
#include <string_view>

namespace previs {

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
        for (int n = lo; n <= hi; ++n) numbers.push_back(n);
    }
    return numbers;
}

std::vector<std::size_t> fixtures_numbered(const Rig& rig, const std::vector<int>& numbers) {
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i)
        if (std::find(numbers.begin(), numbers.end(), rig.fixtures[i].number) != numbers.end()) indices.push_back(i);
    return indices;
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
