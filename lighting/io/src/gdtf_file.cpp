// GDTF fixture types: the archive, the fixture type's names, its wheels (gobo images from
// wheels/, colours from CIE xyY, prisms from their facets), its geometry tree (the pan and tilt
// axes, the beam, the models as the type's body) and, through gdtf_modes.cpp, its DMX modes.
#include "previs/io/gdtf_file.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>

#include "gdtf_reader.hpp"
#include "input.hpp"
#include "previs/core/atmosphere.hpp"
#include "previs/core/photometry.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/mesh_file.hpp"
#include "zip_archive.hpp"

namespace previs::io {

namespace {

using gdtf::Losses;
using gdtf::ReadContext;
using gdtf::WheelRole;

constexpr std::uintmax_t kMaxDescriptionBytes = kMaxXmlBytes;
constexpr std::uintmax_t kMaxResourceBytes = std::uintmax_t(64) << 20;
constexpr std::size_t kMaxWheelSlots = 256;
constexpr std::size_t kMaxGoboImages = 256;
constexpr std::size_t kMaxCells = 1024;

std::string name_of(const pugi::xml_node& n) { return n.attribute("Name").as_string(); }

// ---------------------------------------------------------------------------------------------
// Wheels

// The wheel image a slot's MediaFileName names: wheels/NAME.png as the spec says, or as stored
// when the name differs (a folder in front, an extension, another case: SOURCES.md).
std::optional<std::string> wheel_image_entry(const ZipArchive& zip, const std::string& media) {
    const std::string base =
        media.substr(media.find_last_of('/') == std::string::npos ? 0 : media.find_last_of('/') + 1);
    for (const std::string& candidate : {"wheels/" + media + ".png", "wheels/" + media, "wheels/" + base + ".png",
                                         "wheels/" + base, "wheels/" + media + ".svg", "wheels/" + base + ".svg"})
        if (auto found = zip.find(candidate)) return found;
    return std::nullopt;
}

// GDTF allows wheel images of 1024 x 1024; previs's own gobos are 512 across, which a beam
// resolves: larger images are box-filtered down by a whole factor, a quarter of the memory.
constexpr int kMaxGoboSide = 512;

Image at_most(Image image, int side) {
    const int factor = (std::max(image.width, image.height) + side - 1) / side;
    if (factor <= 1) return image;
    Image out(image.width / factor, image.height / factor, image.channels);
    const float weight = 1.0f / float(factor * factor);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int ch = 0; ch < out.channels; ++ch) {
                float sum = 0.0f;
                for (int dy = 0; dy < factor; ++dy)
                    for (int dx = 0; dx < factor; ++dx) sum += image.at(x * factor + dx, y * factor + dy, ch);
                out.at(x, y, ch) = sum * weight;
            }
    return out;
}

// A prism's facets in a row when their offsets (each facet's translation) lie on one line.
bool facets_in_a_row(const std::vector<glm::vec2>& offsets) {
    if (offsets.size() < 2) return false;
    glm::vec2 direction(0.0f);
    for (const glm::vec2& o : offsets)
        if (glm::length(o - offsets[0]) > glm::length(direction)) direction = o - offsets[0];
    if (glm::length(direction) < 1e-6f) return false;
    direction = glm::normalize(direction);
    const glm::vec2 normal(-direction.y, direction.x);
    return std::all_of(offsets.begin(), offsets.end(),
                       [&](const glm::vec2& o) { return std::abs(glm::dot(o - offsets[0], normal)) < 1e-3f; });
}

Result<void> read_wheels(ReadContext& c, const ZipArchive& zip, const pugi::xml_node& wheels) {
    std::optional<Wheel> gobo[2];
    std::vector<Gobo> images;
    for (pugi::xml_node w : wheels.children("Wheel")) {
        const std::string name = name_of(w);
        auto role = c.wheels.find(name);
        if (role == c.wheels.end()) {
            // A wheel no channel selects is set by hand (a fixed profile's gobo holder): what it
            // holds says what it is, where the type has no such wheel yet.
            const bool images = w.find_child([](const pugi::xml_node& n) { return n.attribute("MediaFileName"); });
            const bool facets = w.find_child([](const pugi::xml_node& n) { return n.child("Facet"); });
            const bool taken = std::any_of(c.wheels.begin(), c.wheels.end(), [&](const auto& r) {
                return r.second == (images ? WheelRole::gobo1 : facets ? WheelRole::prism : WheelRole::color);
            });
            if (taken) {
                c.losses.add("wheels no modelled channel selects", name);
                continue;
            }
            role = c.wheels.emplace(name, images   ? WheelRole::gobo1
                                          : facets ? WheelRole::prism
                                                   : WheelRole::color)
                       .first;
        }
        Wheel wheel;
        wheel.name = name.empty() ? "Wheel" : name;
        int gdtf_slots = 0;
        for (pugi::xml_node s : w.children("Slot")) {
            if (++gdtf_slots > int(kMaxWheelSlots)) return c.xml.fail(w, "more than 256 slots");
            WheelSlot slot;
            slot.name = name_of(s).empty() ? "Slot " + std::to_string(gdtf_slots) : name_of(s);
            switch (role->second) {
                case WheelRole::color: {
                    const std::string text = s.attribute("Color").as_string("0.3127,0.3290,100");
                    if (auto rgb = gdtf::parse_cie_color(text)) {
                        slot.color = *rgb;
                    } else {
                        c.losses.add("colour slots without a valid CIE colour (shown white)",
                                     slot.name + " \"" + excerpt(text, 30) + "\"");
                    }
                    break;
                }
                case WheelRole::gobo1:
                case WheelRole::gobo2: {
                    const std::string media = s.attribute("MediaFileName").as_string();
                    if (media.empty()) break;  // the open hole
                    const auto entry = wheel_image_entry(zip, media);
                    if (!entry) {
                        c.losses.add("gobo images missing from the archive (shown open)", media);
                        break;
                    }
                    const std::string gobo_name = zip.label() + "/" + *entry;
                    if (std::none_of(images.begin(), images.end(),
                                     [&](const Gobo& g) { return g.name == gobo_name; })) {
                        if (images.size() >= kMaxGoboImages) return c.xml.fail(s, "more than 256 gobo images");
                        PREVIS_TRY(bytes, zip.read(*entry, kMaxResourceBytes));
                        PREVIS_TRY(image, read_gobo_image(bytes, *entry, gobo_name));
                        images.push_back({gobo_name, at_most(std::move(image), kMaxGoboSide)});
                    }
                    slot.gobo = gobo_name;
                    break;
                }
                case WheelRole::prism: {
                    std::vector<glm::vec2> offsets;
                    for (pugi::xml_node facet : s.children("Facet")) {
                        const auto rotation = gdtf::parse_rotation(facet.attribute("Rotation").as_string());
                        offsets.push_back(rotation ? glm::vec2((*rotation)[2]) : glm::vec2(0.0f));
                    }
                    slot.facets = offsets.size() >= 2 ? int(std::min<std::size_t>(offsets.size(), 64)) : 0;
                    slot.linear_prism = facets_in_a_row(offsets);
                    break;
                }
            }
            const bool open =
                slot.gobo.empty() && slot.facets == 0 && glm::all(glm::greaterThan(slot.color, glm::vec3(0.98f)));
            if (gdtf_slots == 1 && open) {
                slot.color = glm::vec3(1.0f);
                wheel.slots.push_back(std::move(slot));  // previs's open slot 0
                c.numbering[name] = {0, 1};
                continue;
            }
            if (gdtf_slots == 1) {
                wheel.slots.push_back(WheelSlot{"Open", "", glm::vec3(1.0f), 0, false});
                c.numbering[name] = {0, 0};
            }
            wheel.slots.push_back(std::move(slot));
        }
        if (gdtf_slots == 0) {
            c.losses.add("wheels without slots", name);
            continue;
        }
        c.numbering[name].gdtf_slots = gdtf_slots;
        switch (role->second) {
            case WheelRole::color:
                if (!c.type.color_wheel) c.type.color_wheel = std::move(wheel);
                break;
            case WheelRole::prism:
                if (!c.type.prism_wheel) c.type.prism_wheel = std::move(wheel);
                break;
            case WheelRole::gobo1:
                if (!gobo[0]) gobo[0] = std::move(wheel);
                break;
            case WheelRole::gobo2:
                if (!gobo[1]) gobo[1] = std::move(wheel);
                break;
        }
    }
    // Gobo2's wheel is the second: a type with only a Gobo2 wheel keeps an empty first one.
    if (gobo[0] || gobo[1])
        c.type.gobo_wheels.push_back(gobo[0] ? *gobo[0]
                                             : Wheel{"Gobo 1", {WheelSlot{"Open", "", glm::vec3(1.0f), 0, false}}});
    if (gobo[1]) c.type.gobo_wheels.push_back(*gobo[1]);
    if (!images.empty()) c.type.gobo_images.images = std::make_shared<const std::vector<Gobo>>(std::move(images));
    return {};
}

// ---------------------------------------------------------------------------------------------
// Geometry

bool is_geometry(const pugi::xml_node& n) {
    static constexpr std::string_view kKinds[] = {"Geometry",
                                                  "Axis",
                                                  "FilterBeam",
                                                  "FilterColor",
                                                  "FilterGobo",
                                                  "FilterShaper",
                                                  "Beam",
                                                  "MediaServerLayer",
                                                  "MediaServerCamera",
                                                  "MediaServerMaster",
                                                  "Display",
                                                  "GeometryReference",
                                                  "Laser",
                                                  "WiringObject",
                                                  "Inventory",
                                                  "Structure",
                                                  "Support",
                                                  "Magnet"};
    return std::find(std::begin(kKinds), std::end(kKinds), std::string_view(n.name())) != std::end(kKinds);
}

// Every geometry with its transform in the fixture's frame, parents before children. A
// GeometryReference is followed into the geometry it names, placed by the reference: its
// instances are entries of their own (the same node, another transform).
struct Placed {
    pugi::xml_node node;
    glm::mat4 world;
    int parent = -1;
    int reference = -1;  // the GeometryReference entry this one is an instance through
};

// How deep references may nest: a pixel inside a panel inside a fixture is two.
constexpr int kMaxReferenceDepth = 4;

Result<std::vector<Placed>> place_geometries(const ReadContext& c, const pugi::xml_node& geometries) {
    std::vector<Placed> out;
    const auto top_level = [&](const std::string& name) -> pugi::xml_node {
        for (pugi::xml_node g : geometries.children())
            if (is_geometry(g) && name_of(g) == name) return g;
        return {};
    };
    const auto local_of = [&](const pugi::xml_node& g) -> Result<glm::mat4> {
        const char* text = g.attribute("Position").as_string(nullptr);
        if (!text) return glm::mat4(1.0f);
        const auto m = gdtf::parse_matrix(text);
        if (!m || std::abs((*m)[3][0]) > 100 || std::abs((*m)[3][1]) > 100 || std::abs((*m)[3][2]) > 100)
            return c.xml.fail(g, "Position: expected a 4 x 4 matrix of finite numbers within 100 m, got \"" +
                                     excerpt(text, 60) + "\"");
        return *m;
    };
    std::function<Result<void>(const pugi::xml_node&, const glm::mat4&, int, int, int)> walk =
        [&](const pugi::xml_node& parent, const glm::mat4& frame, int parent_index, int reference,
            int depth) -> Result<void> {
        for (pugi::xml_node g : parent.children()) {
            if (!is_geometry(g)) continue;
            if (out.size() >= 4096) return c.xml.fail(g, "more than 4096 geometries");
            PREVIS_TRY(local, local_of(g));
            out.push_back({g, frame * local, parent_index, reference});
            const int index = int(out.size() - 1);
            if (std::string_view(g.name()) == "GeometryReference") {
                const std::string target = g.attribute("Geometry").as_string();
                const pugi::xml_node referenced = top_level(target);
                if (!referenced)
                    return c.xml.fail(g, "Geometry: no top-level geometry \"" + excerpt(target, 40) + "\"");
                if (depth >= kMaxReferenceDepth) return c.xml.fail(g, "GeometryReference nested more than 4 deep");
                // The instance stands where the reference puts it: the referenced geometry's own
                // Position places the template, not its instances.
                out.push_back({referenced, frame * local, index, index});
                PREVIS_CHECK(walk(referenced, frame * local, int(out.size() - 1), index, depth + 1));
                continue;
            }
            PREVIS_CHECK(walk(g, frame * local, index, reference, depth));
        }
        return {};
    };
    // The fixture is the top-level geometries no reference names; those others name are templates.
    std::vector<std::string> templates;
    for (const pugi::xpath_node& r : geometries.select_nodes(".//GeometryReference"))
        templates.push_back(r.node().attribute("Geometry").as_string());
    for (pugi::xml_node g : geometries.children()) {
        if (!is_geometry(g) || std::find(templates.begin(), templates.end(), name_of(g)) != templates.end()) continue;
        if (out.size() >= 4096) return c.xml.fail(g, "more than 4096 geometries");
        PREVIS_TRY(local, local_of(g));
        out.push_back({g, local, -1, -1});
        PREVIS_CHECK(walk(g, local, int(out.size() - 1), -1, 0));
    }
    return out;
}

int find_geometry(const std::vector<Placed>& placed, const std::string& name) {
    for (std::size_t i = 0; i < placed.size(); ++i)
        if (name_of(placed[i].node) == name) return int(i);
    return -1;
}

bool descends_from(const std::vector<Placed>& placed, int node, int ancestor) {
    for (int i = node; i >= 0; i = placed[std::size_t(i)].parent)
        if (i == ancestor) return true;
    return false;
}

// The geometry a mode's channel of `attribute` drives (its Geometry), in the first mode that has one.
std::string geometry_of(const pugi::xml_node& fixture_type, std::string_view attribute) {
    for (pugi::xml_node mode : fixture_type.child("DMXModes").children("DMXMode"))
        for (pugi::xml_node channel : mode.child("DMXChannels").children("DMXChannel"))
            if (channel.child("LogicalChannel").attribute("Attribute").as_string() == attribute)
                return channel.attribute("Geometry").as_string();
    return "";
}

struct ModelSize {
    glm::vec3 size{0.0f};  // Length (x), Width (y), Height (z), metres
    std::string file;
};

std::optional<ModelSize> model_of(const ReadContext& c, const pugi::xml_node& fixture_type, const pugi::xml_node& g) {
    const std::string name = g.attribute("Model").as_string();
    if (name.empty()) return std::nullopt;
    for (pugi::xml_node m : fixture_type.child("Models").children("Model"))
        if (name_of(m) == name) {
            ModelSize out;
            const auto dimension = [&](const char* key) {
                auto v = c.xml.number(m, key, 0.0f, Range::closed(0, 100));
                return v ? *v : 0.0f;
            };
            out.size = {dimension("Length"), dimension("Width"), dimension("Height")};
            out.file = m.attribute("File").as_string();
            return out;
        }
    return std::nullopt;
}

// A model's mesh from models/gltf or models/3ds, fitted to the model's dimensions (as the spec
// has it: the file gives the shape, Length x Width x Height its size).
Result<std::optional<Mesh>> model_mesh(const ReadContext& c, const ZipArchive& zip, const ModelSize& model) {
    if (model.file.empty()) return std::optional<Mesh>();
    for (const auto& [folder, extension] : {std::pair{"models/gltf/", "glb"}, std::pair{"models/3ds/", "3ds"}}) {
        const auto entry = zip.find(folder + model.file + "." + extension);
        if (!entry) continue;
        PREVIS_TRY(bytes, zip.read(*entry, kMaxResourceBytes));
        auto mesh = load_mesh_bytes(bytes, extension, zip.label() + "/" + *entry);
        if (!mesh) {
            c.losses.add("models that cannot be read (the simple body drawn)", *entry + ": " + mesh.error().message);
            return std::optional<Mesh>();
        }
        // 3DS is Z up, but assimp's reader turns it to Y up, as glTF is: both turned back by +90
        // degrees about X, (x, y, z) -> (x, -z, y), before the mesh is fitted to its model's size.
        for (Vertex& v : mesh->vertices) {
            v.position = glm::vec3(v.position.x, -v.position.z, v.position.y);
            v.normal = glm::vec3(v.normal.x, -v.normal.z, v.normal.y);
        }
        const Aabb box = mesh->bounds();
        const glm::vec3 extent = box.max - box.min;
        glm::vec3 scale(1.0f);
        for (int k = 0; k < 3; ++k)
            if (extent[k] > 1e-9f && model.size[k] > 0.0f) scale[k] = model.size[k] / extent[k];
        for (Vertex& v : mesh->vertices) {
            v.position *= scale;
            v.normal = glm::normalize(v.normal / scale);
        }
        return std::optional<Mesh>(std::move(*mesh));
    }
    c.losses.add("model files missing from the archive (the simple body drawn)", model.file);
    return std::optional<Mesh>();
}

void append(Mesh& to, const Mesh& from, const glm::mat4& transform) {
    const auto base = std::uint32_t(to.vertices.size());
    const glm::mat3 normals = glm::transpose(glm::inverse(glm::mat3(transform)));
    for (const Vertex& v : from.vertices)
        to.vertices.push_back({glm::vec3(transform * glm::vec4(v.position, 1.0f)), glm::normalize(normals * v.normal)});
    for (std::uint32_t i : from.indices) to.indices.push_back(base + i);
}

// A field angle in (0, 180); a beam angle may be 0 (the light fades over the whole field).
float angle_attribute(const ReadContext& c, const pugi::xml_node& beam, const char* key, float fallback) {
    const bool field = std::string_view(key) == "FieldAngle";
    auto v = c.xml.number(beam, key, fallback, Range{0.0f, 180.0f, field, true});
    if (!v) {
        c.losses.add("beam angles out of range (taken as 25 degrees)",
                     std::string(key) + " " + beam.attribute(key).as_string());
        return 25.0f;
    }
    return *v;
}

// The geometries from `i` up to the top, as instanced (a GeometryReference's name included).
std::vector<std::string> path_of(const std::vector<Placed>& placed, int i) {
    std::vector<std::string> path;
    for (; i >= 0; i = placed[std::size_t(i)].parent) path.push_back(name_of(placed[std::size_t(i)].node));
    return path;
}

// A matrix's rotation with any scale taken out: cells are turned, not stretched.
glm::mat3 rotation_of(const glm::mat4& m) {
    glm::mat3 r(m);
    for (int k = 0; k < 3; ++k)
        if (glm::length(r[k]) > 1e-9f) r[k] = glm::normalize(r[k]);
    return r;
}

bool is_identity(const glm::mat3& r) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (std::abs(r[i][j] - (i == j ? 1.0f : 0.0f)) > 1e-4f) return false;
    return true;
}

