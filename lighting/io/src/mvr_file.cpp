#include "previs/io/mvr_file.hpp"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <set>

#include "framing_cameras.hpp"
#include "input.hpp"
#include "mvr_scene.hpp"
#include "previs/core/aim.hpp"
#include "previs/core/fixture_spot.hpp"
#include "previs/core/free_slots.hpp"
#include "previs/core/light_count.hpp"
#include "previs/core/rig_edit.hpp"
#include "previs/core/transform.hpp"
#include "previs/io/gdtf_file.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/mesh_file.hpp"

namespace previs::io {

namespace {

struct OpenedMvr {
    ZipArchive archive;
    MvrScene scene;
    std::string xml_label;  // "FILE: GeneralSceneDescription.xml"
};

Result<OpenedMvr> open_mvr(const std::filesystem::path& file) {
    PREVIS_TRY(archive, ZipArchive::open(file, "MVR file"));
    const auto entry = archive.find(kMvrSceneEntry);
    if (!entry) return fail(path_text(file) + ": not an MVR file: no " + kMvrSceneEntry + " in the archive");
    PREVIS_TRY(text, archive.read(*entry, kMaxXmlBytes));
    PREVIS_TRY(xml, parse_xml(text, path_text(file) + ": " + kMvrSceneEntry));
    PREVIS_TRY(scene, read_mvr_scene(xml, archive));
    return OpenedMvr{std::move(archive), std::move(scene), xml.label};
}

// A geometry file's mesh, as load_mesh_bytes gives it, to the MVR's millimetres and Z up. A 3DS is
// in millimetres and Z up (the spec), but assimp's 3DS reader turns it to Y up; glTF is in metres
// and Y up (glTF 2.0). Both are turned back by +90 degrees about X.
glm::dmat4 file_to_millimetres(const std::string& format) {
    const glm::dmat4 z_up = glm::rotate(glm::dmat4(1.0), glm::radians(90.0), glm::dvec3(1, 0, 0));
    if (format == "3ds") return z_up;
    return glm::scale(glm::dmat4(1.0), glm::dvec3(1000.0)) * z_up;
}

std::string mesh_format(const std::string& entry) {
    const std::string extension = ascii_lower(std::filesystem::path(entry).extension().string());
    return extension.empty() ? "3ds" : extension.substr(1);
}

glm::vec3 metres(const glm::dvec3& mm) { return glm::vec3(mm / 1000.0); }

// The scene's objects into `venue` (material 0, the default), each geometry file read once.
Result<void> add_objects(const OpenedMvr& mvr, Venue& venue) {
    std::map<std::string, std::size_t> mesh_of;
    const std::string& archive = mvr.archive.label();
    for (const MvrObject& object : mvr.scene.objects) {
        for (const MvrGeometry& geometry : object.geometries) {
            const std::string format = mesh_format(geometry.file);
            auto found = mesh_of.find(geometry.file);
            if (found == mesh_of.end()) {
                if (format != "3ds" && format != "glb" && format != "gltf")
                    return fail(mvr.xml_label + ": " + geometry.where + ": fileName: \"" + excerpt(geometry.file, 80) +
                                "\" is neither 3DS nor glTF");
                PREVIS_TRY(bytes, mvr.archive.read(geometry.file, kMaxMeshEntryBytes));
                PREVIS_TRY(mesh, load_mesh_bytes(bytes, format, archive + ": " + geometry.file));
                venue.meshes.push_back(std::move(mesh));
                found = mesh_of.emplace(geometry.file, venue.meshes.size() - 1).first;
            }
            const glm::dmat4 model =
                glm::scale(glm::dmat4(1.0), glm::dvec3(1e-3)) * geometry.world_mm * file_to_millimetres(format);
            venue.objects.push_back({.name = object.name.empty() ? geometry.file : object.name,
                                     .mesh = found->second,
                                     .material = 0,
                                     .model = glm::mat4(model)});
        }
    }
    return {};
}

// Where the rig is: its fixtures and their focus points, metres.
Aabb rig_bounds(const MvrScene& scene) {
    Aabb b;
    for (const MvrFixture& f : scene.fixtures) b.extend(metres(f.mount_mm));
    for (const glm::dvec3& p : scene.focus_points_mm) b.extend(metres(p));
    return b;
}

Result<Venue> venue_of(const OpenedMvr& mvr) {
    Venue venue;
    venue.materials.push_back(Material{.name = "default"});
    PREVIS_CHECK(add_objects(mvr, venue));
    const Aabb rig = rig_bounds(mvr.scene);
    if (venue.objects.empty()) {
        // Something to see the light on: a floor at z = 0 under the rig and 5 m around it.
        const Aabb under = rig.empty() ? Aabb{glm::vec3(-5, -5, 0), glm::vec3(5, 5, 0)} : rig;
        const glm::vec2 size = glm::vec2(under.max - under.min) + glm::vec2(10.0f);
        venue.meshes.push_back(make_plane(size));
        glm::mat4 model(1.0f);
        model[3] = glm::vec4(under.center().x, under.center().y, 0.0f, 1.0f);
        venue.objects.push_back({.name = "floor", .mesh = 0, .material = 0, .model = model});
    }
    venue.cameras = framing_cameras(venue, rig);
    return venue;
}

// The show's name for a new type: the GDTF's stem, with " 2", " 3"... where the show uses it.
std::string type_ref_name(const Show& show, const std::string& entry) {
    const std::string stem = std::filesystem::path(entry).stem().string();
    const auto taken = [&](const std::string& name) {
        return std::any_of(show.type_refs.begin(), show.type_refs.end(),
                           [&](const TypeRef& r) { return r.name == name; });
    };
    std::string name = stem;
    for (int n = 2; taken(name); ++n) name = stem + " " + std::to_string(n);
    return name;
}

// The type of GDTF `entry` in `show`: the show's own where a TypeRef names it, else read from
// the archive and appended with the gobo images its wheels show ("open" too).
Result<std::size_t> type_of(Show& show, const OpenedMvr& mvr, const std::string& entry, const std::string& ref_file,
                            const std::filesystem::path& gobo_dir) {
    for (std::size_t t = 0; t < show.type_refs.size(); ++t)
        if (show.type_refs[t].file == ref_file) return t;
    PREVIS_TRY(bytes, mvr.archive.read(entry, kMaxGdtfEntryBytes));
    PREVIS_TRY(type, read_gdtf_type(std::move(bytes), mvr.archive.label() + "/" + entry));
    const auto add_gobo = [&](const std::string& name) -> Result<void> {
        if (show.find_gobo(name)) return {};
        if (const Gobo* own = type.find_gobo_image(name)) {
            show.gobos.push_back(*own);
            return {};
        }
        PREVIS_TRY(image, load_gobo_image(gobo_dir / (name + ".png")));
        show.gobos.push_back({name, std::move(image)});
        return {};
    };
    PREVIS_CHECK(add_gobo("open"));
    for (const Wheel& wheel : type.gobo_wheels)
        for (const WheelSlot& slot : wheel.slots)
            if (!slot.gobo.empty()) PREVIS_CHECK(add_gobo(slot.gobo));
    show.type_refs.push_back({type_ref_name(show, entry), ref_file});
    show.rig.types.push_back(std::move(type));
    return show.rig.types.size() - 1;
}

std::string mode_list(const FixtureType& type) {
    std::string out;
    for (const DmxMode& m : type.modes) out += (out.empty() ? "" : ", ") + in_quotes(m.name);
    return out.empty() ? "none" : out;
}

int highest_number(const Rig& rig) {
    int highest = 0;
    for (const Fixture& f : rig.fixtures) highest = std::max(highest, f.number);
    return highest;
}

// The scene's fixtures added to `show` (a copy the caller keeps only if this succeeds).
Result<void> add_fixtures(Show& show, const OpenedMvr& mvr, const std::string& archive_ref,
                          const std::filesystem::path& gobo_dir, std::vector<std::string>& notes) {
    // Each fixture makes at least one light: too many are refused before a GDTF is read.
    if (auto lights = check_light_count(light_count(show.rig) + mvr.scene.fixtures.size()); !lights)
        return fail(mvr.xml_label + ": " + lights.error().message);
    const std::size_t first = show.rig.fixtures.size();
    std::set<int> numbers;
    for (const Fixture& f : show.rig.fixtures) numbers.insert(f.number);
    std::set<std::string> names;
    for (const Fixture& f : show.rig.fixtures) names.insert(f.name);
    std::map<std::string, int> name_count;
    for (const MvrFixture& m : mvr.scene.fixtures) ++name_count[m.name];

    std::vector<std::size_t> unpatched, unnumbered;
    std::vector<bool> named_alike;                    // by new fixture: its name says what it is, not which
    std::map<std::string, std::size_t> type_by_gdtf;  // each GDTF entry looked up once
    for (const MvrFixture& m : mvr.scene.fixtures) {
        auto known = type_by_gdtf.find(m.gdtf);
        if (known == type_by_gdtf.end()) {
            PREVIS_TRY(t, type_of(show, mvr, m.gdtf, archive_ref + "/" + m.gdtf, gobo_dir));
            known = type_by_gdtf.emplace(m.gdtf, t).first;
        }
        const std::size_t t = known->second;
        const FixtureType& type = show.rig.types[t];
        Fixture f;
        f.type = t;
        if (m.mode.empty() || !type.find_mode(m.mode))
            return fail(mvr.xml_label + ": " + m.where + "/GDTFMode: unknown DMX mode \"" + excerpt(m.mode, 80) +
                        "\" (" + mvr.archive.label() + "/" + m.gdtf + " has " + mode_list(type) + ")");
        f.mode = m.mode;
        f.mounting_deg = euler_deg(glm::mat3(m.rotation));
        f.position = lens_position(type, f.mounting_deg, metres(m.mount_mm));
        if (m.universe) {
            f.universe = *m.universe;
            f.address = m.address;
        } else {
            f.universe = 0;  // patched below, once every given address is taken
            unpatched.push_back(show.rig.fixtures.size());
        }
        if (m.number && numbers.insert(*m.number).second) {
            f.number = *m.number;
        } else {
            unnumbered.push_back(show.rig.fixtures.size());
        }
        f.name = m.name.empty() ? short_name(type) : m.name;
        named_alike.push_back(m.name.empty() || name_count[m.name] > 1);
        show.rig.fixtures.push_back(std::move(f));
    }
    // Now that the types are known: a fixture of several cells is that many lights.
    if (auto lights = check_light_count(light_count(show.rig)); !lights)
        return fail(mvr.xml_label + ": " + lights.error().message);
    // Numbers, names and addresses once every given one is known, so that none is taken twice.
    int next = highest_number(show.rig);
    for (const std::size_t i : unnumbered) show.rig.fixtures[i].number = ++next;
    for (std::size_t i = first; i < show.rig.fixtures.size(); ++i) {
        // MVR names often say what a fixture is ("Robin Viva"), not which: its number tells them apart.
        Fixture& f = show.rig.fixtures[i];
        const std::string base = f.name;
        if (named_alike[i - first] || names.count(f.name)) f.name = base + " " + std::to_string(f.number);
        for (int n = 2; names.count(f.name); ++n)
            f.name = base + " " + std::to_string(f.number) + "-" + std::to_string(n);
        names.insert(f.name);
    }
    // Each at the first free slots from universe 1 on, in file order: one pass over a map of the
    // free slots (linear in the fixtures, where a search of the whole rig for each was quadratic).
    FreeSlots free(show.rig);
    for (const std::size_t i : unpatched) {
        Fixture& f = show.rig.fixtures[i];
        // A mode of no slots (a GDTF's virtual channels only) still takes an address.
        const int footprint = std::max(show.rig.types[f.type].find_mode(f.mode)->footprint, 1);
        // No room up to kMaxUniverse: one past it, which validate_rig refuses.
        const auto [universe, address] = free.take_first_fit(footprint).value_or(std::pair{kMaxUniverse + 1, 1});
        f.universe = universe;
        f.address = address;
    }
    if (auto valid = validate_rig(show.rig); !valid) return fail(mvr.xml_label + ": " + valid.error().message);

    for (std::size_t i = first; i < show.rig.fixtures.size(); ++i) {
        const Fixture& f = show.rig.fixtures[i];
        const FixtureType& type = show.rig.types[f.type];
        FixtureState s = home_state(type, *type.find_mode(f.mode));
        if (const auto& focus = mvr.scene.fixtures[i - first].focus_mm)
            if (const auto aimed = aim_at(f, type, metres(*focus), PanTilt{s.pan_deg, s.tilt_deg})) {
                s.pan_deg = aimed->pan_deg;
                s.tilt_deg = aimed->tilt_deg;
            }
        s.dimmer = 0.0f;
        show.fixture_states.push_back(s);
    }

    notes = mvr.scene.losses;
    if (!unpatched.empty())
        notes.push_back(count_of(int(unpatched.size()), "fixture") +
                        " without a DMX address: patched at the first free addresses");
    if (!unnumbered.empty())
        notes.push_back(count_of(int(unnumbered.size()), "fixture") +
                        " without a FixtureID the rig could take: numbered after the highest");
    return {};
}

// How a show in `show_dir` names `file`: relative to it where it can be, else absolute.
std::string reference_to(const std::filesystem::path& file, const std::filesystem::path& show_dir) {
    std::error_code ec;
    const std::filesystem::path relative = std::filesystem::relative(file, show_dir, ec);
    if (!ec && !relative.empty()) return relative.generic_string();
    return std::filesystem::absolute(file, ec).generic_string();
}

}  // namespace

bool is_mvr_file(const std::filesystem::path& file) { return ascii_lower(file.extension().string()) == ".mvr"; }

std::filesystem::path file_on_disk(const std::filesystem::path& type_path) {
    std::filesystem::path archive;
    for (const auto& part : type_path) {
        archive /= part;
        if (is_mvr_file(part) && archive != type_path) return archive;
    }
    return type_path;
}

Result<Venue> load_mvr_venue(const std::filesystem::path& file) {
    PREVIS_TRY(mvr, open_mvr(file));
    return venue_of(mvr);
}

Result<Show> load_mvr_show(const std::filesystem::path& file, const std::filesystem::path& gobo_dir,
                           std::vector<std::string>* notes) {
    PREVIS_TRY(mvr, open_mvr(file));
    Show show;
    PREVIS_TRY(venue, venue_of(mvr));
    show.venue = std::move(venue);
    show.venue_file = file.filename().string();
    std::vector<std::string> lines;
    PREVIS_CHECK(add_fixtures(show, mvr, file.filename().generic_string(), gobo_dir, lines));
    if (notes) *notes = std::move(lines);
    return show;
}

Result<void> import_mvr(Show& show, const std::filesystem::path& file, const std::filesystem::path& show_dir,
                        const std::filesystem::path& gobo_dir, std::vector<std::string>* notes) {
    PREVIS_TRY(mvr, open_mvr(file));
    Show next = show;
    Venue added;
    PREVIS_CHECK(add_objects(mvr, added));
    const std::size_t mesh_base = next.venue.meshes.size();
    for (Mesh& mesh : added.meshes) next.venue.meshes.push_back(std::move(mesh));
    for (VenueObject object : added.objects) {
        object.mesh += mesh_base;
        next.venue.objects.push_back(std::move(object));
    }
    std::vector<std::string> lines;
    PREVIS_CHECK(add_fixtures(next, mvr, reference_to(file, show_dir), gobo_dir, lines));
    show = std::move(next);
    if (notes) *notes = std::move(lines);
    return {};
}

}  // namespace previs::io
