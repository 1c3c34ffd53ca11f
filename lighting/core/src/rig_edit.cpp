#include "previs/core/rig_edit.hpp"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <map>
#include <unordered_map>

#include "previs/core/dmx.hpp"
#include "previs/core/text.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/free_slots.hpp"
#include "previs/core/light_count.hpp"
#include "previs/core/transform.hpp"

namespace previs {

namespace {

// GCC 12 has no <format>: messages are concatenated, numbers in their shortest exact form.
std::string number_text(float v) {
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
    return std::string(buffer, end);
}
std::string vec_text(const glm::vec3& v) {
    return "[" + number_text(v.x) + ", " + number_text(v.y) + ", " + number_text(v.z) + "]";
}
std::string label(const Fixture& f) { return std::to_string(f.number) + " " + in_quotes(f.name); }

bool within(const glm::vec3& v, float limit) {
    return std::abs(v.x) <= limit && std::abs(v.y) <= limit && std::abs(v.z) <= limit;
}

int footprint_of(const Rig& rig, const Fixture& f) {
    const DmxMode* mode = rig.types[f.type].find_mode(f.mode);
    return mode ? mode->footprint : 0;
}

// The selection in rig order, each once.
std::vector<std::size_t> ordered(std::span<const std::size_t> selection) {
    std::vector<std::size_t> s(selection.begin(), selection.end());
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    return s;
}

RigEdit unchanged(const Rig& rig) {
    RigEdit edit{rig.fixtures, FixtureMapping(rig.fixtures.size())};
    for (std::size_t i = 0; i < edit.previous.size(); ++i) edit.previous[i] = i;
    return edit;
}

// The edit if the rig it makes is valid, else the conflict.
Result<RigEdit> checked(const Rig& rig, RigEdit edit) {
    Rig after{rig.types, edit.fixtures};
    if (auto valid = validate_rig(after); !valid) return std::unexpected(valid.error());
    return edit;
}

// The highest n of the fixtures named "<prefix> <n>", 0 if none.
int highest_numbered_name(const Rig& rig, const std::string& prefix) {
    int highest = 0;
    for (const Fixture& f : rig.fixtures) {
        if (f.name.size() <= prefix.size() + 1 || f.name.compare(0, prefix.size(), prefix) != 0 ||
            f.name[prefix.size()] != ' ')
            continue;
        const char* first = f.name.data() + prefix.size() + 1;
        const char* last = f.name.data() + f.name.size();
        int n = 0;
        if (const auto [end, ec] = std::from_chars(first, last, n); ec == std::errc{} && end == last && n > 0)
            highest = std::max(highest, n);
    }
    return highest;
}

// Fixture k of n along from..to, at (k + 0.5) / n.
glm::vec3 along(const glm::vec3& from, const glm::vec3& to, std::size_t k, std::size_t n) {
    return from + (to - from) * (float(k) + 0.5f) / float(n);
}

}  // namespace

Result<void> validate_rig(const Rig& rig) {
    if (auto lights = check_light_count(light_count(rig)); !lights) return lights;
    if (auto patch = validate_patch(rig); !patch) return patch;
    std::unordered_map<std::string, int> by_name;  // name -> the number of the first fixture that has it
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        const Fixture& f = rig.fixtures[i];
        const std::string me = "fixture " + label(f) + ": ";
        if (f.number < 1 || f.number > kMaxFixtureNumber)
            return fail(me + "number " + std::to_string(f.number) + " is outside 1.." +
                        std::to_string(kMaxFixtureNumber));
        if (f.universe > kMaxUniverse)
            return fail(me + "universe " + std::to_string(f.universe) + " is above " + std::to_string(kMaxUniverse));
        if (f.name.empty()) return fail(me + "the name is empty");
        if (auto name = check_name("name", f.name); !name) return fail(me + name.error().message);
        if (const auto [first, added] = by_name.try_emplace(f.name, f.number); !added)
            return fail(me + "duplicate name, also used by fixture " + std::to_string(first->second));
        if (!within(f.position, kMaxCoordinate))
            return fail(me + "position " + vec_text(f.position) + " is outside -1000..1000 m");
        if (!within(f.mounting_deg, kMaxAngle))
            return fail(me + "mounting " + vec_text(f.mounting_deg) + " is outside -720..720 deg");
    }
    return {};
}

std::string short_name(const FixtureType& type) {
    const auto note = type.name.find(" (");
    return note == std::string::npos ? type.name : type.name.substr(0, note);
}

