// `previs stills`: per chosen cue and camera the still at the cue's end state, index.html and a
// contact sheet, all deterministic; and `previs bench --stills`, how many such stills a second.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "failure.hpp"
#include "commands.hpp"
#include "cue_render.hpp"
#include "previs/bench/percentile.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/io/contact_sheet.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/image_saver.hpp"
#include "previs/io/review_page.hpp"

extern char** environ;

namespace previs::app {

using io::contact_sheet, io::review_fixtures, io::review_page_html, io::thumbnail, io::ReviewCue, io::ReviewPage,
    io::ReviewStill, io::SheetCell;

namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// "1, 2.5, 4-6": numbers and inclusive ranges of cue numbers (a cue number has no sign, so '-'
// can only be a range); the cues in list order, each once. Empty: every cue.
Result<std::vector<std::size_t>> choose_cues(const CueList& list, const std::filesystem::path& cue_file,
                                             std::string_view text) {
    std::vector<std::size_t> all(list.cues.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
    if (trim(text).empty()) return all;
    std::vector<bool> chosen(list.cues.size(), false);
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = std::min(text.find(',', start), text.size());
        const std::string_view item = trim(text.substr(start, end - start));
        start = end + 1;
        if (item.empty()) return fail("--cues: an empty entry in \"" + std::string(text) + "\"");
        const std::size_t dash = item.find('-');
        const auto first = cue_index(list, cue_file, "--cues", trim(item.substr(0, dash)));
        if (!first) return std::unexpected(first.error());
        std::size_t last = *first;
        if (dash != std::string_view::npos) {
            const auto to = cue_index(list, cue_file, "--cues", trim(item.substr(dash + 1)));
            if (!to) return std::unexpected(to.error());
            if (*to < *first)
                return fail("--cues: \"" + std::string(item) + "\" runs backwards (cue " +
                            list.cues[*first].number.text() + " comes after cue " + list.cues[*to].number.text() + ")");
            last = *to;
        }
        for (std::size_t i = *first; i <= last; ++i) chosen[i] = true;
    }
    std::vector<std::size_t> cues;
    for (std::size_t i = 0; i < chosen.size(); ++i)
        if (chosen[i]) cues.push_back(i);
    return cues;
}

// A camera's name in a file name: anything but letters, digits, '.', '_' and '-' becomes '_'.
std::string file_part(std::string_view name) {
    std::string out(name);
    for (char& c : out) {
        const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                          c == '_' || c == '-';
        if (!keep) c = '_';
    }
    return out.empty() ? "_" : out;
}

std::string still_file(std::string_view cue_number, std::string_view camera) {
    return "cue-" + std::string(cue_number) + "-" + file_part(camera) + ".png";
}

// Two cameras whose stills would share a file name ("foh 2" and "foh/2", or one name twice): one
// would silently overwrite the other.
Result<void> check_distinct_files(const Show& show, const std::filesystem::path& show_file,
                                  const std::vector<std::size_t>& cameras) {
    for (std::size_t a = 0; a < cameras.size(); ++a)
        for (std::size_t b = a + 1; b < cameras.size(); ++b) {
            const std::string& first = show.venue.cameras[cameras[a]].name;
            const std::string& second = show.venue.cameras[cameras[b]].name;
            if (file_part(first) == file_part(second))
                return fail(show_file.string() + ": cameras \"" + first + "\" and \"" + second +
                            "\" would write the same files (" + still_file("N", first) + "); rename one");
        }
    return {};
}

// One cue's still: its playback state (for the page), the spots to draw and the air they cross.
struct StillState {
    std::vector<FixtureState> states;
    std::vector<ParamSet> held;
    std::vector<Spot> spots;
    Atmosphere atmosphere;
};
StillState still_state(const Show& show, const CueList& list, std::size_t cue) {
    const StillMoment moment = still_moment(list, cue);
    Frame frame = FrameStep::at(show, moment.list, moment.events, moment.time_s);
    return {std::move(frame.states), std::move(frame.playback.params), std::move(frame.spots), frame.atmosphere};
}

}  // namespace