// Every Beam instance a cell, at its place and direction in the head's frame (the fixture's where
// it has no head), its part of the flux its own LuminousFlux; a type of one beam along the head's
// -Z keeps none (its lens is the model's).
Result<void> read_cells(ReadContext& c, const std::vector<Placed>& placed, const std::vector<int>& beams, int head) {
    if (beams.empty()) return {};
    const glm::mat4 head_world = head >= 0 ? placed[std::size_t(head)].world : glm::mat4(1.0f);
    const auto in_head = [&](int b) { return glm::inverse(head_world) * placed[std::size_t(b)].world; };
    if (beams.size() == 1 && is_identity(rotation_of(in_head(beams[0])))) return {};
    const pugi::xml_node first = placed[std::size_t(beams[0])].node;
    float total = 0.0f;
    std::vector<float> fluxes;
    for (const int b : beams) {
        const Placed& p = placed[std::size_t(b)];
        PREVIS_TRY(flux, c.xml.number(p.node, "LuminousFlux", 10000.0f, Range::closed(0, 1e7f)));
        fluxes.push_back(flux);
        total += flux;
        for (const char* angle : {"BeamAngle", "FieldAngle"})
            if (std::string_view(p.node.attribute(angle).as_string("25")) != first.attribute(angle).as_string("25"))
                c.losses.add("beams of other angles than the first (drawn at the first's)",
                             name_of(p.node) + " " + angle + " " + p.node.attribute(angle).as_string("25"));
        const glm::mat4 m = in_head(b);
        FixtureCell cell;
        // A referenced pixel is known by its reference's name ("Pixel 3"), a plain beam by its own.
        cell.name = p.reference >= 0 ? name_of(placed[std::size_t(p.reference)].node) : name_of(p.node);
        cell.position = glm::vec3(m[3]);
        cell.orientation = rotation_of(m);
        c.type.cells.push_back(std::move(cell));

        gdtf::CellGeometry where;
        where.path = path_of(placed, b);
        if (p.reference >= 0) {
            const pugi::xml_node reference = placed[std::size_t(p.reference)].node;
            where.referenced = reference.attribute("Geometry").as_string();
            // The names between the beam and the reference: the referenced geometry's own.
            for (int i = b; i >= 0 && i != p.reference; i = placed[std::size_t(i)].parent)
                where.referenced_names.push_back(name_of(placed[std::size_t(i)].node));
            for (pugi::xml_node br : reference.children("Break"))
                where.breaks[br.attribute("DMXBreak").as_int(1)] = br.attribute("DMXOffset").as_int(1);
        }
        c.cells.push_back(std::move(where));
    }
    if (c.type.cells.size() > kMaxCells) return c.xml.fail(first, "more than 1024 beams");
    for (std::size_t k = 0; k < c.type.cells.size(); ++k)
        c.type.cells[k].flux_share = total > 0.0f ? fluxes[k] / total : 1.0f / float(fluxes.size());
    c.type.luminous_flux_lm = total;
    return {};
}

}  // namespace

