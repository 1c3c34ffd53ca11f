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
#include "contact_sheet.hpp"
#include "cue_render.hpp"
#include "previs/bench/percentile.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/core/timeline.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/image_saver.hpp"
#include "review_page.hpp"

extern char** environ;

namespace previs::app {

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

// The cameras asked for, each once, in the order given (none: every camera of the venue).
Result<std::vector<std::size_t>> choose_cameras(const Show& show, const StillsOptions& options) {
    std::vector<std::size_t> cameras;
    if (options.cameras.empty()) {
        for (std::size_t c = 0; c < show.venue.cameras.size(); ++c) cameras.push_back(c);
        if (cameras.empty()) return fail(options.show.string() + ": the venue has no cameras");
    }
    for (const std::string& name : options.cameras) {
        const auto camera = camera_index(show, options.show, name);
        if (!camera) return std::unexpected(camera.error());
        if (std::find(cameras.begin(), cameras.end(), *camera) == cameras.end()) cameras.push_back(*camera);
    }
    if (auto distinct = check_distinct_files(show, options.show, cameras); !distinct)
        return std::unexpected(distinct.error());
    return cameras;
}

// The output folder, made if missing.
Result<void> make_out_folder(const std::filesystem::path& out) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) return fail("--out: cannot create the folder " + out.string() + ": " + ec.message());
    if (!std::filesystem::is_directory(out, ec)) return fail("--out: " + out.string() + " is not a folder");
    return {};
}

// A checked request: the show and its list, the cues and cameras chosen.
struct StillsPlan {
    CueShow opened;
    std::vector<std::size_t> cues;
    std::vector<std::size_t> cameras;
};

Result<StillsPlan> plan_stills(const StillsOptions& options) {
    auto opened = open_cue_show(options.show, options.cue_file, "--cue-file", options.ev);
    if (!opened) return std::unexpected(opened.error());
    auto cues = choose_cues(opened->list, opened->cue_file, options.cues);
    if (!cues) return std::unexpected(cues.error());
    auto cameras = choose_cameras(opened->show, options);
    if (!cameras) return std::unexpected(cameras.error());
    return StillsPlan{std::move(*opened), std::move(*cues), std::move(*cameras)};
}

// The review page before any still: the show, the cue file, the size and the cameras.
ReviewPage page_header(const StillsOptions& options, const StillsPlan& plan) {
    // Names as the designer knows them ("demo/show.json"), not where this machine keeps them, so
    // the page and the sheet are the same wherever they are made.
    const auto short_name = [](const std::filesystem::path& p) { return (p.parent_path().filename() / p.filename()).string(); };
    ReviewPage page;
    page.show = short_name(options.show);
    page.cue_file = short_name(plan.opened.cue_file);
    page.size = options.size;
    for (std::size_t c : plan.cameras) page.cameras.push_back(plan.opened.show.venue.cameras[c].name);
    page.asked = plan.cues.size();
    return page;
}

// What rendering the stills made: the sheet's cells for what was done, the stills written.
struct StillsDone {
    std::vector<SheetCell> cells;
    std::size_t written = 0;
};

// One run of stills: where they render, the saver they go to, and what is done so far.
struct StillsRun {
    StillsRun(const StillsOptions& options, const StillsPlan& plan, HeadlessRenderer& headless,
              const StopOnSignal& stop)
        : options(options), plan(plan), headless(headless), stop(stop), target(options.size) {}

    const StillsOptions& options;
    const StillsPlan& plan;
    HeadlessRenderer& headless;
    const StopOnSignal& stop;
    gl::OffscreenTarget target;
    io::ImageSaver saver;  // encodes and writes a still while the next one renders
    StillsDone done;
    std::size_t rendered = 0;
};

