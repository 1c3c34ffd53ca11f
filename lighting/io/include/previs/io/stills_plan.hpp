// What `previs stills` is asked for and the plan checked from it before any GL work: the show and
// its list, the cues and cameras chosen and the part a --shard renders; the review page's header
// and, once the stills are rendered, the page and the contact sheet written into --out.
// app/stills_command.cpp renders the stills; every refusal here is one line naming the option.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "previs/core/result.hpp"
#include "previs/io/contact_sheet.hpp"
#include "previs/io/cue_show.hpp"
#include "previs/io/frame_sequence.hpp"
#include "previs/io/review_page.hpp"

namespace previs::io {

struct StillsRequest {
    std::filesystem::path show;
    std::filesystem::path cue_file;  // empty: the show's own
    std::filesystem::path out;
    std::string cues;                  // cue numbers, "1, 2.5, 4-6"; empty: all
    std::vector<std::string> cameras;  // empty: every camera of the show
    glm::ivec2 size{1280, 720};
    std::optional<float> ev;  // --ev: the exposure (EV100) instead of the show's
    std::string shard;        // --shard K/N: the K-th of N chunks of the (cue, camera) stills, no page
};

struct StillsPlan {
    CueShow opened;
    std::vector<std::size_t> cues;  // none: the show has no cue list, its look is the one still a camera
    std::vector<std::size_t> cameras;
    FrameRange stills;  // of the cues (or the look) x cameras, cue by cue: --shard's part, else all

    bool look() const { return opened.cue_file.empty(); }
};

Result<StillsPlan> plan_stills(const StillsRequest& request);

// The review page before any still: the show, the cue file, the size and the cameras.
ReviewPage page_header(const StillsRequest& request, const StillsPlan& plan);

// index.html and contact-sheet.png for what was done, interrupted or not: a stopped run still
// leaves a consistent, reviewable folder (the page says it is partial). Nothing when no cue was
// rendered.
Result<void> write_review(const std::filesystem::path& out, const ReviewPage& page, const std::vector<SheetCell>& cells,
                          std::size_t camera_count);

// A finished run's last line: "out: 30 stills (10 cues x 3 cameras), index.html,
// contact-sheet.png", or for a shard "out: 8 stills, 8-15 of 30 (shard 1/4; no index.html or
// contact sheet)".
std::string describe_stills(const StillsRequest& request, const StillsPlan& plan, std::size_t written);

}  // namespace previs::io
