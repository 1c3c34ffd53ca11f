// The `previs` subcommands, each a function from parsed options to an exit code. Errors are
// printed by them as one line on stderr.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace previs::app {

std::filesystem::path demo_show();

struct RenderOptions {
    std::filesystem::path show;
    std::string camera;  // empty: the show's first
    glm::ivec2 size{1280, 720};
    std::string view = "lit";
    std::string spot;    // for the uv, gobo and clip views; empty: the first
    std::filesystem::path out;
};
int run_render(const RenderOptions& options);

struct BenchOptions {
    std::filesystem::path show;
    glm::ivec2 size{1280, 720};
    int frames = 100;
    int fixtures = 0;      // > 0: replace the show's spots with a generated rig of this many
    bool overlap = false;  // the generated rig all aimed at the stage centre
    bool shadows = true;
    bool bodies = true;    // draw the fixtures themselves
};
int run_bench(const BenchOptions& options);

struct WindowOptions {
    std::filesystem::path show;
    int frames = 0;  // > 0: render this many frames, then exit
    std::filesystem::path screenshot;
    std::string select;  // fixture numbers selected at start, "101-104, 201"
};
int run_window(const WindowOptions& options);

int print_gl_info();

}  // namespace previs::app
