#include "previs/render/image_texture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace previs::gl {

namespace {

// Beyond what a UI shows, and within every GL's largest texture (a gobo may be 1 x 20000).
constexpr int kMaxSide = 1024;

}  // namespace

Texture upload_display_texture(const Image& picture) {
    const float shrink = float(kMaxSide) / float(std::max(picture.width, picture.height));
    const Image shrunk = shrink >= 1.0f ? Image{}
                                        : resample(picture, std::max(1, int(std::lround(picture.width * shrink))),
                                                   std::max(1, int(std::lround(picture.height * shrink))));
    const Image& image = shrink >= 1.0f ? picture : shrunk;
    std::vector<std::uint8_t> rgba(std::size_t(image.width) * image.height * 4, 255);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const float v = std::clamp(image.at(x, y, std::min(c, image.channels - 1)), 0.0f, 1.0f);
                const float s = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
                rgba[(std::size_t(y) * image.width + x) * 4 + c] = std::uint8_t(std::lround(s * 255.0f));
            }
    Texture t = create_texture(GL_TEXTURE_2D);
    const int levels = 1 + int(std::floor(std::log2(float(std::max(image.width, image.height)))));
    glTextureStorage2D(t.id(), levels, GL_RGBA8, image.width, image.height);
    glTextureSubImage2D(t.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    glGenerateTextureMipmap(t.id());
    glTextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    return t;
}

}  // namespace previs::gl
