// The module previs_oiio.so: OpenImageIO behind oiio_module.hpp's interface, for io to dlopen.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include "oiio_module.hpp"

namespace previs::io {

namespace {

// An ImageInput, with the proxy over the bytes it reads from (which it does not own).
class OiioInput final : public RasterInput {
public:
    static Result<std::unique_ptr<RasterInput>> open(const std::string& name, const std::string_view* bytes) {
        auto input = std::unique_ptr<OiioInput>(new OiioInput);
        OIIO::Filesystem::IOProxy* proxy = nullptr;
        if (bytes) {
            input->reader_ = std::make_unique<OIIO::Filesystem::IOMemReader>(bytes->data(), bytes->size());
            proxy = input->reader_.get();
        }
        // Unassociated: the colour as stored, so that it is decoded before alpha multiplies it.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        // Some readers take the proxy only from the configuration.
        if (proxy) config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
        input->in_ = OIIO::ImageInput::open(name, &config, proxy);
        if (!input->in_) return fail(OIIO::geterror());
        const OIIO::ImageSpec& spec = input->in_->spec();
        input->header_ = {.width = spec.width,
                          .height = spec.height,
                          .channels = spec.nchannels,
                          .alpha_channel = spec.alpha_channel,
                          .deep = spec.deep,
                          .depth = spec.depth,
                          .eight_bit = spec.format == OIIO::TypeDesc::UINT8,
                          .floating_point = spec.format.is_floating_point(),
                          .color_space = spec.get_string_attribute("oiio:ColorSpace")};
        return input;
    }

    const RasterHeader& header() const override { return header_; }

    Result<void> read(bool eight_bit, void* out) override {
        const OIIO::TypeDesc type = eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
        if (!in_->read_image(0, 0, 0, header_.channels, type, out) || in_->has_error()) return fail(in_->geterror());
        return {};
    }

private:
    OiioInput() = default;
    std::unique_ptr<OIIO::Filesystem::IOMemReader> reader_;  // before in_: it outlives the reader
    std::unique_ptr<OIIO::ImageInput> in_;
    RasterHeader header_;
};

Result<std::vector<unsigned char>> encode(const std::string& file, int width, int height, int channels,
                                          bool float_samples, const void* samples, bool half) {
    // Encoded in memory (the format picked by the name's extension), so that the bytes reach the
    // disk through the one exclusive, checked, atomic write every save uses.
    std::vector<unsigned char> bytes;
    OIIO::Filesystem::IOVecOutput memory(bytes);
    auto out = OIIO::ImageOutput::create(file, &memory);
    if (!out) return fail(OIIO::geterror());
    const OIIO::ImageSpec spec(width, height, channels, half ? OIIO::TypeDesc::HALF : OIIO::TypeDesc::UINT8);
    const OIIO::TypeDesc type = float_samples ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
    if (!out->open(file, spec) || !out->write_image(type, samples) || !out->close()) return fail(out->geterror());
    return bytes;
}

constexpr OiioCodec kCodec{.open = OiioInput::open, .encode = encode};

}  // namespace

}  // namespace previs::io

extern "C" __attribute__((visibility("default"))) const previs::io::OiioCodec* previs_oiio_codec() {
    return &previs::io::kCodec;
}
