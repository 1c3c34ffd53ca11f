// The show as the renderer and the UI see it: the venue's geometry, its cameras and the rig,
// every light a fixture of a fixture type, with their physical states. Files are read into
// this by previs::io; nothing here knows about files or GL.
#pragma once

#include <cstddef>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "previs/core/atmosphere.hpp"
#include "previs/core/bounds.hpp"
#include "previs/core/camera.hpp"
#include "previs/core/image.hpp"
#include "previs/core/fixture_state.hpp"
#include "previs/core/gobo.hpp"
#include "previs/core/group.hpp"
#include "previs/core/mesh.hpp"
#include "previs/core/preset.hpp"
#include "previs/core/rig.hpp"
#include "previs/core/spot.hpp"
#include "previs/core/transform.hpp"

namespace previs {

struct Material {
    std::string name;
    glm::vec3 albedo{0.7f};  // linear reflectance
    float roughness = 0.6f;  // 0 = mirror-like highlight, 1 = matte
};

// One placed piece of the venue: a mesh (primitive or file) with a transform and a material.
struct VenueObject {
    std::string name;
    std::size_t mesh = 0;      // index into Venue::meshes
    std::size_t material = 0;  // index into Venue::materials
    glm::mat4 model{1.0f};
};

struct Venue {
    std::vector<Material> materials;
    std::vector<Mesh> meshes;
    std::vector<VenueObject> objects;
    std::vector<Camera> cameras;

    Aabb bounds() const;
};

// How the show file names a fixture type: its key in rig.fixture_types and its file (a bare
// built-in name such as "profile_1200", or a path relative to the show file). Kept so that a
// saved show names its types as the designer did.
struct TypeRef {
    std::string name;
    std::string file;

    bool operator==(const TypeRef&) const = default;
};

// What Art-Net and sACN drive when the show is served (`previs serve`, the window): Art-Net
// port-addresses and sACN universes onto previs universes (docs/show-format.md, "dmx_input").
// The command line's --artnet and --sacn add to it.
inline constexpr int kMaxInputUniverse = 128;  // the universes a network input drives, as Modbus's --universes
struct ArtNetRoute {
    int net = 0, sub_net = 0, universe = 0;  // the port-address: 0..127, 0..15, 0..15
    int previs_universe = 1;
    bool operator==(const ArtNetRoute&) const = default;
};
struct DmxInput {
    std::vector<ArtNetRoute> artnet{};
    std::vector<int> sacn{};  // E1.31 universe U drives previs universe U
    bool operator==(const DmxInput&) const = default;
};

struct Show {
    std::string venue_file;  // as the show file names it, relative to the show file
    Venue venue;
    std::vector<Gobo> gobos;                   // at least "open" and every image the rig's wheels name
    Rig rig;                                   // every light of the show
    std::vector<FixtureState> fixture_states;  // one per rig.fixtures, in the same order
    std::vector<TypeRef> type_refs;            // one per rig.types, in the same order
    float exposure_ev100 = 6.0f;               // camera exposure, as on a light meter
    float house_lux = 8.0f;                    // dim house light so unlit parts stay visible
    Atmosphere atmosphere;                     // the haze in the air, before the hazers add theirs
    std::filesystem::path cues;                // the show's cue file (read with the rig); empty: none
    DmxInput dmx_input;                        // none: Art-Net and sACN only as the command line asks
    std::vector<Group> groups;                 // ascending number (group.hpp)
    std::vector<Preset> presets;               // by feature, then ascending number (preset.hpp)
    // The show file's own "cameras" ("save camera"): views the designer kept, named apart from the
    // venue's (saved_camera.hpp). The venue's stay in the venue file, which other shows share.
    std::vector<Camera> saved_cameras;

    // Every camera of the show, the venue's then the saved ones: what --camera, the stills, the
    // review page and the window's presets choose from. camera(i) is cameras()[i].
    std::vector<Camera> cameras() const;
    const Camera& camera(std::size_t index) const;
    std::size_t camera_count() const { return venue.cameras.size() + saved_cameras.size(); }
    // An index into cameras().
    std::optional<std::size_t> find_camera(const std::string& name) const;
    std::optional<std::size_t> find_gobo(const std::string& name) const;
};

// What the renderer draws at time_s: one spot per cell of every rig fixture, in rig order and
// each fixture's cells in its type's order (fixture_spot, its strobe averaged over exposure_s,
// e.g. a frame's 1/30 s; append_cell_spots), light_count(rig) in all.
std::vector<Spot> frame_spots(const Show& show, double time_s, double exposure_s);
// The same with the fixtures in `states` instead of show.fixture_states (e.g. on their way).
std::vector<Spot> frame_spots(const Show& show, std::span<const FixtureState> states, double time_s, double exposure_s);

}  // namespace previs
