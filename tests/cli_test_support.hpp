// What the command-line tests share: running the `previs` binary as a user does (exit status,
// stdout, stderr) in a test's own folder, and reading the images it writes.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "test_files.hpp"

namespace previs::test {

namespace fs = std::filesystem;

// `s` as one shell word.
inline std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
inline std::string quote(const fs::path& p) { return quote(p.string()); }

struct Outcome {
    int status = -1;  // exit status; -1 if it did not exit normally
    std::string out;
    std::string err;
};

inline std::ostream& operator<<(std::ostream& os, const Outcome& r) {
    return os << "exit " << r.status << "\n--- stdout:\n" << r.out << "--- stderr:\n" << r.err << "---";
}

// Runs `BINARY ARGS` (ARGS already shell-quoted), with `env` before it ("PATH=..."), its output
// captured through files in `dir`.
inline Outcome run_binary(const std::string& binary, const std::string& args, const fs::path& dir,
                          const std::string& env = "") {
    const fs::path out = dir / "stdout.txt";
    const fs::path err = dir / "stderr.txt";
    const std::string command =
        env + (env.empty() ? "" : " ") + quote(binary) + " " + args + " >" + quote(out) + " 2>" + quote(err);
    const int raw = std::system(command.c_str());
    Outcome r;
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    fs::remove(out);
    fs::remove(err);
    return r;
}

struct Picture {
    int width = 0;
    int height = 0;
    int channels = 0;
    OIIO::TypeDesc format;
    std::vector<float> pixels;

    // Per pixel, the mean of its first three channels.
    std::vector<float> brightness() const {
        std::vector<float> b(std::size_t(width) * height);
        const int n = std::min(channels, 3);
        for (std::size_t p = 0; p < b.size(); ++p) {
            float sum = 0.0f;
            for (int c = 0; c < n; ++c) sum += pixels[p * channels + c];
            b[p] = sum / float(n);
        }
        return b;
    }
};

inline Picture read_picture(const fs::path& file) {
    Picture pic;
    auto in = OIIO::ImageInput::open(file.string());
    if (!in) {
        ADD_FAILURE() << "cannot open " << file << ": " << OIIO::geterror();
        return pic;
    }
    const OIIO::ImageSpec& spec = in->spec();
    pic.width = spec.width;
    pic.height = spec.height;
    pic.channels = spec.nchannels;
    pic.format = spec.format;
    pic.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pic.pixels.data())) << in->geterror();
    return pic;
}

inline std::size_t count_lines(const std::string& s) { return std::size_t(std::count(s.begin(), s.end(), '\n')); }

}  // namespace previs::test