// A cue's stills from every camera, handed to the saver; the cue for the page.
Result<ReviewCue> render_cue_stills(StillsRun& run, std::size_t i, ProgressBar& bar) {
    const Show& show = run.plan.opened.show;
    const Cue& cue = run.plan.opened.list.cues[i];
    const std::string number = cue.number.text();
    const StillState still = still_state(show, run.plan.opened.list, i);
    const gl::FrameSettings settings{.size = run.options.size,
                                     .atmosphere = drawn_atmosphere(still.atmosphere, run.options.haze)};
    ReviewCue review;
    review.cue = cue;
    review.cue.fixtures.clear();  // the page shows the resulting state, not what was recorded
    review.fixtures = review_fixtures(show, still.states, still.held);
    const std::vector<std::size_t>& cameras = run.plan.cameras;
    for (const std::size_t c : cameras) {
        if (run.stop.requested()) break;
        const Camera& camera = show.venue.cameras[c];
        bar.show(run.rendered, "cue " + number + " " + camera.name);
        run.headless.renderer.render(show, still.spots, camera, settings, run.target.framebuffer());
        DisplayImage image = run.target.read_display();
        const std::string file = still_file(number, camera.name);
        const std::string camera_part = cameras.size() > 1 ? " " + camera.name : "";
        run.done.cells.push_back({thumbnail(image), number + camera_part + (cue.label.empty() ? "" : "  " + cue.label)});
        if (auto queued = run.saver.submit(run.options.out / file, std::move(image)); !queued)
            return std::unexpected(queued.error());
        ++run.rendered;
        review.stills.push_back({camera.name, file});
    }
    return review;
}

// Every chosen cue's stills into --out, until done or stopped; the cues rendered go on the page.
Result<StillsDone> render_stills(const StillsOptions& options, const StillsPlan& plan, HeadlessRenderer& headless,
                                 ReviewPage& page, const StopOnSignal& stop) {
    StillsRun run(options, plan, headless, stop);
    const auto write_failed = [&](const Error& error) {
        return fail(error.message + " (" + std::to_string(run.saver.saved()) +
                    " stills written before it; no index.html or contact sheet)");
    };
    ProgressBar bar("stills", plan.cues.size() * plan.cameras.size());
    for (const std::size_t i : plan.cues) {
        if (stop.requested()) break;
        auto review = render_cue_stills(run, i, bar);
        if (!review) {
            bar.clear();
            return write_failed(review.error());
        }
        if (!review->stills.empty()) page.cues.push_back(std::move(*review));
    }
    if (auto finished = run.saver.finish(); !finished) {
        bar.clear();
        return write_failed(finished.error());
    }
    run.done.written = run.saver.saved();
    return std::move(run.done);
}

// The page and the sheet for what was done, interrupted or not: a stopped run still leaves a
// consistent, reviewable folder (the page says it is partial). Nothing when no cue was rendered.
Result<void> write_review(const StillsOptions& options, const ReviewPage& page, const std::vector<SheetCell>& cells,
                          std::size_t camera_count) {
    if (page.cues.empty()) return {};
    if (auto saved = io::write_file_atomic(options.out / "index.html", review_page_html(page)); !saved) return saved;
    std::string title = page.show + "  " + std::to_string(page.cues.size()) + (page.cues.size() == 1 ? " cue" : " cues");
    if (page.cues.size() < page.asked) title += " (stopped: " + std::to_string(page.asked) + " asked)";
    const int columns = camera_count > 1 ? int(camera_count) : 4;
    const Image sheet = contact_sheet(title, cells, columns);
    return io::save_image(options.out / "contact-sheet.png", sheet);
}

}  // namespace

int run_stills(const StillsOptions& options) {
    const auto plan = plan_stills(options);
    if (!plan) return failure(plan.error().message);
    auto headless = start_renderer(plan->opened.show);
    if (!headless) return failure(headless.error().message);
    if (auto made = make_out_folder(options.out); !made) return failure(made.error().message);

    ReviewPage page = page_header(options, *plan);
    StopOnSignal stop;
    const auto done = render_stills(options, *plan, *headless, page, stop);
    if (!done) return failure(done.error().message);
    if (auto written = write_review(options, page, done->cells, plan->cameras.size()); !written)
        return failure(written.error().message);

    const std::size_t total = plan->cues.size() * plan->cameras.size();
    if (stop.requested()) {
        std::cerr << "previs: interrupted: " << done->written << " of " << total << " stills written to "
                  << options.out.string()
                  << (page.cues.empty() ? "; index.html and contact-sheet.png were not written"
                                        : "; index.html and contact-sheet.png show those")
                  << "\n";
        return stop.exit_code();
    }
    std::cout << options.out.string() << ": " << done->written << " stills (" << plan->cues.size()
              << (plan->cues.size() == 1 ? " cue" : " cues") << " x " << plan->cameras.size()
              << (plan->cameras.size() == 1 ? " camera" : " cameras") << "), index.html, contact-sheet.png\n";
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
