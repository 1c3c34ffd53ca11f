// What the XML readers (GDTF, MVR, QLC+) share, on pugixml: a document parsed from bytes with a
// bounded size and depth, the path of an element as messages name it
// ("GDTF/FixtureType/DMXModes/DMXMode[Name=Mode 1]"), and attributes read as checked numbers.
// Every message is one line: "FILE: ELEMENT: what is wrong, with the value".
#pragma once

#include <pugixml.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "json_reader.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

inline constexpr std::uintmax_t kMaxXmlBytes = std::uintmax_t(32) << 20;
inline constexpr int kMaxXmlDepth = 64;

// An XML document and the name messages give its file ("show.mvr: GeneralSceneDescription.xml").
struct XmlFile {
    std::string label;
    std::unique_ptr<pugi::xml_document> document;

    pugi::xml_node root() const { return document->document_element(); }
    // "LABEL: PATH: what"
    Error error(const pugi::xml_node& node, std::string_view what) const;
    std::unexpected<Error> fail(const pugi::xml_node& node, std::string_view what) const {
        return std::unexpected(error(node, what));
    }

    // The attribute's text; nullopt where it is absent.
    std::optional<std::string> text(const pugi::xml_node& node, const char* attribute) const;
    // A number in `range` (absent: `fallback`, or an error naming the attribute when there is none).
    Result<float> number(const pugi::xml_node& node, const char* attribute, std::optional<float> fallback,
                         Range range) const;
    // An integer in [lo, hi].
    Result<long long> integer(const pugi::xml_node& node, const char* attribute, std::optional<long long> fallback,
                              long long lo, long long hi) const;
};

// Parses `text` (at most kMaxXmlBytes, elements nested at most kMaxXmlDepth deep); a syntax
// error names the byte offset: "LABEL: not XML: Error parsing start element tag at byte 312".
Result<XmlFile> parse_xml(std::string_view text, std::string label);

// The element's path from the document element, each step with its Name (or MVR's name) attribute
// where it has one: "GDTF/FixtureType/Wheels/Wheel[Name=Gobo1]/Slot[3]" (a step without a name but with
// siblings of its kind gets its position, from 1).
std::string element_path(const pugi::xml_node& node);
// The node's own step of its element_path ("Fixture[name=P]", "Fixture[3]", "ChildList"); given
// `position` (from 1, among the parent's children of its name) it is not counted again: a reader
// walking a list of 100,000 elements builds their paths in linear time.
std::string element_step(const pugi::xml_node& node, std::optional<int> position = std::nullopt);

}  // namespace previs::io
