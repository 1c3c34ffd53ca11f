#include "pool_fields.hpp"

#include <algorithm>
#include <map>

#include "attribute_values.hpp"
#include "json_writer.hpp"
#include "previs/core/rig_edit.hpp"  // kMaxFixtureNumber

namespace previs::io {

namespace {

// A whole fixture by its number, or a string of fixture numbers and cells ("301.2").
Result<std::vector<CellRef>> read_member(const JsonNode& node, const Rig& rig) {
    const nlohmann::json& v = node.value();
    if (v.is_number_integer()) {
        PREVIS_TRY(number, node.as_int(1, kMaxFixtureNumber));
        const auto found = std::ranges::find(rig.fixtures, number, &Fixture::number);
        if (found == rig.fixtures.end())
            return std::unexpected(node.error("no fixture " + std::to_string(number) + " in the rig"));
        return std::vector<CellRef>{CellRef{.fixture = std::size_t(found - rig.fixtures.begin())}};
    }
    if (!v.is_string())
        return std::unexpected(node.error("expected a fixture number or \"N.k\" for a cell, got " + describe(v)));
    PREVIS_TRY(text, node.as_string(kMaxNameBytes));
    auto cells = select_cells(rig, text);
    if (!cells) return std::unexpected(node.error(cells.error().message));
    return *cells;
}

Result<Group> read_group(const JsonNode& node, const Rig& rig) {
    PREVIS_CHECK(node.expect_object({"number", "name", "members"}));
    Group g;
    if (!node.has("number")) return std::unexpected(node.error("missing field \"number\""));
    PREVIS_TRY(number, node.child("number").as_int(1, kMaxGroupNumber));
    g.number = number;
    if (node.has("name")) {
        PREVIS_TRY(name, node.string("name", kMaxNameBytes));
        g.name = name;
    }
    if (node.has("members")) {
        const JsonNode members = node.child("members");
        PREVIS_CHECK(members.expect_array());
        for (std::size_t i = 0; i < members.value().size(); ++i) {
            PREVIS_TRY(named, read_member(members.element(i), rig));
            for (const CellRef& m : named) {
                if (std::ranges::find(g.members, m) != g.members.end())
                    return std::unexpected(
                        members.element(i).error(in_quotes(member_text(rig, m)) + " is in the group already"));
                g.members.push_back(m);
            }
        }
    }
    return g;
}

// A fixture's or a type's value: attributes of the preset's feature, or (position) a point.
Result<PresetValue> read_preset_value(const JsonNode& node, Feature feature, const std::string& owner,
                                      const FixtureType& type) {
    if (!node.value().is_object())
        return std::unexpected(node.error("expected an object, got " + describe(node.value())));
    PresetValue value;
    for (const auto& [key, _] : node.value().items()) {
        const JsonNode field = node.child(key.c_str());
        if (key == "point") {
            if (feature != Feature::position)
                return std::unexpected(field.error("only a position preset holds points"));
            PREVIS_TRY(point, field.as_vec3(kCoordinates));
            value.point = point;
            continue;
        }
        const auto param = parse_param(key);
        if (!param || feature_of(*param) != feature) {
            std::string list;
            for (std::size_t p = 0; p < kParamCount; ++p)
                if (feature_params(feature).test(p))
                    list += (list.empty() ? "" : ", ") + std::string(param_name(Param(p)));
            if (feature == Feature::position) list += ", point";
            return std::unexpected(
                field.error("not a " + std::string(feature_name(feature)) + " attribute; expected one of " + list));
        }
        PREVIS_CHECK(read_attribute(*param, field, owner, type, value.values));
        value.params |= param_bit(*param);
    }
    if (value.point && value.params.any())
        return std::unexpected(node.child("point").error("give a point or Pan and Tilt, not both"));
    return value;
}

Result<Preset> read_preset(const JsonNode& node, const Rig& rig, const std::vector<TypeRef>& type_names) {
    PREVIS_CHECK(node.expect_object({"feature", "number", "name", "fixtures", "types", "point"}));
    Preset p;
    for (const char* key : {"feature", "number"})
        if (!node.has(key)) return std::unexpected(node.error("missing field " + in_quotes(key)));
    PREVIS_TRY(feature_text, node.string("feature", kMaxNameBytes));
    const auto feature = parse_feature(feature_text);
    if (!feature)
        return std::unexpected(node.child("feature").error("unknown feature " + in_quotes(feature_text) +
                                                           " (intensity, position, color, beam or focus)"));
    p.feature = *feature;
    PREVIS_TRY(number, node.child("number").as_int(1, kMaxPresetNumber));
    p.number = number;
    if (node.has("name")) {
        PREVIS_TRY(name, node.string("name", kMaxNameBytes));
        p.name = name;
    }
    if (node.has("fixtures")) {
        const JsonNode fixtures = node.child("fixtures");
        if (!fixtures.value().is_object())
            return std::unexpected(
                fixtures.error("expected an object of fixture numbers, got " + describe(fixtures.value())));
        for (const auto& [key, _] : fixtures.value().items()) {
            const JsonNode entry = fixtures.child(key.c_str());
            const auto found =
                std::ranges::find_if(rig.fixtures, [&](const Fixture& f) { return std::to_string(f.number) == key; });
            if (found == rig.fixtures.end())
                return std::unexpected(entry.error(in_quotes(key) + " is not the number of a fixture in the rig"));
            PREVIS_TRY(value, read_preset_value(entry, p.feature, "fixture " + key, rig.types[found->type]));
            p.fixtures.push_back({std::size_t(found - rig.fixtures.begin()), value});
        }
        std::ranges::sort(p.fixtures, {}, &FixturePresetValue::fixture);
    }
    if (node.has("types")) {
        const JsonNode types = node.child("types");
        if (!types.value().is_object())
            return std::unexpected(
                types.error("expected an object of fixture type names, got " + describe(types.value())));
        for (const auto& [key, _] : types.value().items()) {
            const JsonNode entry = types.child(key.c_str());
            const auto found = std::ranges::find(type_names, key, &TypeRef::name);
            if (found == type_names.end())
                return std::unexpected(
                    entry.error("unknown fixture type " + in_quotes(key) + " (not in rig.fixture_types)"));
            const auto type = std::size_t(found - type_names.begin());
            PREVIS_TRY(value, read_preset_value(entry, p.feature, "fixture type " + in_quotes(key), rig.types[type]));
            p.types.push_back({type, value});
        }
        std::ranges::sort(p.types, {}, &TypePresetValue::type);
    }
    if (node.has("point")) {
        if (p.feature != Feature::position)
            return std::unexpected(node.child("point").error("only a position preset holds points"));
        PREVIS_TRY(point, node.child("point").as_vec3(kCoordinates));
        p.point = point;
    }
    return p;
}

Ordered preset_value_json(const PresetValue& v, const FixtureType& type) {
    Ordered out = Ordered::object();
    if (v.point) out["point"] = vec3_json(*v.point);
    for (std::size_t p = 0; p < kParamCount; ++p)
        if (v.params.test(p)) out[std::string(param_name(Param(p)))] = attribute_json(Param(p), v.values, type);
    return out;
}

}  // namespace

Result<std::vector<Group>> read_groups(const JsonNode& node, const Rig& rig) {
    PREVIS_CHECK(node.expect_array());
    std::vector<Group> groups;
    std::map<int, std::size_t> first;  // number -> the entry that gave it
    for (std::size_t i = 0; i < node.value().size(); ++i) {
        const JsonNode entry = node.element(i);
        PREVIS_TRY(group, read_group(entry, rig));
        if (const auto [at, added] = first.try_emplace(group.number, i); !added)
            return std::unexpected(entry.child("number").error("group " + std::to_string(group.number) +
                                                               " is given twice (as groups[" +
                                                               std::to_string(at->second) + "])"));
        groups.push_back(std::move(group));
    }
    std::ranges::sort(groups, {}, &Group::number);
    return groups;
}

Result<std::vector<Preset>> read_presets(const JsonNode& node, const Rig& rig, const std::vector<TypeRef>& type_names) {
    PREVIS_CHECK(node.expect_array());
    std::vector<Preset> presets;
    std::map<std::pair<Feature, int>, std::size_t> first;
    for (std::size_t i = 0; i < node.value().size(); ++i) {
        const JsonNode entry = node.element(i);
        PREVIS_TRY(preset, read_preset(entry, rig, type_names));
        if (const auto [at, added] = first.try_emplace({preset.feature, preset.number}, i); !added)
            return std::unexpected(entry.child("number").error(preset_text(preset.feature, preset.number) +
                                                               " is given twice (as presets[" +
                                                               std::to_string(at->second) + "])"));
        presets.push_back(std::move(preset));
    }
    std::ranges::sort(presets, [](const Preset& a, const Preset& b) {
        return a.feature != b.feature ? a.feature < b.feature : a.number < b.number;
    });
    return presets;
}

std::string groups_json(const std::vector<Group>& groups, const Rig& rig) {
    if (groups.empty()) return "";
    std::string out = ",\n  \"groups\": [";
    for (std::size_t i = 0; i < groups.size(); ++i) {
        const Group& g = groups[i];
        Ordered members = Ordered::array();
        for (const CellRef& m : g.members) {
            if (m.cell) members.push_back(member_text(rig, m));
            else members.push_back(rig.fixtures[m.fixture].number);
        }
        Ordered group{{"number", g.number}};
        if (!g.name.empty()) group["name"] = g.name;
        group["members"] = members;
        out += std::string(i ? "," : "") + "\n    " + compact(group);
    }
    return out + "\n  ]";
}

std::string presets_json(const std::vector<Preset>& presets, const Rig& rig, const std::vector<TypeRef>& type_names) {
    if (presets.empty()) return "";
    std::string out = ",\n  \"presets\": [";
    // One line for the preset, one per fixture or type: diffs stay readable.
    for (std::size_t i = 0; i < presets.size(); ++i) {
        const Preset& p = presets[i];
        Ordered head{{"feature", std::string(feature_name(p.feature))}, {"number", p.number}};
        if (!p.name.empty()) head["name"] = p.name;
        if (p.point) head["point"] = vec3_json(*p.point);
        std::string text = compact(head);
        text.pop_back();  // the closing brace: the values follow
        out += std::string(i ? "," : "") + "\n    " + text;
        const auto section = [&](const char* key, const auto& entries, auto name_of, auto type_of) {
            if (entries.empty()) return;
            out += ",\n     \"" + std::string(key) + "\": {";
            for (std::size_t e = 0; e < entries.size(); ++e)
                out += std::string(e ? "," : "") + "\n       " + compact(name_of(entries[e])) + ": " +
                       compact(preset_value_json(entries[e].value, type_of(entries[e])));
            out += "\n     }";
        };
        section(
            "fixtures", p.fixtures,
            [&](const FixturePresetValue& v) { return Ordered(std::to_string(rig.fixtures[v.fixture].number)); },
            [&](const FixturePresetValue& v) -> const FixtureType& { return rig.types[rig.fixtures[v.fixture].type]; });
        section(
            "types", p.types, [&](const TypePresetValue& v) { return Ordered(type_names[v.type].name); },
            [&](const TypePresetValue& v) -> const FixtureType& { return rig.types[v.type]; });
        out += "}";
    }
    return out + "\n  ]";
}

}  // namespace previs::io
