// Fixture numbers as designers type them: "101-104, 201".
#pragma once

#include <optional>
#include <string_view>
#include <string>
#include <vector>

#include "previs/core/result.hpp"
#include "previs/core/rig.hpp"

namespace previs {

// "101-104, 201" -> the fixture numbers; nullopt if the text is not such a list (a range spans at
// most 10,000 numbers, the list at most 100,000).
std::optional<std::vector<int>> parse_fixture_numbers(const std::string& text);

// The numbers as such a list, runs of consecutive numbers as ranges: "101-107, 201-209".
std::string format_fixture_numbers(std::vector<int> numbers);

// Indices into rig.fixtures of the fixtures numbered in `numbers`, in rig order.
std::vector<std::size_t> fixtures_numbered(const Rig& rig, const std::vector<int>& numbers);

// The fixtures a typed selection names, in rig order; refused when `text` is not such a list
// (`"x" is not a list of fixture numbers such as "101-104, 201"`) or names a number the rig lacks
// (`no fixtures 105-110 in the rig`): a selection is what was asked for or nothing changes, as
// consoles answer an unknown channel.
Result<std::vector<std::size_t>> select_numbered(const Rig& rig, std::string_view text);

}  // namespace previs
