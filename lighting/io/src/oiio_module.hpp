// OpenImageIO, for the formats previs does not read or write through libpng (JPEG and EXR frames;
// JPEG, EXR, TIFF, ... gobos), in a module of its own (previs_oiio.so, oiio_codec.cpp) that io
// opens with dlopen the first time one of them is asked for. OpenImageIO's closure is some 260
// shared libraries, about 360 ms of CPU to load on a 2-core machine: every process paid it at exec
// while io linked OpenImageIO, though a show of PNG gobos rendered to PNG never calls it.
// This is the interface between the two: plain data, the module's messages OpenImageIO's own.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/result.hpp"

namespace previs::io {

// A raster file's header as OpenImageIO reads it.
struct RasterHeader {
    int width = 0, height = 0, channels = 0;
    int alpha_channel = -1;
    bool deep = false;
    int depth = 1;
    bool eight_bit = false;       // stored as 8-bit samples
    bool floating_point = false;  // stored as floats (EXR)
    std::string color_space;      // oiio:ColorSpace
};

// An open raster file: its header, then its pixels once.
class RasterInput {
public:
    virtual ~RasterInput() = default;
    virtual const RasterHeader& header() const = 0;
    // Every pixel, header().channels samples each, rows top to bottom: bytes when `eight_bit`,
    // else floats. A reader's recorded error fails it too (a JPEG that ends early, its rest grey).
    virtual Result<void> read(bool eight_bit, void* out) = 0;
};

struct OiioCodec {
    // The raster `name`, whose extension picks the reader; from `bytes` when not null, else the
    // file `name`. Its header only: nothing is decoded until read().
    Result<std::unique_ptr<RasterInput>> (*open)(const std::string& name, const std::string_view* bytes);
    // The bytes of the file `file`'s extension names (JPEG, EXR...) of `width` x `height` pixels of
    // `channels` samples, bytes or (`float_samples`) floats, stored as half floats when `half`,
    // else as 8-bit values.
    Result<std::vector<unsigned char>> (*encode)(const std::string& file, int width, int height, int channels,
                                                 bool float_samples, const void* samples, bool half);
};

// The module's codec, loaded on the first call (and kept to the end of the process): beside the
// executable, else where the build put it. The error names the module and what dlopen said.
Result<const OiioCodec*> oiio_codec();

}  // namespace previs::io

// The module's one entry point.
extern "C" const previs::io::OiioCodec* previs_oiio_codec();
