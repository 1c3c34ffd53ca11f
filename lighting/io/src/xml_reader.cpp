#include "xml_reader.hpp"

#include <charconv>
#include <cmath>
#include <vector>

#include "input.hpp"

namespace previs::io {

namespace {

int depth_of(const pugi::xml_node& root) {
    int deepest = 0;
    // Iterative, so that a hostile file cannot exhaust the stack here either (pugixml's own
    // parser is not recursive).
    std::vector<std::pair<pugi::xml_node, int>> todo{{root, 1}};
    while (!todo.empty()) {
        auto [node, depth] = todo.back();
        todo.pop_back();
        deepest = std::max(deepest, depth);
        if (deepest > kMaxXmlDepth) return deepest;
        for (pugi::xml_node child : node.children())
            if (child.type() == pugi::node_element) todo.push_back({child, depth + 1});
    }
    return deepest;
}

// Leading and trailing blanks are common in hand-edited files; anything else is refused.
std::string_view trimmed(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

}  // namespace

Result<XmlFile> parse_xml(std::string_view text, std::string label) {
    if (text.size() > kMaxXmlBytes)
        return fail(label + ": too large: " + std::to_string(text.size()) + " bytes, more than the " +
                    std::to_string(kMaxXmlBytes) + " an XML file may have");
    auto document = std::make_unique<pugi::xml_document>();
    const pugi::xml_parse_result parsed =
        document->load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
    if (!parsed)
        return fail(label + ": not XML: " + parsed.description() + " at byte " + std::to_string(parsed.offset));
    if (!document->document_element()) return fail(label + ": not XML: no element");
    if (depth_of(document->document_element()) > kMaxXmlDepth)
        return fail(label + ": elements nested more than " + std::to_string(kMaxXmlDepth) + " deep");
    return XmlFile{std::move(label), std::move(document)};
}

std::string element_step(const pugi::xml_node& n, std::optional<int> position) {
    std::string step = n.name();
    // GDTF and QLC+ name their elements with Name, MVR with name.
    const char* key = n.attribute("Name") ? "Name" : "name";
    if (const char* name = n.attribute(key).as_string(nullptr); name && *name) {
        step += "[" + std::string(key) + "=" + excerpt(name, 60) + "]";
    } else if (position ? *position > 1 || n.next_sibling(n.name())
                        : n.previous_sibling(n.name()) || n.next_sibling(n.name())) {
        if (!position) {
            position = 1;
            for (pugi::xml_node s = n.previous_sibling(n.name()); s; s = s.previous_sibling(n.name())) ++*position;
        }
        step += "[" + std::to_string(*position) + "]";
    }
    return step;
}

std::string element_path(const pugi::xml_node& node) {
    std::vector<std::string> steps;
    for (pugi::xml_node n = node; n && n.type() == pugi::node_element; n = n.parent()) steps.push_back(element_step(n));
    std::string path;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) path += (path.empty() ? "" : "/") + *it;
    return path;
}

Error XmlFile::error(const pugi::xml_node& node, std::string_view what) const {
    return Error{label + ": " + element_path(node) + ": " + std::string(what)};
}

std::optional<std::string> XmlFile::text(const pugi::xml_node& node, const char* attribute) const {
    const pugi::xml_attribute a = node.attribute(attribute);
    if (!a) return std::nullopt;
    return std::string(a.value());
}

Result<float> XmlFile::number(const pugi::xml_node& node, const char* attribute, std::optional<float> fallback,
                              Range range) const {
    const auto value = text(node, attribute);
    if (!value) {
        if (fallback) return *fallback;
        return fail(node, "missing attribute " + std::string(attribute));
    }
    std::string_view s = trimmed(*value);
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
        return fail(node, std::string(attribute) + ": expected a number, got \"" + excerpt(*value, 40) + "\"");
    if (!range.contains(v))
        return fail(node, std::string(attribute) + ": " + excerpt(*value, 40) + " is out of range " + range.text());
    return float(v);
}

Result<long long> XmlFile::integer(const pugi::xml_node& node, const char* attribute, std::optional<long long> fallback,
                                   long long lo, long long hi) const {
    const auto value = text(node, attribute);
    if (!value) {
        if (fallback) return *fallback;
        return fail(node, "missing attribute " + std::string(attribute));
    }
    const std::string_view s = trimmed(*value);
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
        return fail(node, std::string(attribute) + ": expected an integer, got \"" + excerpt(*value, 40) + "\"");
    if (v < lo || v > hi)
        return fail(node, std::string(attribute) + ": " + std::to_string(v) + " is out of range [" +
                              std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
}

}  // namespace previs::io