int run_stills(const StillsOptions& options) {
    auto opened = open_cue_show(options.show, options.cue_file, "--cue-file", options.ev);
    if (!opened) return failure(opened.error().message);
    const Show& show = opened->show;
    const CueList& list = opened->list;
    const auto cues = choose_cues(list, opened->cue_file, options.cues);
    if (!cues) return failure(cues.error().message);
    std::vector<std::size_t> cameras;
    if (options.cameras.empty()) {
        for (std::size_t c = 0; c < show.venue.cameras.size(); ++c) cameras.push_back(c);
        if (cameras.empty()) return failure(options.show.string() + ": the venue has no cameras");
    }
    for (const std::string& name : options.cameras) {
        const auto camera = camera_index(show, options.show, name);
        if (!camera) return failure(camera.error().message);
        if (std::find(cameras.begin(), cameras.end(), *camera) == cameras.end()) cameras.push_back(*camera);
    }
    if (auto distinct = check_distinct_files(show, options.show, cameras); !distinct)
        return failure(distinct.error().message);
    auto headless = start_renderer(show);
    if (!headless) return failure(headless.error().message);
    std::error_code ec;
    std::filesystem::create_directories(options.out, ec);
    if (ec) return failure("--out: cannot create the folder " + options.out.string() + ": " + ec.message());
    if (!std::filesystem::is_directory(options.out, ec))
        return failure("--out: " + options.out.string() + " is not a folder");

    // Names as the designer knows them ("demo/show.json"), not where this machine keeps them, so
    // the page and the sheet are the same wherever they are made.
    const auto short_name = [](const std::filesystem::path& p) { return (p.parent_path().filename() / p.filename()).string(); };
    ReviewPage page;
    page.show = short_name(options.show);
    page.cue_file = short_name(opened->cue_file);
    page.size = options.size;
    for (std::size_t c : cameras) page.cameras.push_back(show.venue.cameras[c].name);
    page.asked = cues->size();
    std::vector<SheetCell> cells;

    gl::OffscreenTarget target(options.size);
    gl::FrameSettings settings{.size = options.size};
    const std::size_t total = cues->size() * cameras.size();
    std::size_t rendered = 0;
    StopOnSignal stop;
    io::ImageSaver saver;  // encodes and writes a still while the next one renders
    const auto write_failed = [&](const Error& error) {
        return failure(error.message + " (" + std::to_string(saver.saved()) +
                       " stills written before it; no index.html or contact sheet)");
    };
    {
        ProgressBar bar("stills", total);
        for (const std::size_t i : *cues) {
            if (stop.requested()) break;
            const Cue& cue = list.cues[i];
            const std::string number = cue.number.text();
            const StillState still = still_state(show, list, i);
            settings.atmosphere = drawn_atmosphere(still.atmosphere, options.haze);
            ReviewCue review;
            review.cue = cue;
            review.cue.fixtures.clear();  // the page shows the resulting state, not what was recorded
            review.fixtures = review_fixtures(show, still.states, still.held);
            for (const std::size_t c : cameras) {
                if (stop.requested()) break;
                const Camera& camera = show.venue.cameras[c];
                bar.show(rendered, "cue " + number + " " + camera.name);
                headless->renderer.render(show, still.spots, camera, settings, target.framebuffer());
                DisplayImage image = target.read_display();
                const std::string file = still_file(number, camera.name);
                const std::string camera_part = cameras.size() > 1 ? " " + camera.name : "";
                cells.push_back({thumbnail(image), number + camera_part + (cue.label.empty() ? "" : "  " + cue.label)});
                if (auto queued = saver.submit(options.out / file, std::move(image)); !queued) {
                    bar.clear();
                    return write_failed(queued.error());
                }
                ++rendered;
                review.stills.push_back({camera.name, file});
            }
            if (!review.stills.empty()) page.cues.push_back(std::move(review));
        }
        if (auto done = saver.finish(); !done) {
            bar.clear();
            return write_failed(done.error());
        }
    }
    const std::size_t written = saver.saved();

    // The page and the sheet for what was done, interrupted or not: a stopped run still leaves a
    // consistent, reviewable folder (the page says it is partial).
    if (!page.cues.empty()) {
        if (auto saved = io::write_file_atomic(options.out / "index.html", review_page_html(page)); !saved)
            return failure(saved.error().message);
        std::string title = page.show + "  " + std::to_string(page.cues.size()) +
                            (page.cues.size() == 1 ? " cue" : " cues");
        if (page.cues.size() < page.asked) title += " (stopped: " + std::to_string(page.asked) + " asked)";
        const int columns = cameras.size() > 1 ? int(cameras.size()) : 4;
        const Image sheet = contact_sheet(title, cells, columns);
        if (auto saved = io::save_image(options.out / "contact-sheet.png", sheet); !saved)
            return failure(saved.error().message);
    }
    if (stop.requested()) {
        std::cerr << "previs: interrupted: " << written << " of " << total << " stills written to "
                  << options.out.string()
                  << (page.cues.empty() ? "; index.html and contact-sheet.png were not written"
                                        : "; index.html and contact-sheet.png show those")
                  << "\n";
        return stop.exit_code();
    }
    std::cout << options.out.string() << ": " << written << " stills (" << cues->size()
              << (cues->size() == 1 ? " cue" : " cues") << " x " << cameras.size()
              << (cameras.size() == 1 ? " camera" : " cameras") << "), index.html, contact-sheet.png\n";
    return EXIT_SUCCESS;
}

namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return bench::percentile(values, 0.5);
}

// A whole `previs render` of the show at `size` (in `haze`, when given) as a user runs it, from
// exec to exit, in ms.
Result<double> time_render_process(const std::filesystem::path& show, glm::ivec2 size, std::optional<float> haze,
                                   const std::filesystem::path& out) {
    std::vector<std::string> args = {"previs", "render", show.string(), "--out", out.string(), "--size",
                                     std::to_string(size.x) + "x" + std::to_string(size.y)};
    if (haze) {
        char percent[32];
        std::snprintf(percent, sizeof percent, "%.9g", double(*haze));  // reads back as the same float
        args.insert(args.end(), {"--haze", percent});
    }
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = 0;
    const int error = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) return fail("cannot run previs render: " + std::generic_category().message(error));
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    const double elapsed = ms_since(start);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return fail("previs render failed");
    return elapsed;
}

}  // namespace

int run_bench_stills(const BenchOptions& options) {
    auto opened = open_cue_show(options.show, {}, "");
    if (!opened) return failure(opened.error().message);
    const Show& show = opened->show;
    const CueList& list = opened->list;
    const auto first_camera = camera_index(show, options.show, "");
    if (!first_camera) return failure(first_camera.error().message);
    const Camera& camera = show.venue.cameras[*first_camera];
    auto headless = start_renderer(show);
    if (!headless) return failure(headless.error().message);
    gl::OffscreenTarget target(options.size);
    gl::FrameSettings settings{.size = options.size, .shadows = true};
    std::error_code ec;
    const std::filesystem::path scratch =
        std::filesystem::temp_directory_path() / ("previs-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(scratch, ec);
    if (ec) return failure(scratch.string() + ": cannot create the folder: " + ec.message());
    struct RemoveScratch {
        std::filesystem::path dir;
        ~RemoveScratch() {
            std::error_code ignored;
            std::filesystem::remove_all(dir, ignored);
        }
    } remove_scratch{scratch};

    const auto render_cue = [&](std::size_t cue) {
        const StillState state = still_state(show, list, cue);
        settings.atmosphere = drawn_atmosphere(state.atmosphere, options.haze);
        headless->renderer.render(show, state.spots, camera, settings, target.framebuffer());
    };
    const auto cue_of = [&](int i) { return std::size_t(i) % list.cues.size(); };
    // Warm-up: every cue once compiles every program variant its optics need and uploads all.
    for (std::size_t i = 0; i < list.cues.size(); ++i) render_cue(i);

    // Each still timed from its playback state to the finished frame (glFinish), then to the
    // image in memory, then saved (encoded and written whole), one after the other: a
    // readback's cost differs a lot between drivers.
    std::vector<double> rendered, read, saved;
    std::vector<DisplayImage> samples;  // one still per cue, for the PNG settings
    for (int i = 0; i < options.frames; ++i) {
        // Cue after cue, as `previs stills` does: the heads move, so shadow maps are redrawn.
        const auto start = std::chrono::steady_clock::now();
        render_cue(cue_of(i));
        glFinish();
        rendered.push_back(ms_since(start));
        DisplayImage image = target.read_display();
        read.push_back(ms_since(start));
        if (auto ok = io::save_image(scratch / "serial.png", image); !ok) return failure(ok.error().message);
        saved.push_back(ms_since(start));
        if (samples.size() < list.cues.size()) samples.push_back(std::move(image));
    }
    // As `previs stills` runs: each still handed to the image saver, encoded and written while the
    // next renders; the time per still over the whole run.
    double pipelined = 0;
    {
        io::ImageSaver saver;
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < options.frames; ++i) {
            render_cue(cue_of(i));
            if (auto ok = saver.submit(scratch / ("still-" + std::to_string(i % 4) + ".png"), target.read_display()); !ok)
                return failure(ok.error().message);
        }
        if (auto ok = saver.finish(); !ok) return failure(ok.error().message);
        pipelined = ms_since(start) / options.frames;
    }
    // A whole process, start-up included, against the same still in this one.
    std::vector<double> process;
    for (int i = 0; i < 3; ++i) {
        auto ms = time_render_process(options.show, options.size, options.haze, scratch / "process.png");
        if (!ms) return failure(ms.error().message);
        process.push_back(*ms);
    }

    const double rendered_ms = median(rendered), read_ms = median(read), saved_ms = median(saved);
    const double process_ms = median(process);
    const gl::Info info = gl::info();
    std::printf("renderer: %s (%s)\n", info.renderer.c_str(), headless->context->platform().c_str());
    char haze[32] = "each cue's";  // the show's and what the cue's hazers add
    if (options.haze) std::snprintf(haze, sizeof haze, "%g %%", double(*options.haze));
    std::printf("show: %s, %zu spots, %zu cues (%s), camera %s, shadows on, haze %s, %dx%d, %d stills\n",
                options.show.string().c_str(), show.rig.fixtures.size(), list.cues.size(),
                opened->cue_file.string().c_str(), camera.name.c_str(), haze, options.size.x, options.size.y,
                options.frames);
    std::printf("rendered (no readback):        median %8.1f ms per still, %.2f stills/s\n", rendered_ms,
                1000.0 / rendered_ms);
    std::printf("with readback to an image:     median %8.1f ms per still, %.2f stills/s\n", read_ms,
                1000.0 / read_ms);
    std::printf("then saved, one after another: median %8.1f ms per still\n", saved_ms);
    std::printf("saved as `previs stills` does: %15.1f ms per still, %.2f stills/s (encoding beside rendering)\n",
                pipelined, 1000.0 / pipelined);
    std::printf("  ratio to rendered, no readback: %.2f (goal: at most 1.15)\n", pipelined / rendered_ms);
    std::printf("whole `previs render` process: median %8.1f ms (3 runs)\n", process_ms);
    std::printf("  ratio to the same still saved in-process: %.2f (goal: at most 2)\n", process_ms / saved_ms);
    std::printf("PNG encoding of %zu stills (used: zlib level %d, filters 0x%x):\n", samples.size(),
                io::kPngSettings.level, io::kPngSettings.filter);
    const std::pair<const char*, int> filters[] = {{"all (libpng picks per row)", 0xf8}, {"paeth", 0x80},
                                                   {"sub", 0x10}, {"up", 0x20}, {"none", 0x08}};
    for (const auto& [filter_name, filter] : filters)
        for (const int level : {1, 3, 6, 9}) {
            std::vector<double> times;
            double bytes = 0;
            for (const DisplayImage& image : samples) {
                const auto start = std::chrono::steady_clock::now();
                auto encoded = io::encode_image("still.png", image, {.level = level, .filter = filter});
                if (!encoded) return failure(encoded.error().message);
                times.push_back(ms_since(start));
                bytes += double(encoded->size());
            }
            std::printf("  filter %-27s level %d: median %6.1f ms, mean %6.0f KiB\n", filter_name, level,
                        median(times), bytes / double(samples.size()) / 1024.0);
        }
    return EXIT_SUCCESS;
}

}  // namespace previs::app