Result<void> gdtf::read_beam_photometry(ReadContext& c, const pugi::xml_node& beam) {
    const float field = angle_attribute(c, beam, "FieldAngle", 25.0f);
    // BeamAngle 0: the light fades over the whole field, a wash's profile; absent: a sharp lens's.
    float beam_angle = angle_attribute(c, beam, "BeamAngle", field / kDefaultFieldToBeam);
    if (!(beam_angle > 0.0f)) beam_angle = field / kWashFieldToBeam;
    const BeamAngles angles = held_angles({std::min(beam_angle, field), field});
    c.type.zoom_min_deg = c.type.zoom_max_deg = angles.beam_deg;
    c.type.field_to_beam_narrow = c.type.field_to_beam_wide = angles.field_deg / angles.beam_deg;
    auto flux = c.xml.number(beam, "LuminousFlux", 10000.0f, Range::closed(0, 1e7f));
    if (!flux) return std::unexpected(flux.error());
    c.type.luminous_flux_lm = *flux;
    if (const char* kelvin = beam.attribute("ColorTemperature").as_string(nullptr))
        c.losses.add("the lamp's colour temperature (white light drawn)", std::string(kelvin) + " K");
    return {};
}

namespace {

Result<void> read_geometry(ReadContext& c, const ZipArchive& zip, const pugi::xml_node& fixture_type) {
    PREVIS_TRY(placed, place_geometries(c, fixture_type.child("Geometries")));
    int yoke = find_geometry(placed, geometry_of(fixture_type, "Pan"));
    int head = find_geometry(placed, geometry_of(fixture_type, "Tilt"));
    // A fixture focused by hand has axes no channel turns: the first axis, and the one in it.
    for (std::size_t i = 0; i < placed.size() && yoke < 0; ++i)
        if (std::string_view(placed[i].node.name()) == "Axis") yoke = int(i);
    for (std::size_t i = 0; i < placed.size() && head < 0 && yoke >= 0; ++i)
        if (std::string_view(placed[i].node.name()) == "Axis" && int(i) != yoke && descends_from(placed, int(i), yoke))
            head = int(i);
    int beam = -1;
    for (std::size_t i = 0; i < placed.size() && beam < 0; ++i)
        if (std::string_view(placed[i].node.name()) == "Beam" && (head < 0 || descends_from(placed, int(i), head)))
            beam = int(i);
    std::vector<int> beams;
    for (std::size_t i = 0; i < placed.size(); ++i)
        if (std::string_view(placed[i].node.name()) == "Beam") beams.push_back(int(i));

    if (beam >= 0) {
        PREVIS_CHECK(read_beam_photometry(c, placed[std::size_t(beam)].node));
    } else {
        c.type.luminous_flux_lm = 0.0f;
        c.losses.add("no beam geometry (the fixture throws no light)", name_of(fixture_type));
    }
    PREVIS_CHECK(read_cells(c, placed, beams, head));

    // The body: base, yoke and head sizes from their models; meshes where the archive has them.
    const auto size_of = [&](int i) -> std::optional<ModelSize> {
        return i >= 0 ? model_of(c, fixture_type, placed[std::size_t(i)].node) : std::nullopt;
    };
    const int base = placed.empty() ? -1 : 0;
    const auto base_size = size_of(base), yoke_size = size_of(yoke), head_size = size_of(head);
    if (base_size && head >= 0) {
        glm::vec3 footprint = base_size->size;
        for (const auto& s : {yoke_size, head_size})
            if (s) footprint = glm::max(footprint, s->size);
        const float hang = -placed[std::size_t(head)].world[3][2] + (head_size ? 0.5f * head_size->size.z : 0.1f);
        c.type.body_size = glm::clamp(glm::vec3(footprint.x, footprint.y, hang), glm::vec3(0.05f), glm::vec3(10.0f));
    }

    if (yoke < 0 || head < 0 || !descends_from(placed, head, yoke)) return {};
    FixtureModel model;
    model.yoke_in_base = placed[std::size_t(yoke)].world;
    const glm::mat4 head_world = placed[std::size_t(head)].world;
    model.head_in_yoke = glm::inverse(model.yoke_in_base) * head_world;
    if (beam >= 0) {
        model.beam_in_head = glm::inverse(head_world) * placed[std::size_t(beam)].world;
        auto radius = c.xml.number(placed[std::size_t(beam)].node, "BeamRadius", 0.05f, Range::closed(0.001f, 2.0f));
        if (radius) model.lens_radius = *radius;
    }
    bool any_mesh = false;
    for (std::size_t i = 0; i < placed.size(); ++i) {
        // A reference's own Model replaces its template's (the spec's GeometryReference Model).
        const int reference = placed[i].reference;
        const bool replaced = reference >= 0 && placed[i].parent == reference &&
                              model_of(c, fixture_type, placed[std::size_t(reference)].node);
        const auto size = model_of(c, fixture_type, placed[i].node);
        if (!size || replaced || std::string_view(placed[i].node.name()) == "Beam") continue;
        PREVIS_TRY(mesh, model_mesh(c, zip, *size));
        if (!mesh) continue;
        any_mesh = true;
        // Into the frame of the part that carries it: the head, the yoke, else the base.
        if (descends_from(placed, int(i), head)) append(model.head, *mesh, glm::inverse(head_world) * placed[i].world);
        else if (descends_from(placed, int(i), yoke))
            append(model.yoke, *mesh, glm::inverse(model.yoke_in_base) * placed[i].world);
        else append(model.base, *mesh, placed[i].world);
    }
    if (any_mesh) c.type.model.model = std::make_shared<const FixtureModel>(std::move(model));
    return {};
}

// Whether the type is a stub as Capture writes into its MVRs: one geometry (its Base) with no beam
// and nothing under it, and channels that are all dimmers by name (Dimmer, Dimmer1..N), whatever
// the fixture is. Its fixtures open dark: the designer is told to swap in the real file.
bool is_stub(const pugi::xml_node& fixture_type) {
    std::size_t geometries = 0;
    for (const pugi::xml_node g : fixture_type.child("Geometries").children())
        if (is_geometry(g))
            geometries += 1 + std::size_t(std::count_if(g.children().begin(), g.children().end(),
                                                        [](const pugi::xml_node& n) { return is_geometry(n); }));
    if (geometries != 1) return false;
    const auto dimmer_by_name = [](std::string_view a) {
        if (a.substr(0, 6) != "Dimmer") return false;
        return std::all_of(a.begin() + 6, a.end(),
                           [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); });
    };
    bool any = false;
    for (const pugi::xml_node mode : fixture_type.child("DMXModes").children("DMXMode"))
        for (const pugi::xml_node channel : mode.child("DMXChannels").children("DMXChannel"))
            for (const pugi::xml_node logical : channel.children("LogicalChannel")) {
                if (!dimmer_by_name(logical.attribute("Attribute").as_string())) return false;
                any = true;
            }
    return any;
}

