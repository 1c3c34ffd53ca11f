#include "mvr_scene.hpp"

#include <charconv>
#include <cmath>
#include <string_view>

#include "input.hpp"
#include "previs/core/dmx.hpp"
#include "previs/core/rig_edit.hpp"

namespace previs::io {

namespace {

std::string_view trimmed(std::string_view s) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && blank(s.back())) s.remove_suffix(1);
    return s;
}

std::optional<double> parse_double(std::string_view s) {
    s = trimmed(s);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<long long> parse_integer(std::string_view s) {
    s = trimmed(s);
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return v;
}

// The spec names attributes "Name", "UUID", "FileName"; Vectorworks and others write them in
// lower camel case ("name", "uuid", "fileName"). Either is read.
std::string attribute(const pugi::xml_node& node, const char* spec_name, const char* written_name) {
    if (const pugi::xml_attribute a = node.attribute(written_name)) return a.value();
    return node.attribute(spec_name).value();
}

std::string child_text(const pugi::xml_node& node, const char* name) {
    return std::string(trimmed(node.child(name).child_value()));
}

bool within(const glm::dvec3& v, double bound) {
    return std::abs(v.x) <= bound && std::abs(v.y) <= bound && std::abs(v.z) <= bound;  // false for NaN
}

std::string point_text(const glm::dvec3& v) {
    return "(" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + ")";
}

// A Matrix element, "{u1,u2,u3}{v1,v2,v3}{w1,w2,w3}{o1,o2,o3}": u, v and w are the images of
// the local X, Y and Z axes, o the local origin in the parent's millimetres. Absent: identity.
Result<glm::dmat4> read_matrix(const XmlFile& xml, const pugi::xml_node& owner) {
    const pugi::xml_node node = owner.child("Matrix");
    if (!node) return glm::dmat4(1.0);
    const std::string_view text = trimmed(node.child_value());
    const auto malformed = [&] {
        return xml.fail(node, "expected {u1,u2,u3}{v1,v2,v3}{w1,w2,w3}{o1,o2,o3}, got \"" + excerpt(text, 80) + "\"");
    };
    glm::dmat4 m(1.0);
    std::string_view rest = text;
    for (int column = 0; column < 4; ++column) {
        rest = trimmed(rest);
        const std::size_t close = rest.find('}');
        if (rest.empty() || rest.front() != '{' || close == std::string_view::npos) return malformed();
        std::string_view group = rest.substr(1, close - 1);
        rest.remove_prefix(close + 1);
        for (int row = 0; row < 3; ++row) {
            const std::size_t comma = group.find(',');
            if ((row < 2) != (comma != std::string_view::npos)) return malformed();
            const auto value = parse_double(group.substr(0, comma));
            if (!value) return malformed();
            m[column][row] = *value;
            group = row < 2 ? group.substr(comma + 1) : std::string_view{};
        }
    }
    if (!trimmed(rest).empty()) return malformed();
    const double bound = kMaxMvrMillimetres;
    if (!within(glm::dvec3(m[3]), bound))
        return xml.fail(node, "offset " + point_text(glm::dvec3(m[3])) + " mm is more than " + format_number(bound) +
                                  " mm from the origin");
    for (int column = 0; column < 3; ++column)
        if (!within(glm::dvec3(m[column]), 1e3))
            return xml.fail(node, "axis " + point_text(glm::dvec3(m[column])) + " is scaled more than 1000 times");
    return m;
}

// The rotation of a fixture's matrix, which must be one (a scale is taken out): columns at right
// angles, right-handed.
Result<glm::dmat3> fixture_rotation(const XmlFile& xml, const pugi::xml_node& fixture, const glm::dmat4& world) {
    glm::dmat3 r(world);
    for (int c = 0; c < 3; ++c) {
        const double length = glm::length(r[c]);
        if (!(length > 1e-9)) return xml.fail(fixture, "Matrix: an axis of length 0");
        r[c] /= length;
    }
    const double skew =
        std::max({std::abs(glm::dot(r[0], r[1])), std::abs(glm::dot(r[0], r[2])), std::abs(glm::dot(r[1], r[2]))});
    if (skew > 1e-3 || glm::determinant(r) < 0.0)
        return xml.fail(fixture, "Matrix: not a rotation (axes " + point_text(r[0]) + ", " + point_text(r[1]) + ", " +
                                     point_text(r[2]) + ")");
    return r;
}

// An Address: an absolute DMX address (universe - 1) * 512 + slot, or "UNIVERSE.SLOT". 0 is how
// the field writes a fixture that is not patched.
Result<std::optional<std::pair<int, int>>> read_address(const XmlFile& xml, const pugi::xml_node& node) {
    const std::string text(trimmed(node.child_value()));
    const long long max_absolute = static_cast<long long>(kMaxUniverse) * kSlotsPerUniverse;
    if (const std::size_t dot = text.find('.'); dot != std::string::npos) {
        const auto universe = parse_integer(std::string_view(text).substr(0, dot));
        const auto slot = parse_integer(std::string_view(text).substr(dot + 1));
        if (!universe || !slot)
            return xml.fail(node,
                            "expected an absolute DMX address or UNIVERSE.SLOT, got \"" + excerpt(text, 40) + "\"");
        if (*universe < 1 || *universe > kMaxUniverse || *slot < 1 || *slot > kSlotsPerUniverse)
            return xml.fail(node, "address " + excerpt(text, 40) + " is out of range [1.1, " +
                                      std::to_string(kMaxUniverse) + ".512]");
        return std::optional(std::pair{int(*universe), int(*slot)});
    }
    const auto absolute = parse_integer(text);
    if (!absolute)
        return xml.fail(node, "expected an absolute DMX address or UNIVERSE.SLOT, got \"" + excerpt(text, 40) + "\"");
    if (*absolute < 0 || *absolute > max_absolute)
        return xml.fail(node, "address " + std::to_string(*absolute) + " is out of range [0, " +
                                  std::to_string(max_absolute) + "]");
    if (*absolute == 0) return std::optional<std::pair<int, int>>{};
    return std::optional(
        std::pair{int((*absolute - 1) / kSlotsPerUniverse) + 1, int((*absolute - 1) % kSlotsPerUniverse) + 1});
}

class SceneReader {
public:
    SceneReader(const XmlFile& xml, const ZipArchive& archive) : xml_(xml), archive_(archive) {}

    Result<MvrScene> read() {
        const pugi::xml_node root = xml_.root();
        if (std::string_view(root.name()) != "GeneralSceneDescription")
            return xml_.fail(root, "expected a GeneralSceneDescription element");
        const pugi::xml_node scene = root.child("Scene");
        if (!scene) return xml_.fail(root, "missing element Scene");
        for (pugi::xml_node symdef : scene.child("AUXData").children("Symdef"))
            symdefs_[attribute(symdef, "UUID", "uuid")] = symdef;
        const pugi::xml_node layers = scene.child("Layers");
        if (!layers) return xml_.fail(scene, "missing element Layers");
        for (pugi::xml_node layer : layers.children("Layer")) {
            PREVIS_TRY(matrix, read_matrix(xml_, layer));
            const pugi::xml_node list = layer.child("ChildList");
            if (list) PREVIS_CHECK(read_children(list, matrix, element_path(list)));
        }
        resolve_focus();
        note_losses();
        return std::move(scene_);
    }

private:
    // The elements of `list` (whose element_path is list_path), their paths built as they come:
    // a list may hold 100,000 fixtures, and counting each one's position again would be quadratic.
    Result<void> read_children(const pugi::xml_node& list, const glm::dmat4& parent, const std::string& list_path) {
        std::map<std::string_view, int> seen;  // by element name: how many so far
        for (pugi::xml_node child : list.children()) {
            if (child.type() != pugi::node_element) continue;
            const std::string_view kind = child.name();
            const std::string path = list_path + "/" + element_step(child, ++seen[kind]);
            PREVIS_TRY(own, read_matrix(xml_, child));
            const glm::dmat4 world = parent * own;
            if (kind == "Fixture") {
                PREVIS_CHECK(read_fixture(child, world, path));
            } else if (kind == "FocusPoint") {
                // A marker for the designer, not a part of the venue: its geometry is not drawn.
                const glm::dvec3 at(world[3]);
                PREVIS_CHECK(check_place(child, at));
                focus_[attribute(child, "UUID", "uuid")] = at;
                scene_.focus_points_mm.push_back(at);
            } else if (kind == "SceneObject" || kind == "Truss" || kind == "Support" || kind == "VideoScreen" ||
                       kind == "Projector") {
                PREVIS_CHECK(read_object(child, world, path));
            } else if (kind != "GroupObject") {
                ++unknown_[std::string(kind)];
                continue;
            }
            if (const pugi::xml_node children = child.child("ChildList"))
                PREVIS_CHECK(read_children(children, world, path + "/" + element_step(children)));
        }
        return {};
    }

    Result<void> check_place(const pugi::xml_node& node, const glm::dvec3& at) const {
        if (!within(at, kMaxMvrMillimetres))
            return xml_.fail(node, "Matrix: place " + point_text(at) + " mm is more than " +
                                       format_number(kMaxMvrMillimetres) + " mm from the origin");
        return {};
    }

    Result<void> read_object(const pugi::xml_node& node, const glm::dmat4& world, const std::string& path) {
        MvrObject object{.name = attribute(node, "Name", "name")};
        const pugi::xml_node geometries = node.child("Geometries");
        std::map<std::string_view, int> seen;
        for (pugi::xml_node g : geometries.children()) {
            if (g.type() != pugi::node_element) continue;
            const std::string where =
                path + "/" + element_step(geometries) + "/" + element_step(g, ++seen[std::string_view(g.name())]);
            PREVIS_CHECK(read_geometry(g, world, 0, object, where));
        }
        if (object.geometries.empty()) {
            if (!child_text(node, "GDTFSpec").empty()) ++gdtf_objects_;
            return {};
        }
        scene_.objects.push_back(std::move(object));
        return {};
    }

    // A Geometry3D (a file) or a Symbol (a Symdef's geometry, instanced) into `object`; `where` is
    // the node's element_path where the caller knows it.
    Result<void> read_geometry(const pugi::xml_node& node, const glm::dmat4& parent, int depth, MvrObject& object,
                               std::optional<std::string> where = std::nullopt) {
        const std::string_view kind = node.name();
        if (kind != "Geometry3D" && kind != "Symbol") return {};
        PREVIS_TRY(own, read_matrix(xml_, node));
        const glm::dmat4 world = parent * own;
        if (kind == "Geometry3D") {
            const std::string name = attribute(node, "FileName", "fileName");
            if (name.empty()) return xml_.fail(node, "missing attribute fileName");
            // Without an extension the file is a 3DS (the spec).
            auto stored = archive_.find(name);
            if (!stored && std::filesystem::path(name).extension().empty()) stored = archive_.find(name + ".3ds");
            if (!stored) return xml_.fail(node, "fileName: no file \"" + excerpt(name, 80) + "\" in the archive");
            object.geometries.push_back({*stored, world, where ? std::move(*where) : element_path(node)});
            return {};
        }
        if (depth >= kMaxSymbolDepth)
            return xml_.fail(node, "Symbols nested more than " + std::to_string(kMaxSymbolDepth) + " deep");
        const std::string id = attribute(node, "Symdef", "symdef");
        const auto symdef = symdefs_.find(id);
        if (symdef == symdefs_.end())
            return xml_.fail(node, "symdef: no Symdef \"" + excerpt(id, 40) + "\" in AUXData");
        // The spec lists a Symdef's geometry as its children; files put them in a ChildList.
        for (pugi::xml_node g : symdef->second.children()) PREVIS_CHECK(read_geometry(g, world, depth + 1, object));
        for (pugi::xml_node g : symdef->second.child("ChildList").children())
            PREVIS_CHECK(read_geometry(g, world, depth + 1, object));
        return {};
    }

    Result<void> read_fixture(const pugi::xml_node& node, const glm::dmat4& world, const std::string& where) {
        MvrFixture f{.name = attribute(node, "Name", "name"), .where = where};
        const std::string spec = child_text(node, "GDTFSpec");
        if (spec.empty()) {
            ++without_gdtf_;
            return {};
        }
        auto stored = archive_.find(spec);
        if (!stored) stored = archive_.find(spec + ".gdtf");
        if (!stored) return xml_.fail(node.child("GDTFSpec"), "no GDTF \"" + excerpt(spec, 80) + "\" in the archive");
        f.gdtf = *stored;
        f.mode = child_text(node, "GDTFMode");

        const auto id = parse_integer(child_text(node, "FixtureID"));
        const auto numeric = parse_integer(child_text(node, "FixtureIDNumeric"));
        for (const auto& n : {id, numeric})
            if (!f.number && n && *n >= 1 && *n <= kMaxFixtureNumber) f.number = int(*n);

        const pugi::xml_node addresses = node.child("Addresses");
        pugi::xml_node chosen;
        int count = 0;
        for (pugi::xml_node a : addresses.children("Address")) {
            ++count;
            if (!chosen || a.attribute("break").as_int(a.attribute("Break").as_int(0)) == 0) chosen = a;
        }
        if (count > 1) ++multi_break_;
        if (chosen) {
            PREVIS_TRY(patch, read_address(xml_, chosen));
            if (patch) {
                f.universe = patch->first;
                f.address = patch->second;
            }
        }

        PREVIS_TRY(rotation, fixture_rotation(xml_, node, world));
        f.rotation = rotation;
        f.mount_mm = glm::dvec3(world[3]);
        PREVIS_CHECK(check_place(node, f.mount_mm));
        if (const std::string focus = child_text(node, "Focus"); !focus.empty())
            pending_focus_.push_back({scene_.fixtures.size(), focus});
        scene_.fixtures.push_back(std::move(f));
        return {};
    }

    // Focus points may come after the fixtures that name them.
    void resolve_focus() {
        for (const auto& [index, id] : pending_focus_) {
            const auto found = focus_.find(id);
            if (found == focus_.end()) {
                ++unknown_focus_;
                continue;
            }
            scene_.fixtures[index].focus_mm = found->second;
        }
    }

    void note_losses() {
        auto& losses = scene_.losses;
        if (without_gdtf_ > 0) losses.push_back(count_of(without_gdtf_, "fixture") + " without a GDTFSpec left out");
        if (multi_break_ > 0)
            losses.push_back(count_of(multi_break_, "fixture") + " with several DMX breaks: only break 0 patched");
        if (unknown_focus_ > 0)
            losses.push_back(count_of(unknown_focus_, "fixture") +
                             " naming a Focus that is not in the file: not aimed");
        if (gdtf_objects_ > 0) losses.push_back(count_of(gdtf_objects_, "object") + " drawn only by a GDTF left out");
        for (const auto& [kind, n] : unknown_) losses.push_back(count_of(n, kind + " element") + " left out");
    }

    const XmlFile& xml_;
    const ZipArchive& archive_;
    MvrScene scene_;
    std::map<std::string, pugi::xml_node> symdefs_;
    std::map<std::string, glm::dvec3> focus_;
    std::vector<std::pair<std::size_t, std::string>> pending_focus_;
    std::map<std::string, int> unknown_;
    int without_gdtf_ = 0, multi_break_ = 0, unknown_focus_ = 0, gdtf_objects_ = 0;
};

}  // namespace

std::string ascii_lower(std::string s) {
    for (char& c : s) c = c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c;
    return s;
}

std::string count_of(int n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

Result<MvrScene> read_mvr_scene(const XmlFile& xml, const ZipArchive& archive) {
    return SceneReader(xml, archive).read();
}

}  // namespace previs::io
