// Fixture numbers as designers type them: "101-104, 201", and cells of them: "301.2, 302.1-8".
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

// A fixture or one of its cells (FixtureType::cells) as a selection names it: "101" the whole
// fixture, "101.3" its third cell.
struct CellRef {
    std::size_t fixture = 0;            // index into rig.fixtures
    std::optional<std::size_t> cell{};  // index into its type's cells; none: the whole fixture

    bool operator==(const CellRef&) const = default;
};

// What a typed selection names, in rig order and each fixture's cells in order: "101-104, 201"
// whole fixtures, "301.2" a cell, "301.1-8" a fixture's cells 1 to 8. Refused when `text` is not
// such a list (`"x" is not a list of fixture numbers such as "101-104, 201"`), names a number the
// rig lacks (`no fixtures 105-110 in the rig`) or a cell its fixture lacks (`fixture 301 has no
// cell 17 (cells 1-16)`): a selection is what was asked for or nothing changes, as consoles
// answer an unknown channel.
Result<std::vector<CellRef>> select_cells(const Rig& rig, std::string_view text);

// The fixtures select_cells names (a cell's fixture for "301.2"), in rig order, each once.
Result<std::vector<std::size_t>> select_numbered(const Rig& rig, std::string_view text);

}  // namespace previs
