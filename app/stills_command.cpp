// `previs stills`: per chosen cue and camera the still at the cue's end state, index.html and a
// contact sheet, all deterministic (`previs bench --stills`, how many such stills a second, is
// previs::bench's run_stills).
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "failure.hpp"
#include "commands.hpp"
#include "cue_render.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/io/contact_sheet.hpp"
#include "previs/io/frame_sequence.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/image_saver.hpp"
#include "previs/io/review_page.hpp"

namespace previs::app {

using io::check_distinct_files, io::choose_cues, io::contact_sheet, io::make_out_folder, io::still_file,
    io::review_fixtures, io::review_page_html, io::thumbnail, io::ReviewCue, io::ReviewPage, io::ReviewStill,
    io::SheetCell;

namespace {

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

// A checked request: the show and its list, the cues and cameras chosen.
struct StillsPlan {
    CueShow opened;
    std::vector<std::size_t> cues;
    std::vector<std::size_t> cameras;
    io::FrameRange stills;  // of the cues x cameras, cue by cue: --shard's part, else all
};

Result<StillsPlan> plan_stills(const StillsOptions& options) {
    auto opened = open_cue_show(options.show, options.cue_file, "--cue-file", options.ev);
    if (!opened) return std::unexpected(opened.error());
    auto cues = choose_cues(opened->list, opened->cue_file, options.cues);
    if (!cues) return std::unexpected(cues.error());
    auto cameras = choose_cameras(opened->show, options);
    if (!cameras) return std::unexpected(cameras.error());
    const int total = int(cues->size() * cameras->size());
    auto stills = options.shard.empty() ? Result<io::FrameRange>(io::FrameRange{0, total})
                                        : io::shard_range(options.shard, total);
    if (!stills) return fail("--shard: " + stills.error().message);
    return StillsPlan{std::move(*opened), std::move(*cues), std::move(*cameras), *stills};
}

// The review page before any still: the show, the cue file, the size and the cameras.
ReviewPage page_header(const StillsOptions& options, const StillsPlan& plan) {
    // Names as the designer knows them ("demo/show.json"), not where this machine keeps them, so
    // the page and the sheet are the same wherever they are made.
    const auto short_name = [](const std::filesystem::path& p) {
        return (p.parent_path().filename() / p.filename()).string();
    };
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
    int next = 0;  // the next (cue, camera) still's place in plan.stills's numbering
};

// A cue's stills from every camera, handed to the saver; the cue for the page.
Result<ReviewCue> render_cue_stills(StillsRun& run, std::size_t i, ProgressBar& bar) {
    const Show& show = run.plan.opened.show;
    const Cue& cue = run.plan.opened.list.cues[i];
    const std::string number = cue.number.text();
    const StillState still = still_state(show, run.plan.opened.list, i, run.options.at_phase);
    const gl::FrameSettings settings{.size = run.options.size,
                                     .look = run.options.look,
                                     .atmosphere = drawn_atmosphere(still.atmosphere, run.options.haze),
                                     .samples = run.options.samples};
    ReviewCue review;
    review.cue = cue;
    review.cue.fixtures.clear();  // the page shows the resulting state, not what was recorded
    review.fixtures = review_fixtures(show, still.states, still.held);
    const std::vector<std::size_t>& cameras = run.plan.cameras;
    for (const std::size_t c : cameras) {
        if (run.stop.requested()) break;
        const int place = run.next++;
        if (place < run.plan.stills.first || place >= run.plan.stills.end) continue;
        const Camera& camera = show.venue.cameras[c];
        bar.show(run.rendered, "cue " + number + " " + camera.name);
        if (auto drawn = run.headless.renderer.render(show, still.spots, camera, settings, run.target.framebuffer());
            !drawn)
            return std::unexpected(drawn.error());
        DisplayImage image = run.target.read_display();
        const std::string file = still_file(number, camera.name);
        const std::string camera_part = cameras.size() > 1 ? " " + camera.name : "";
        run.done.cells.push_back(
            {thumbnail(image), number + camera_part + (cue.label.empty() ? "" : "  " + cue.label)});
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
    ProgressBar bar("stills", std::size_t(plan.stills.size()));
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
    std::string title =
        page.show + "  " + std::to_string(page.cues.size()) + (page.cues.size() == 1 ? " cue" : " cues");
    if (page.cues.size() < page.asked) title += " (stopped: " + std::to_string(page.asked) + " asked)";
    const int columns = camera_count > 1 ? int(camera_count) : 4;
    const Image sheet = contact_sheet(title, cells, columns);
    return io::save_image(options.out / "contact-sheet.png", sheet);
}

}  // namespace

int run_stills(const StillsOptions& options) {
    const auto plan = plan_stills(options);
    if (!plan) return failure(plan.error().message);
    print_import_losses(plan->opened.show, options.verbose);
    auto headless = start_renderer(plan->opened.show);
    if (!headless) return failure(headless.error().message);
    if (auto made = make_out_folder(options.out); !made) return failure(made.error().message);

    ReviewPage page = page_header(options, *plan);
    StopOnSignal stop;
    const auto done = render_stills(options, *plan, *headless, page, stop);
    if (!done) return failure(done.error().message);
    // A shard's stills are a part: the page and the sheet are the whole run's.
    if (options.shard.empty())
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
    if (!options.shard.empty()) {
        std::cout << options.out.string() << ": " << done->written << " stills, " << plan->stills.first << "-"
                  << plan->stills.end - 1 << " of " << total << " (shard " << options.shard
                  << "; no index.html or contact sheet)\n";
        return EXIT_SUCCESS;
    }
    std::cout << options.out.string() << ": " << done->written << " stills (" << plan->cues.size()
              << (plan->cues.size() == 1 ? " cue" : " cues") << " x " << plan->cameras.size()
              << (plan->cameras.size() == 1 ? " camera" : " cameras") << "), index.html, contact-sheet.png\n";
    return EXIT_SUCCESS;
}

}  // namespace previs::app
