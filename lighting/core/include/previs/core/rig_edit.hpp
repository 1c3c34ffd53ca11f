// Building the rig: adding fixtures at the next free numbers and DMX addresses, repatching,
// renaming, deleting, hanging them on a truss or at a point, moving and turning them. Every edit
// is planned on a const rig first: the plan is the preview the UI shows (or the conflict, the
// one line the edit is refused with), and applying a plan cannot fail, so nothing is ever half
// applied. Adding a fixture type to a show is previs::io's (io::add_fixture_type).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/result.hpp"
#include "previs/core/rig.hpp"
#include "previs/core/show.hpp"

namespace previs {

// Where the fixtures after an edit were before it: previous[i] is the index fixture i had;
// nullopt for a fixture that is new (added, or given another type: its look, cue values and
// stage values were in the old type's ranges, so it keeps none of them).
using FixtureMapping = std::vector<std::optional<std::size_t>>;

// The inverse of `previous`: by the index a fixture had before the edit, the index it has after
// it (nullopt: gone; indices past the end are gone too).
FixtureMapping fixtures_after(std::span<const std::optional<std::size_t>> previous);

struct RigEdit {
    std::vector<Fixture> fixtures;  // the rig's fixtures after the edit
    FixtureMapping previous;        // one per fixture
};

// What a show file can hold (docs/show-format.md), so that a rig built in the window saves and
// loads again.
inline constexpr int kMaxFixtureNumber = 999999;
inline constexpr int kMaxUniverse = 63999;
inline constexpr float kMaxCoordinate = 1000.0f;  // metres, each axis
inline constexpr float kMaxAngle = 720.0f;        // degrees, each mounting angle
inline constexpr int kMaxAddCount = 1000;         // fixtures one add makes

// At most kMaxLights lights (light_count.hpp), validate_patch, then what a show file needs
// besides: numbers in 1..kMaxFixtureNumber, universes up to kMaxUniverse, non-empty names unique in
// the rig, positions and mountings within their limits. The first problem found, naming the
// fixture by number and name. O(n log n) in the rig's fixtures.
Result<void> validate_rig(const Rig& rig);

// A type's name without its note: "Profile 1200 (modelled on ...)" -> "Profile 1200".
std::string short_name(const FixtureType& type);

struct AddFixtures {
    std::size_t type = 0;  // index into rig.types
    std::string mode{};    // empty: the type's first mode
    int count = 1;
    std::optional<int> first_number{};  // then + 1 each; unset: after the highest in the rig
    int universe = 1;
    // Set: the first's address in `universe`, each next one right after the one before.
    // Unset: each takes the first gap that fits its footprint, from `universe` on, spilling
    // into the next universe when one is full.
    std::optional<int> first_address{};
    glm::vec3 position{0.0f};  // they stand in a row along X centred here...
    float spacing_m = 0.5f;    // ...this far apart
};

// The rig with `add.count` new fixtures at its end, named "<short name> <n>" (n counting on from
// the highest such name); the new ones are those whose `previous` is nullopt.
Result<RigEdit> plan_add(const Rig& rig, const AddFixtures& add);

// What a patch edit sets on each fixture of a selection; what is unset stays as it is.
struct PatchChange {
    std::optional<std::size_t> type{};  // another type: the fixture starts over (see FixtureMapping)
    std::optional<std::string> mode{};  // unset with a new type: that type's first mode
    std::optional<int> universe{};
    std::optional<int> address{};       // the first's; each next one right after the one before
    std::optional<int> number{};        // the first's; each next one + 1
    std::optional<std::string> name{};  // one fixture: this name; several: "NAME 1", "NAME 2", ...
};

// `selection`: indices into rig.fixtures, taken in rig order, at least one.
Result<RigEdit> plan_patch(const Rig& rig, std::span<const std::size_t> selection, const PatchChange& change);
RigEdit plan_delete(const Rig& rig, std::span<const std::size_t> selection);

// Each selected fixture given type `type` (an index into rig.types) in that type's first mode of
// the same footprint as its own, keeping its number, name, patch and mount point (the lens moves
// with the new body): a stub GDTF (Capture's: no beam, Dimmer1..N) swapped for the
// manufacturer's file. Refused, naming the fixture and the type's modes, where the type has no
// mode of that many slots. The swapped fixtures start over (FixtureMapping).
Result<RigEdit> plan_swap_type(const Rig& rig, std::span<const std::size_t> selection, std::size_t type);

// Mounting presets (Fixture::mounting_deg, Euler XYZ): hung from a truss (the beam down at
// pan = tilt = 0), standing on the floor (the beam up), on its side (the beam along +Y).
enum class Mounting { hung, standing, on_its_side };
glm::vec3 mounting_deg(Mounting mounting);

// Hanging puts a fixture's base against its mount point (a truss, the floor it stands on, or
// where an MVR places a GDTF's origin): the lens, where Fixture::position is, lies at
// lens_in_base from the mount point, in the base's frame: for a type with its own model its pivot
// (FixtureModel::pivot_in_base, the head's frame at pan = tilt = 0); else half the type's body
// height towards the beam at pan = tilt = 0 (as render's FixtureBodies draw the simple body).
glm::vec3 lens_in_base(const FixtureType& type);
glm::vec3 lens_position(const FixtureType& type, const glm::vec3& mounting_deg, const glm::vec3& mount_point);
// The inverse: the mount point of a fixture whose lens is at `lens` (an MVR export's matrix).
glm::vec3 mount_point(const FixtureType& type, const glm::vec3& mounting_deg, const glm::vec3& lens);

// On a truss from `from` to `to`: the k-th of n selected fixtures mounted at
// from + (to - from) * (k + 0.5) / n, an even spacing with half a gap at each end.
Result<RigEdit> plan_hang(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& from,
                          const glm::vec3& to);
// At a point: one fixture mounted there, several in a row along X centred on it, spacing_m apart.
Result<RigEdit> plan_place(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& point,
                           float spacing_m);
// Every selected fixture moved by `delta`, metres.
Result<RigEdit> plan_move(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& delta);
// Every selected fixture turned to `mounting_deg` about its lens.
Result<RigEdit> plan_mount(const Rig& rig, std::span<const std::size_t> selection, const glm::vec3& mounting_deg);

// Puts a planned edit into the show: the fixtures, and their looks (kept where a fixture is
// kept, the home state of its type and mode for a new one). Returns edit.previous.
FixtureMapping apply_rig_edit(Show& show, RigEdit edit);

// Cue lists and the programmer follow an edit through remap_cue_fixtures (cue_edit.hpp).

// previous[i] for rig `after`: the fixture of `before` with fixture i's number and an equal
// type; nullopt where there is none (e.g. after an undo, which restores a whole rig).
FixtureMapping match_fixtures(const Rig& before, const Rig& after);

}  // namespace previs
