// Groups as consoles number them ("group 2"): optionally named, ordered sets of fixtures and of
// cells. The order is the designer's, and what fans and effect phases follow. Groups hold fixture
// indices, so they follow rig edits as cue values do (remap_groups); files name the members by
// fixture number and "N.k" (docs/show-format.md, "groups").
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "previs/core/fixture_numbers.hpp"
#include "previs/core/result.hpp"
#include "previs/core/rig.hpp"

namespace previs {

inline constexpr int kMaxGroupNumber = 9999;

struct Group {
    int number = 1;                  // 1..kMaxGroupNumber, unique among the show's groups
    std::string name{};              // empty: "group 2" is all it is called
    std::vector<CellRef> members{};  // in the designer's order, each at most once

    bool operator==(const Group&) const = default;
};

// The group numbered `number` of `groups` (kept in ascending number), or null.
const Group* find_group(std::span<const Group> groups, int number);

// A member as files and the panels name it: "101", or "301.2" for a cell (from 1).
std::string member_text(const Rig& rig, const CellRef& member);

// The fixtures a selection names, in its order, each once (a cell stands for its fixture).
std::vector<std::size_t> selected_fixtures(std::span<const CellRef> selection);

// `members` checked against the rig (each fixture in it, each cell one of its type's), repeats
// dropped, the first kept: what a group or a selection may hold. Refused when empty ("the
// selection is empty").
Result<std::vector<CellRef>> group_members(const Rig& rig, std::span<const CellRef> members);

// Edits of a show's groups (ascending by number), each refused as one line, changing nothing:
// store makes group `number` of `members` (group_members) or gives an existing one these members,
// keeping its name; delete, rename and move need the group ("no group 7"); move puts member
// `from` at `to` (both indices into its members).
Result<void> store_group(std::vector<Group>& groups, const Rig& rig, int number, std::span<const CellRef> members);
Result<void> delete_group(std::vector<Group>& groups, int number);
Result<void> rename_group(std::vector<Group>& groups, int number, std::string name);
Result<void> move_group_member(std::vector<Group>& groups, int number, std::size_t from, std::size_t to);

// The rig changed: previous[i] is the index rig fixture i had before (nullopt: new). Members
// follow their fixtures; those of fixtures no longer in the rig leave their groups (a group may
// be left empty, keeping its number and name). Whether any member left.
bool remap_groups(std::vector<Group>& groups, std::span<const std::optional<std::size_t>> previous);

}  // namespace previs
