// The programmer's selection as consoles type it: "101 thru 108", "101 + 103 - 105",
// "101 thru 108 - 104", "301.2", "group 2", and the older lists "101-104, 201". The selection is
// ordered (the order it was given in): fans and effect phases follow it.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

#include "previs/core/fixture_numbers.hpp"
#include "previs/core/result.hpp"
#include "previs/core/rig.hpp"

namespace previs {

// Fixtures `first` to `last` by number, in that direction ("108 thru 101" runs down); one
// fixture when they are equal.
struct FixtureRange {
    int first = 0;
    int last = 0;

    bool operator==(const FixtureRange&) const = default;
};

// Cells `first` to `last` (from 1) of fixture `fixture`: "301.2", "301.1-8".
struct CellRange {
    int fixture = 0;
    int first = 0;
    int last = 0;

    bool operator==(const CellRange&) const = default;
};

// "group 2": the show's group 2, in its order (resolved by whoever holds the groups).
struct GroupSelection {
    int number = 0;

    bool operator==(const GroupSelection&) const = default;
};

using SelectionTerm = std::variant<FixtureRange, CellRange, GroupSelection>;

// A term added to the selection being built, or taken out of it ("- 104").
struct SelectionStep {
    bool remove = false;
    SelectionTerm term;

    bool operator==(const SelectionStep&) const = default;
};

// A typed selection: its steps in order, from nothing ("101 thru 104" replaces the selection) or,
// where the line begins with + or - as on a console ("+ 105", "- 103"), from the current one.
struct SelectionExpr {
    bool extends = false;
    std::vector<SelectionStep> steps;

    bool operator==(const SelectionExpr&) const = default;
};

// The selection at the start of `words`, and how many words it took (none: the line starts with
// no selection). Words are numbers ("101", "301.2", "301.1-8", the older "101-104"), "thru",
// "+", "-", "group N", with commas as "+" ("101-104, 201"). A refusal names the word it could not
// take: `selection: expected a fixture number after "thru", got "at"`.
struct ParsedSelection {
    std::optional<SelectionExpr> selection;
    std::size_t words = 0;
};
Result<ParsedSelection> parse_selection(std::span<const std::string_view> words);

// The members of group `number`, or why not ("no group 2"): the show's groups, where a caller has
// them (ShowSession's groups, once they are wired in).
using GroupMembers = std::function<Result<std::vector<CellRef>>(int number)>;

// The selection `expr` makes of `current` on `rig`: in the order given, each member once (a
// member added again keeps its first place); taking out a fixture takes out its cells too.
// Refused, as select_cells refuses, when it names a fixture the rig lacks (`no fixtures 105-110
// in the rig`), a cell its fixture lacks, or a group `groups` does not know.
Result<std::vector<CellRef>> resolve_selection(const Rig& rig, const SelectionExpr& expr,
                                               std::span<const CellRef> current, const GroupMembers& groups = {});

// The fixtures of `selection` (a cell's fixture for a cell), in its order, each once.
std::vector<std::size_t> fixtures_of(std::span<const CellRef> selection);

// The selection after the rig changed (previous[i]: the index fixture i had before, nullopt:
// new): members keep their order and follow their fixtures, those of fixtures gone are dropped;
// with `new_fixtures`, fixtures new to the rig become the selection instead (in rig order), to hang
// or set next, where there are any.
std::vector<CellRef> follow_rig(std::span<const CellRef> selection,
                                std::span<const std::optional<std::size_t>> previous, bool new_fixtures);

}  // namespace previs
