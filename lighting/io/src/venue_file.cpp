#include "previs/io/venue_file.hpp"

#include <map>

#include "camera_fields.hpp"
#include "inside_folder.hpp"
#include "json_reader.hpp"
#include "previs/io/mesh_file.hpp"
#include "previs/io/mvr_file.hpp"

namespace previs::io {

namespace {

Result<Material> read_material(const JsonNode& node, const std::string& name) {
    PREVIS_CHECK(node.expect_object({"albedo", "roughness"}));
    Material m{.name = name};
    PREVIS_TRY(albedo, node.vec3("albedo", m.albedo, kLevels));
    PREVIS_TRY(roughness, node.number("roughness", m.roughness, kLevels));
    m.albedo = albedo;
    m.roughness = roughness;
    return m;
}

// A venue's mesh files by path: each is read once, however many objects stand it in the venue (the
// demo's two performers are one file).
using LoadedMeshes = std::map<std::filesystem::path, std::size_t>;

// The object's own mesh, as its index in venue.meshes: a primitive generated here, or a mesh file
// inside the venue file's folder (one `loaded` already, or read now).
Result<std::size_t> read_shape(const JsonNode& node, const std::string& type, const std::filesystem::path& dir,
                               Venue& venue, LoadedMeshes& loaded) {
    const auto add = [&](Mesh mesh) {
        venue.meshes.push_back(std::move(mesh));
        return venue.meshes.size() - 1;
    };
    if (type == "box") {
        PREVIS_TRY(size, node.vec3("size", glm::vec3(1), kSizes));
        return add(make_box(size));
    }
    if (type == "plane") {
        glm::vec2 size{1.0f};
        if (node.has("size")) {
            PREVIS_TRY(s, node.child("size").as_vec2(kSizes));
            size = s;
        }
        return add(make_plane(size));
    }
    if (type == "cylinder") {
        PREVIS_TRY(radius, node.number("radius", 0.5f, kSizes));
        PREVIS_TRY(height, node.number("height", 1.0f, kSizes));
        return add(make_cylinder(radius, height));
    }
    if (type == "sphere") {
        PREVIS_TRY(radius, node.number("radius", 0.5f, kSizes));
        return add(make_sphere(radius));
    }
    if (type == "mesh") {
        PREVIS_TRY(file, node.string("file"));
        // A venue's meshes, and the files they name, are in its folder (or below).
        const auto path = resolve_inside(dir, file, "the venue file's folder");
        if (!path) return std::unexpected(node.child("file").error(path.error()));
        if (const auto found = loaded.find(*path); found != loaded.end()) return found->second;
        auto mesh = load_mesh(*path, dir);
        if (!mesh) return std::unexpected(node.child("file").error(mesh.error().message));
        return loaded[*path] = add(std::move(*mesh));
    }
    return std::unexpected(
        node.child("type").error("unknown object type " + in_quotes(type) + " (box, plane, cylinder, sphere or mesh)"));
}

Result<void> read_object(const JsonNode& node, const std::filesystem::path& dir, Venue& venue, LoadedMeshes& loaded) {
    PREVIS_CHECK(node.expect_object(
        {"name", "type", "size", "radius", "height", "file", "position", "rotation", "scale", "material"}));
    PREVIS_TRY(name, node.string("name", kMaxNameBytes));
    PREVIS_TRY(type, node.string("type"));
    PREVIS_TRY(mesh, read_shape(node, type, dir, venue, loaded));
    Transform t;
    PREVIS_TRY(position, node.vec3("position", t.position, kCoordinates));
    PREVIS_TRY(rotation, node.vec3("rotation", t.rotation_deg, kAngles));
    t.position = position;
    t.rotation_deg = rotation;
    if (node.has("scale")) {
        const JsonNode scale = node.child("scale");
        if (scale.value().is_number()) {
            PREVIS_TRY(s, scale.as_number(kScales));
            t.scale = glm::vec3(s);
        } else {
            PREVIS_TRY(s, scale.as_vec3(kScales));
            t.scale = s;
        }
    }
    std::size_t material = 0;
    if (node.has("material")) {
        PREVIS_TRY(material_name, node.string("material"));
        auto it = std::find_if(venue.materials.begin(), venue.materials.end(),
                               [&](const Material& m) { return m.name == material_name; });
        if (it == venue.materials.end())
            return std::unexpected(node.child("material").error("unknown material " + in_quotes(material_name)));
        material = std::size_t(it - venue.materials.begin());
    }
    venue.objects.push_back({.name = name, .mesh = mesh, .material = material, .model = t.matrix()});
    return {};
}

}  // namespace

Result<Venue> load_venue(const std::filesystem::path& file) {
    if (is_mvr_file(file)) return load_mvr_venue(file);
    PREVIS_TRY(json, parse_json_file(file));
    const JsonNode root(json, file.string(), "");
    PREVIS_CHECK(root.expect_object({"materials", "objects", "cameras"}));
    Venue venue;
    venue.materials.push_back(Material{.name = "default"});
    if (root.has("materials")) {
        const JsonNode materials = root.child("materials");
        if (!materials.value().is_object())
            return std::unexpected(materials.error("expected an object of named materials"));
        for (const auto& [name, _] : materials.value().items()) {
            PREVIS_TRY(material, read_material(materials.child(name.c_str()), name));
            venue.materials.push_back(material);
        }
    }
    if (root.has("objects")) {
        const JsonNode objects = root.child("objects");
        PREVIS_CHECK(objects.expect_array());
        LoadedMeshes loaded;
        for (std::size_t i = 0; i < objects.value().size(); ++i) {
            PREVIS_CHECK(read_object(objects.element(i), file.parent_path(), venue, loaded));
        }
    }
    if (root.has("cameras")) {
        PREVIS_TRY(cameras, read_cameras(root.child("cameras")));
        venue.cameras = std::move(cameras);
    }
    if (venue.cameras.empty()) return std::unexpected(root.error("the venue has no cameras"));
    if (venue.objects.empty()) return std::unexpected(root.error("the venue has no objects"));
    return venue;
}

}  // namespace previs::io
