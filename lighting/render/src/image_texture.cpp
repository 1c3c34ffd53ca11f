#include "previs/render/image_texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "previs/core/mip_chain.hpp"

namespace previs::gl {

namespace {

// Beyond what a UI shows, and within every GL's largest texture (a gobo may be 1 x 20000).
constexpr int kMaxSide = 1024;

// The level's linear values sRGB-encoded, as a UI draws them without conversion.
std::vector<std::uint8_t> srgb_bytes(const Image& level) {
    std::vector<std::uint8_t> rgba(std::size_t(level.width) * level.height * 4, 255);
    for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x)
            for (int c = 0; c < 3; ++c)
                rgba[(std::size_t(y) * level.width + x) * 4 + c] =
                    srgb_byte(level.at(x, y, std::min(c, level.channels - 1)));
    return rgba;
}

}  // namespace

Texture upload_display_texture(const Image& picture) {
    const float shrink = float(kMaxSide) / float(std::max(picture.width, picture.height));
    Image level = shrink >= 1.0f ? picture
                                 : resample(picture, std::max(1, int(std::lround(picture.width * shrink))),
                                            std::max(1, int(std::lround(picture.height * shrink))));
    Texture t = create_texture(GL_TEXTURE_2D);
    const int levels = mip_levels(level.width, level.height);
    glTextureStorage2D(t.id(), levels, GL_RGBA8, level.width, level.height);
    // The mip chain filtered in linear light, each level then encoded (core mip_chain.hpp; GL's
    // generated levels would average the encoded bytes, and cost a ~75 ms hitch the first time the
    // fixture panel shows the gobos).
    for (int l = 0; l < levels; ++l) {
        if (l > 0) level = next_mip_level(level);
        glTextureSubImage2D(t.id(), l, 0, 0, level.width, level.height, GL_RGBA, GL_UNSIGNED_BYTE,
                            srgb_bytes(level).data());
    }
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

}  // namespace previs::gl