Result<RigEdit> plan_add(const Rig& rig, const AddFixtures& add) {
    assert(add.type < rig.types.size());
    if (add.count < 1 || add.count > kMaxAddCount)
        return fail("count " + std::to_string(add.count) + " is outside 1.." + std::to_string(kMaxAddCount));
    if (add.universe < 1 || add.universe > kMaxUniverse)
        return fail("universe " + std::to_string(add.universe) + " is outside 1.." + std::to_string(kMaxUniverse));
    const FixtureType& type = rig.types[add.type];
    const std::string mode = !add.mode.empty() ? add.mode : type.modes.empty() ? "" : type.modes.front().name;
    const DmxMode* dmx = type.find_mode(mode);
    // An unknown mode is refused by validate_rig with the modes there are; until then it takes a slot.
    const int footprint = std::max(dmx ? dmx->footprint : 0, 1);

    int next_number = 1;
    for (const Fixture& f : rig.fixtures) next_number = std::max(next_number, f.number + 1);
    if (add.first_number) next_number = *add.first_number;
    const std::string prefix = short_name(type);
    const int first_name = highest_numbered_name(rig, prefix) + 1;

    RigEdit edit = unchanged(rig);
    FreeSlots occupancy(rig);
    int universe = add.universe;
    int address = add.first_address.value_or(1);
    const auto n = std::size_t(add.count);
    const glm::vec3 half_row{0.5f * add.spacing_m * float(n), 0.0f, 0.0f};
    for (std::size_t k = 0; k < n; ++k) {
        if (!add.first_address) {
            std::optional<int> gap = occupancy.first_gap(universe, footprint);
            while (!gap && universe < kMaxUniverse) gap = occupancy.first_gap(++universe, footprint);
            if (!gap) return fail("no universe up to " + std::to_string(kMaxUniverse) + " has room");
            address = *gap;
        }
        Fixture f;
        f.number = next_number + int(k);
        f.name = prefix + " " + std::to_string(first_name + int(k));
        f.type = add.type;
        f.mode = mode;
        f.universe = universe;
        f.address = address;
        f.position = along(add.position - half_row, add.position + half_row, k, n);
        occupancy.take(universe, address, footprint);
        address += footprint;
        edit.fixtures.push_back(std::move(f));
        edit.previous.push_back(std::nullopt);
    }
    return checked(rig, std::move(edit));
}

Result<RigEdit> plan_patch(const Rig& rig, std::span<const std::size_t> selection, const PatchChange& change) {
    const std::vector<std::size_t> chosen = ordered(selection);
    assert(!chosen.empty() && chosen.back() < rig.fixtures.size());
    if (change.type) assert(*change.type < rig.types.size());
    RigEdit edit = unchanged(rig);
    std::optional<int> address = change.address;
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        const std::size_t i = chosen[k];
        Fixture& f = edit.fixtures[i];
        if (change.type && *change.type != f.type) {
            f.type = *change.type;
            const auto& modes = rig.types[f.type].modes;
            f.mode = modes.empty() ? "" : modes.front().name;
            edit.previous[i] = std::nullopt;
        }
        if (change.mode) f.mode = *change.mode;
        if (change.universe) f.universe = *change.universe;
        if (address) {
            f.address = *address;
            *address += std::max(footprint_of(rig, f), 1);
        }
        if (change.number) f.number = *change.number + int(k);
        if (change.name) f.name = chosen.size() == 1 ? *change.name : *change.name + " " + std::to_string(k + 1);
    }
    return checked(rig, std::move(edit));
}

Result<RigEdit> plan_swap_type(const Rig& rig, std::span<const std::size_t> selection, std::size_t type) {
    const std::vector<std::size_t> chosen = ordered(selection);
    assert(!chosen.empty() && chosen.back() < rig.fixtures.size() && type < rig.types.size());
    const FixtureType& to = rig.types[type];
    RigEdit edit = unchanged(rig);
    for (const std::size_t i : chosen) {
        Fixture& f = edit.fixtures[i];
        if (f.type == type) continue;
        const int slots = footprint_of(rig, f);
        const auto same =
            std::find_if(to.modes.begin(), to.modes.end(), [&](const DmxMode& m) { return m.footprint == slots; });
        if (same == to.modes.end()) {
            std::string modes;
            for (const DmxMode& m : to.modes)
                modes += (modes.empty() ? "" : ", ") + in_quotes(m.name) + " " + std::to_string(m.footprint);
            return fail("fixture " + label(f) + ": " + in_quotes(short_name(to)) + " has no mode of " +
                        std::to_string(slots) + (slots == 1 ? " slot" : " slots") + " (its modes: " + modes + ")");
        }
        const glm::vec3 mount = mount_point(rig.types[f.type], f.mounting_deg, f.position);
        f.type = type;
        f.mode = same->name;
        f.position = lens_position(to, f.mounting_deg, mount);
        edit.previous[i] = std::nullopt;
    }
    return checked(rig, std::move(edit));
}