// An archive through which `file` runs ("scene.mvr/Robe.gdtf"), and the entry's name in it.
std::optional<std::pair<std::filesystem::path, std::string>> inside_archive(const std::filesystem::path& file) {
    std::error_code ec;
    for (std::filesystem::path p = file.parent_path(); !p.empty() && p != p.parent_path(); p = p.parent_path()) {
        std::string extension = p.extension().string();
        std::transform(extension.begin(), extension.end(), extension.begin(),
                       [](unsigned char ch) { return std::tolower(ch); });
        if (extension == ".mvr" && std::filesystem::is_regular_file(p, ec))
            return std::pair{p, file.lexically_relative(p).generic_string()};
    }
    return std::nullopt;
}

}  // namespace

Result<FixtureType> read_gdtf_type(std::string bytes, const std::string& label) {
    PREVIS_TRY(zip, ZipArchive::from_bytes(std::move(bytes), label, "GDTF file"));
    if (!zip.find("description.xml")) return fail(label + ": not a GDTF file: no description.xml in the archive");
    PREVIS_TRY(text, zip.read("description.xml", kMaxDescriptionBytes));
    PREVIS_TRY(xml, parse_xml(text, label + ": description.xml"));
    const pugi::xml_node root = xml.root();
    if (std::string_view(root.name()) != "GDTF") return xml.fail(root, "expected the element <GDTF>");
    const pugi::xml_node fixture_type = root.child("FixtureType");
    if (!fixture_type) return xml.fail(root, "no <FixtureType>");

    FixtureType type;
    Losses losses;
    ReadContext c{xml, type, losses, gdtf::wheel_roles(fixture_type), {}, {}, {}};
    type.manufacturer = fixture_type.attribute("Manufacturer").as_string();
    type.name = fixture_type.attribute("LongName").as_string();
    if (type.name.empty()) type.name = name_of(fixture_type);
    if (type.manufacturer.empty() || type.name.empty())
        return xml.fail(fixture_type, "a fixture type needs a Manufacturer and a Name");
    // GDTF's physical values are the output: the dimmer's curve is in its channel functions.
    type.dimmer_curve = DimmerCurve::linear;
    type.pan_range_deg = type.tilt_range_deg = 0.0f;
    PREVIS_CHECK(read_wheels(c, zip, fixture_type.child("Wheels")));
    PREVIS_CHECK(read_geometry(c, zip, fixture_type));
    PREVIS_CHECK(gdtf::read_modes(c, fixture_type));
    for (const DmxMode& m : type.modes)
        for (const DmxChannel& ch : m.channels) {
            if (ch.attribute == Attribute::ColorSub_C || ch.attribute == Attribute::ColorSub_M ||
                ch.attribute == Attribute::ColorSub_Y)
                type.cmy = true;
            if (ch.attribute == Attribute::ColorAdd_R || ch.attribute == Attribute::ColorAdd_G ||
                ch.attribute == Attribute::ColorAdd_B || ch.attribute == Attribute::ColorAdd_W)
                type.rgb = true;
        }
    // GDTF says nothing of how much haze a hazer makes: previs's estimate for the class.
    if (std::any_of(type.modes.begin(), type.modes.end(), [](const DmxMode& m) {
            return std::any_of(m.channels.begin(), m.channels.end(),
                               [](const DmxChannel& ch) { return ch.attribute == Attribute::Haze1; });
        })) {
        type.haze_percent = kTypicalHazerPercent;
        losses.add("a hazer's haze at full output (taken as 40 %)", type.name);
    }
    if (auto names = check_names(type); !names) return xml.fail(fixture_type, names.error().message);
    type.import_losses = losses.lines();
    // First, so that the one line a type the commands print (import_loss_report) says it.
    if (is_stub(fixture_type))
        type.import_losses.insert(type.import_losses.begin(),
                                  "a stub GDTF without beam or attributes: replace it with the manufacturer's file");
    return type;
}

Result<FixtureType> load_gdtf_type(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        if (const auto archive = inside_archive(file)) {
            PREVIS_TRY(mvr, ZipArchive::open(archive->first, "MVR file"));
            if (!mvr.find(archive->second))
                return fail(path_text(file) + ": no such GDTF file in " + path_text(archive->first));
            PREVIS_TRY(bytes, mvr.read(archive->second, kMaxZipFileBytes));
            return read_gdtf_type(std::move(bytes), path_text(file));
        }
    PREVIS_TRY(bytes, read_input_file(file, "GDTF file", kMaxZipFileBytes, "no such GDTF file"));
    return read_gdtf_type(std::move(bytes), path_text(file));
}

}  // namespace previs::io
