// `previs stills`: per chosen cue and camera the still at the cue's end state (a show without a
// cue list: the show's look, one still per camera), index.html and a contact sheet, all
// deterministic (`previs bench --stills`, how many such stills a second, is previs::bench's
// run_stills).
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "failure.hpp"
#include "commands.hpp"
#include "cue_render.hpp"
#include "previs/core/frame_step.hpp"
#include "previs/io/contact_sheet.hpp"
#include "previs/io/frame_sequence.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/image_saver.hpp"
#include "previs/io/review_page.hpp"
#include "previs/io/session_files.hpp"
#include "previs/io/stills_plan.hpp"

namespace previs::app {

using io::look_still_file, io::make_out_folder, io::page_header, io::plan_stills, io::review_fixtures, io::still_file,
    io::thumbnail, io::write_review, io::ReviewCue, io::ReviewPage, io::SheetCell, io::StillsPlan;

namespace {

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

// What one row of stills shows: a cue's end state, or the show's look.
struct StillSubject {
    StillState still;
    ReviewCue review;  // its entry on the page, without stills yet
    std::string name;  // "cue 5", "look": the progress bar's
    std::string tag;   // "5", "look": the contact sheet's
};

StillSubject cue_subject(const StillsPlan& plan, std::size_t i, double at_phase) {
    const Cue& cue = plan.opened.list.cues[i];
    StillSubject subject{still_state(plan.opened.show, plan.opened.list, i, at_phase),
                         {},
                         "cue " + cue.number.text(),
                         cue.number.text()};
    subject.review.cue = cue;
    subject.review.cue.fixtures.clear();  // the page shows the resulting state, not what was recorded
    return subject;
}

// The show's look as `render` draws it: no cue, nothing on stage but the show.
StillSubject look_subject(const Show& show) {
    Frame frame = FrameStep::at(show, {}, {}, 0.0);
    StillSubject subject{{std::move(frame.states), {}, std::move(frame.spots), frame.atmosphere}, {}, "look", "look"};
    subject.review.look = true;
    return subject;
}

std::string still_file_of(const ReviewCue& entry, const std::string& camera) {
    return entry.look ? look_still_file(camera) : still_file(entry.cue.number.text(), camera);
}

// A subject's stills from every camera, handed to the saver; its entry for the page.
Result<ReviewCue> render_subject_stills(StillsRun& run, StillSubject subject, ProgressBar& bar) {
    const Show& show = run.plan.opened.show;
    const StillState& still = subject.still;
    const gl::FrameSettings settings{.size = run.options.size,
                                     .look = run.options.look,
                                     .atmosphere = drawn_atmosphere(still.atmosphere, run.options.haze),
                                     .samples = run.options.samples};
    ReviewCue review = std::move(subject.review);
    review.fixtures = review_fixtures(show, still.states, still.held);
    const std::vector<std::size_t>& cameras = run.plan.cameras;
    for (const std::size_t c : cameras) {
        if (run.stop.requested()) break;
        const int place = run.next++;
        if (place < run.plan.stills.first || place >= run.plan.stills.end) continue;
        const Camera& camera = show.camera(c);
        bar.show(run.rendered, subject.name + " " + camera.name);
        if (auto drawn = run.headless.renderer.render(show, still.spots, camera, settings, run.target.framebuffer());
            !drawn)
            return std::unexpected(drawn.error());
        DisplayImage image = run.target.read_display();
        const std::string file = still_file_of(review, camera.name);
        const std::string camera_part = cameras.size() > 1 ? " " + camera.name : "";
        const std::string& label = review.cue.label;
        run.done.cells.push_back({thumbnail(image), subject.tag + camera_part + (label.empty() ? "" : "  " + label)});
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
    const auto render = [&](StillSubject subject) -> Result<void> {
        auto review = render_subject_stills(run, std::move(subject), bar);
        if (!review) return std::unexpected(review.error());
        if (!review->stills.empty()) page.cues.push_back(std::move(*review));
        return {};
    };
    if (plan.look()) {
        if (auto rendered = render(look_subject(plan.opened.show)); !rendered) {
            bar.clear();
            return write_failed(rendered.error());
        }
    }
    for (const std::size_t i : plan.cues) {
        if (stop.requested()) break;
        if (auto rendered = render(cue_subject(plan, i, options.at_phase)); !rendered) {
            bar.clear();
            return write_failed(rendered.error());
        }
    }
    if (auto finished = run.saver.finish(); !finished) {
        bar.clear();
        return write_failed(finished.error());
    }
    run.done.written = run.saver.saved();
    return std::move(run.done);
}

}  // namespace

int run_stills(const StillsOptions& options) {
    auto started = gl::start_renderer_while([&] { return plan_stills(options); });
    const auto& plan = started.first;
    if (!plan) return failure(plan.error().message);
    print_import_losses(plan->opened.show, options.verbose);
    auto& headless = started.second;
    if (!headless) return failure(headless.error().message);
    headless->renderer.load(plan->opened.show);
    if (auto made = make_out_folder(options.out); !made) return failure(made.error().message);

    ReviewPage page = page_header(options, *plan);
    StopOnSignal stop;
    const auto done = render_stills(options, *plan, *headless, page, stop);
    if (!done) return failure(done.error().message);
    // A shard's stills are a part: the page and the sheet are the whole run's.
    if (options.shard.empty())
        if (auto written = write_review(options.out, page, done->cells, plan->cameras.size()); !written)
            return failure(written.error().message);

    const std::size_t total = (plan->look() ? 1 : plan->cues.size()) * plan->cameras.size();
    if (stop.requested()) {
        std::cerr << "previs: interrupted: " << done->written << " of " << total << " stills written to "
                  << options.out.string()
                  << (page.cues.empty() ? "; index.html and contact-sheet.png were not written"
                                        : "; index.html and contact-sheet.png show those")
                  << "\n";
        return stop.exit_code();
    }
    std::cout << io::describe_stills(options, *plan, done->written) << "\n";
    return EXIT_SUCCESS;
}

}  // namespace previs::app
