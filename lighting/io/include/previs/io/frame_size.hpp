// Parsing "WxH" frame sizes from the command line, and refusing those this machine cannot render.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace previs::io {

// "1280x720" -> {1280, 720}; sizes from 1 to 16384 per side; anything else -> nullopt.
std::optional<glm::ivec2> parse_frame_size(std::string_view text);

// The memory a frame of this size takes, all buffers together: the HDR scene and its depth, the
// tone-mapped target, the readback, and the images waiting to be encoded.
std::uint64_t frame_memory_bytes(glm::ivec2 size);

// Empty if a frame of `size` fits in `available` bytes; else why not, as a person reads it:
// "16384x16384 needs 20.0 GiB of memory for its buffers; 7.5 GiB are available".
std::string frame_size_problem(glm::ivec2 size, std::uint64_t available);

// The memory this machine has available now (MemAvailable; the physical memory if unknown).
std::uint64_t available_memory_bytes();

}  // namespace previs::io