RigEdit plan_delete(const Rig& rig, std::span<const std::size_t> selection) {
    const std::vector<std::size_t> chosen = ordered(selection);
    RigEdit edit;
    for (std::size_t i = 0; i < rig.fixtures.size(); ++i) {
        if (std::binary_search(chosen.begin(), chosen.end(), i)) continue;
        edit.fixtures.push_back(rig.fixtures[i]);
        edit.previous.push_back(i);
    }
    return edit;
}

glm::vec3 mounting_deg(Mounting mounting) {
    switch (mounting) {
        case Mounting::hung: return {0.0f, 0.0f, 0.0f};
        case Mounting::standing: return {180.0f, 0.0f, 0.0f};
        case Mounting::on_its_side: return {90.0f, 0.0f, 0.0f};
    }
    return {};
}

glm::vec3 lens_in_base(const FixtureType& type) {
    if (type.model) return type.model->pivot_in_base();
    // The base is towards the fixture's local +Z, the beam leaves along -Z.
    return {0.0f, 0.0f, -0.5f * type.body_size.z};
}

glm::vec3 lens_position(const FixtureType& type, const glm::vec3& mounting, const glm::vec3& mount) {
    return mount + euler_rotation(mounting) * lens_in_base(type);
}

glm::vec3 mount_point(const FixtureType& type, const glm::vec3& mounting, const glm::vec3& lens) {
    return lens - euler_rotation(mounting) * lens_in_base(type);
}

Result<RigEdit> plan_hang(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& from,
                          const glm::vec3& to) {
    const std::vector<std::size_t> chosen = ordered(selection);
    RigEdit edit = unchanged(rig);
    for (std::size_t k = 0; k < chosen.size(); ++k) {
        Fixture& f = edit.fixtures[chosen[k]];
        f.position = lens_position(rig.types[f.type], f.mounting_deg, along(from, to, k, chosen.size()));
    }
    return checked(rig, std::move(edit));
}

Result<RigEdit> plan_place(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& point,
                           float spacing_m) {
    const glm::vec3 half_row{0.5f * spacing_m * float(ordered(selection).size()), 0.0f, 0.0f};
    return plan_hang(rig, selection, point - half_row, point + half_row);
}

Result<RigEdit> plan_move(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& delta) {
    RigEdit edit = unchanged(rig);
    for (const std::size_t i : ordered(selection)) edit.fixtures[i].position += delta;
    return checked(rig, std::move(edit));
}

Result<RigEdit> plan_mount(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& mounting) {
    RigEdit edit = unchanged(rig);
    for (const std::size_t i : ordered(selection)) edit.fixtures[i].mounting_deg = mounting;
    return checked(rig, std::move(edit));
}

FixtureMapping fixtures_after(std::span<const std::optional<std::size_t>> previous) {
    FixtureMapping after;
    for (std::size_t i = 0; i < previous.size(); ++i) {
        if (!previous[i]) continue;
        if (*previous[i] >= after.size()) after.resize(*previous[i] + 1);
        after[*previous[i]] = i;
    }
    return after;
}

FixtureMapping apply_rig_edit(Show& show, RigEdit edit) {
    assert(edit.fixtures.size() == edit.previous.size());
    std::vector<FixtureState> looks;
    looks.reserve(edit.fixtures.size());
    for (std::size_t i = 0; i < edit.fixtures.size(); ++i) {
        const Fixture& f = edit.fixtures[i];
        if (const auto was = edit.previous[i]) {
            looks.push_back(show.fixture_states[*was]);
        } else {
            const FixtureType& type = show.rig.types[f.type];
            looks.push_back(home_state(type, *type.find_mode(f.mode)));
        }
    }
    show.rig.fixtures = std::move(edit.fixtures);
    show.fixture_states = std::move(looks);
    // Groups and presets hold fixture indices: they follow, as the cue list does (ShowSession).
    remap_groups(show.groups, edit.previous);
    remap_presets(show.presets, edit.previous);
    return std::move(edit.previous);
}

FixtureMapping match_fixtures(const Rig& before, const Rig& after) {
    std::map<int, std::size_t> numbered;  // number -> index in `before`
    for (std::size_t j = 0; j < before.fixtures.size(); ++j) numbered.emplace(before.fixtures[j].number, j);
    FixtureMapping previous(after.fixtures.size());
    for (std::size_t i = 0; i < after.fixtures.size(); ++i) {
        const Fixture& f = after.fixtures[i];
        const auto it = numbered.find(f.number);
        if (it != numbered.end() && before.types[before.fixtures[it->second].type] == after.types[f.type])
            previous[i] = it->second;
    }
    return previous;
}

}  // namespace previs
