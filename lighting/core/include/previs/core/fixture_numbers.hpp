// Fixture numbers as designers type them: "101-104, 201".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "previs/core/rig.hpp"

namespace previs {

// "101-104, 201" -> the fixture numbers; nullopt if the text is not such a list.
std::optional<std::vector<int>> parse_fixture_numbers(const std::string& text);

// The numbers as such a list, runs of consecutive numbers as ranges: "101-107, 201-209".
std::string format_fixture_numbers(std::vector<int> numbers);

// Indices into rig.fixtures of the fixtures numbered in `numbers`, in rig order.
std::vector<std::size_t> fixtures_numbered(const Rig& rig, const std::vector<int>& numbers);

}  // namespace previs
