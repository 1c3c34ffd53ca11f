#include "previs/io/stills_plan.hpp"

#include <algorithm>
#include <string>

#include "previs/io/atomic_file.hpp"
#include "previs/io/image_file.hpp"
#include "previs/io/session_files.hpp"

namespace previs::io {

namespace {

// The cameras asked for, each once, in the order given (none: every camera of the show, the
// venue's then the saved ones).
Result<std::vector<std::size_t>> choose_cameras(const Show& show, const StillsRequest& options) {
    std::vector<std::size_t> cameras;
    if (options.cameras.empty()) {
        for (std::size_t c = 0; c < show.camera_count(); ++c) cameras.push_back(c);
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

// The cues chosen; none for a show without a cue list, which --cues cannot choose from.
Result<std::vector<std::size_t>> chosen_cues(const StillsRequest& options, const CueShow& opened) {
    if (!opened.cue_file.empty()) return choose_cues(opened.list, opened.cue_file, options.cues);
    if (options.cues.empty()) return std::vector<std::size_t>{};
    return fail("--cues: " + options.show.string() + " has no cue file (" +
                cue_file_of(opened.show, options.show, {}).string() +
                " does not exist): its stills are the show's look; give a cue list with --cue-file FILE");
}

}  // namespace

Result<StillsPlan> plan_stills(const StillsRequest& options) {
    auto opened = open_show_for_stills(options.show, options.cue_file, "--cue-file", options.ev);
    if (!opened) return std::unexpected(opened.error());
    auto cues = chosen_cues(options, *opened);
    if (!cues) return std::unexpected(cues.error());
    auto cameras = choose_cameras(opened->show, options);
    if (!cameras) return std::unexpected(cameras.error());
    const std::size_t rows = opened->cue_file.empty() ? 1 : cues->size();  // the look is one row
    const int total = int(rows * cameras->size());
    auto stills = options.shard.empty() ? Result<FrameRange>(FrameRange{0, total}) : shard_range(options.shard, total);
    if (!stills) return fail("--shard: " + stills.error().message);
    return StillsPlan{std::move(*opened), std::move(*cues), std::move(*cameras), *stills};
}

ReviewPage page_header(const StillsRequest& options, const StillsPlan& plan) {
    // Names as the designer knows them ("demo/show.json"), not where this machine keeps them, so
    // the page and the sheet are the same wherever they are made.
    const auto short_name = [](const std::filesystem::path& p) {
        return (p.parent_path().filename() / p.filename()).string();
    };
    ReviewPage page;
    page.show = short_name(options.show);
    page.cue_file = short_name(plan.opened.cue_file);
    page.size = options.size;
    for (std::size_t c : plan.cameras) page.cameras.push_back(plan.opened.show.camera(c).name);
    page.asked = plan.look() ? 1 : plan.cues.size();
    return page;
}

Result<void> write_review(const std::filesystem::path& out, const ReviewPage& page, const std::vector<SheetCell>& cells,
                          std::size_t camera_count) {
    if (page.cues.empty()) return {};
    if (auto saved = write_file_atomic(out / "index.html", review_page_html(page)); !saved) return saved;
    std::string title = page.cue_file.empty() ? page.show + "  the show's look"
                                              : page.show + "  " + std::to_string(page.cues.size()) +
                                                    (page.cues.size() == 1 ? " cue" : " cues");
    if (page.cues.size() < page.asked) title += " (stopped: " + std::to_string(page.asked) + " asked)";
    const int columns = camera_count > 1 ? int(camera_count) : 4;
    const Image sheet = contact_sheet(title, cells, columns);
    return save_image(out / "contact-sheet.png", sheet);
}

std::string describe_stills(const StillsRequest& options, const StillsPlan& plan, std::size_t written) {
    const std::size_t total = (plan.look() ? 1 : plan.cues.size()) * plan.cameras.size();
    const std::string head = options.out.string() + ": " + std::to_string(written) + " stills";
    if (!options.shard.empty())
        return head + ", " + std::to_string(plan.stills.first) + "-" + std::to_string(plan.stills.end - 1) + " of " +
               std::to_string(total) + " (shard " + options.shard + "; no index.html or contact sheet)";
    const std::string rows = plan.look()
                                 ? std::string("the show's look")
                                 : std::to_string(plan.cues.size()) + (plan.cues.size() == 1 ? " cue" : " cues");
    return head + " (" + rows + " x " + std::to_string(plan.cameras.size()) +
           (plan.cameras.size() == 1 ? " camera" : " cameras") + "), index.html, contact-sheet.png";
}

}  // namespace previs::io
