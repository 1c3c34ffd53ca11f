// An MVR's GeneralSceneDescription.xml as previs reads it (DIN SPEC 15801): the fixtures with
// their GDTF, mode, patch, place and focus, the focus points, and the objects whose geometry files
// make the venue (scene objects, trusses, supports, video screens and projectors, in layers and
// groups, their matrices composed). Positions stay in the file's millimetres; mvr_file.cpp turns
// this into a show. Every value is bounded and checked, messages name the element.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "previs/core/result.hpp"
#include "xml_reader.hpp"
#include "zip_archive.hpp"

namespace previs::io {

inline constexpr char kMvrSceneEntry[] = "GeneralSceneDescription.xml";
// Millimetres from the origin any MVR coordinate may lie: the kilometre a show file allows.
inline constexpr double kMaxMvrMillimetres = 1e6;
// How deep Symbols may instance Symdefs that instance Symbols (a loop would never end).
inline constexpr int kMaxSymbolDepth = 16;
// A GDTF inside an MVR (real fixtures' are a few MB), and a geometry file (scanned venues' more).
inline constexpr std::uintmax_t kMaxGdtfEntryBytes = std::uintmax_t(64) << 20;
inline constexpr std::uintmax_t kMaxMeshEntryBytes = std::uintmax_t(256) << 20;

// `s` with ASCII letters in lower case: archive names are compared so (the spec forbids two that
// differ only in case).
std::string ascii_lower(std::string s);
// "1 fixture", "72 fixtures": the notes' counts.
std::string count_of(int n, const std::string& noun);

// One geometry file placed in the world: its matrix maps the file's own millimetres (see
// mvr_file.cpp for glTF's metres) to the world's millimetres.
struct MvrGeometry {
    std::string file;  // the entry as stored in the archive
    glm::dmat4 world_mm{1.0};
    std::string where;  // the Geometry3D element's path, for messages
};

struct MvrObject {
    std::string name{};
    std::vector<MvrGeometry> geometries{};
};

struct MvrFixture {
    std::string name{};
    std::string gdtf{};  // the GDTF's entry in the archive, as stored
    std::string mode{};
    std::optional<int> number{};    // FixtureID (or FixtureIDNumeric) where it is an integer in range
    std::optional<int> universe{};  // unset: not patched (no address, or address 0)
    int address = 1;
    glm::dmat3 rotation{1.0};              // of the GDTF's base, orthonormal
    glm::dvec3 mount_mm{0.0};              // where the GDTF's origin is
    std::optional<glm::dvec3> focus_mm{};  // its focus point's place
    std::string where{};                   // the Fixture element's path, for messages
};

struct MvrScene {
    std::vector<MvrFixture> fixtures;
    std::vector<MvrObject> objects;
    std::vector<glm::dvec3> focus_points_mm;
    // What previs does not take from the file, one line per kind (as FixtureType::import_losses).
    std::vector<std::string> losses;
};

// The scene of `xml` (parsed from `archive`'s GeneralSceneDescription.xml); geometry files and
// GDTF names are resolved against the archive's entries.
Result<MvrScene> read_mvr_scene(const XmlFile& xml, const ZipArchive& archive);

}  // namespace previs::io
