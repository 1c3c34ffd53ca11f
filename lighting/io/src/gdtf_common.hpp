// What the GDTF reader and writer share: the textual types of DIN SPEC 15800 (DMXValue "V/n",
// Matrix "{..}{..}{..}{..}", ColorCIE "x,y,Y") both ways, and the list of what a read could not
// map, kept one line per kind of loss.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/fixture_type.hpp"

namespace previs::io::gdtf {

// A DMXValue ("255/1", "32768/2", "255/1s") in a channel of `bytes` bytes (1..3): byte mirroring
// by default (255/1 in 16 bits is 65535), byte shifting with "s" (255/1s is 65280). nullopt for
// anything else; "None" is not a value.
std::optional<std::uint32_t> parse_dmx_value(std::string_view text, int bytes);
std::string dmx_value_text(std::uint32_t value, int bytes);

// A Matrix (rows of four, the translation in the fourth column) as a glm matrix; nullopt unless
// it is 4 rows of 4 finite numbers.
std::optional<glm::mat4> parse_matrix(std::string_view text);
std::string matrix_text(const glm::mat4& m);
// A 3 x 3 Rotation (a prism facet's), as a 2D homogeneous transform: its third column is the
// facet's offset.
std::optional<glm::mat3> parse_rotation(std::string_view text);

// ColorCIE "x,y,Y" (Y in percent) to linear sRGB filter transmission in 0..1, and back.
std::optional<glm::vec3> parse_cie_color(std::string_view text);
std::string cie_color_text(const glm::vec3& linear_rgb);

// What a read could not map, by kind: "channels not modelled (3): Control1, NoFeature, Macro".
class Losses {
public:
    void add(const std::string& kind, const std::string& what);
    std::vector<std::string> lines() const;

private:
    std::map<std::string, std::vector<std::string>> by_kind_;
};

}  // namespace previs::io::gdtf
