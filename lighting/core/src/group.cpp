#include "previs/core/group.hpp"

#include <algorithm>
#include <cassert>

#include "previs/core/rig_edit.hpp"  // fixtures_after

namespace previs {

namespace {

std::vector<Group>::iterator group_at(std::vector<Group>& groups, int number) {
    return std::lower_bound(groups.begin(), groups.end(), number, [](const Group& g, int n) { return g.number < n; });
}

Result<std::vector<Group>::iterator> existing(std::vector<Group>& groups, int number) {
    const auto it = group_at(groups, number);
    if (it == groups.end() || it->number != number) return fail("no group " + std::to_string(number));
    return it;
}

}  // namespace

const Group* find_group(std::span<const Group> groups, int number) {
    const auto it =
        std::lower_bound(groups.begin(), groups.end(), number, [](const Group& g, int n) { return g.number < n; });
    return it != groups.end() && it->number == number ? &*it : nullptr;
}

std::string member_text(const Rig& rig, const CellRef& member) {
    assert(member.fixture < rig.fixtures.size());
    const std::string number = std::to_string(rig.fixtures[member.fixture].number);
    return member.cell ? number + "." + std::to_string(*member.cell + 1) : number;
}

std::vector<std::size_t> selected_fixtures(std::span<const CellRef> selection) {
    std::vector<std::size_t> fixtures;
    for (const CellRef& c : selection)
        if (std::find(fixtures.begin(), fixtures.end(), c.fixture) == fixtures.end()) fixtures.push_back(c.fixture);
    return fixtures;
}

Result<std::vector<CellRef>> group_members(const Rig& rig, std::span<const CellRef> members) {
    if (members.empty()) return fail("the selection is empty");
    std::vector<CellRef> kept;
    for (const CellRef& m : members) {
        if (m.fixture >= rig.fixtures.size())
            return fail("no fixture at index " + std::to_string(m.fixture) + " in the rig");
        const Fixture& f = rig.fixtures[m.fixture];
        const std::size_t cells = rig.types[f.type].cells.size();
        if (m.cell && cells == 0) return fail("fixture " + std::to_string(f.number) + " has no cells");
        if (m.cell && *m.cell >= cells)
            return fail("fixture " + std::to_string(f.number) + " has no cell " + std::to_string(*m.cell + 1) +
                        " (cells 1-" + std::to_string(cells) + ")");
        if (std::find(kept.begin(), kept.end(), m) == kept.end()) kept.push_back(m);
    }
    return kept;
}

Result<void> store_group(std::vector<Group>& groups, const Rig& rig, int number, std::span<const CellRef> members) {
    if (number < 1 || number > kMaxGroupNumber)
        return fail("group " + std::to_string(number) + " is out of range [1, " + std::to_string(kMaxGroupNumber) +
                    "]");
    auto checked = group_members(rig, members);
    if (!checked) return std::unexpected(checked.error());
    auto it = group_at(groups, number);
    if (it == groups.end() || it->number != number) it = groups.insert(it, Group{.number = number});
    it->members = std::move(*checked);
    return {};
}

Result<void> delete_group(std::vector<Group>& groups, int number) {
    auto it = existing(groups, number);
    if (!it) return std::unexpected(it.error());
    groups.erase(*it);
    return {};
}

Result<void> rename_group(std::vector<Group>& groups, int number, std::string name) {
    auto it = existing(groups, number);
    if (!it) return std::unexpected(it.error());
    (*it)->name = std::move(name);
    return {};
}

Result<void> move_group_member(std::vector<Group>& groups, int number, std::size_t from, std::size_t to) {
    auto it = existing(groups, number);
    if (!it) return std::unexpected(it.error());
    std::vector<CellRef>& members = (*it)->members;
    if (from >= members.size() || to >= members.size())
        return fail("group " + std::to_string(number) + " has " + std::to_string(members.size()) + " members");
    const CellRef moved = members[from];
    members.erase(members.begin() + std::ptrdiff_t(from));
    members.insert(members.begin() + std::ptrdiff_t(to), moved);
    return {};
}

bool remap_groups(std::vector<Group>& groups, std::span<const std::optional<std::size_t>> previous) {
    const FixtureMapping now_at = fixtures_after(previous);
    bool left = false;
    for (Group& g : groups) {
        std::vector<CellRef> kept;
        for (CellRef m : g.members) {
            if (m.fixture >= now_at.size() || !now_at[m.fixture]) {
                left = true;
                continue;
            }
            m.fixture = *now_at[m.fixture];
            kept.push_back(m);
        }
        g.members = std::move(kept);
    }
    return left;
}

}  // namespace previs
