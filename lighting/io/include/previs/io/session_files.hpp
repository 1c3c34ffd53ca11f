// The files a show session lives in: the show file and its cue list, opened together, saved and
// autosaved atomically (the session's SessionStore), with the autosaves offered for recovery.
// An MVR opens as a show that saves as a show file beside it, never over the MVR.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "previs/core/cue.hpp"
#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/core/show_session.hpp"

namespace previs::io {

// The cue file a command works on: `option` if given, else the show's "cues", else
// SHOW_STEM.cues.json beside the show file (created by the window's first save).
std::filesystem::path cue_file_of(const Show& show, const std::filesystem::path& show_file,
                                  const std::filesystem::path& option);

// The show file a show opened from `file` saves to: `file` itself, or for an MVR the first of
// SCENE.json, SCENE 2.json... that is free beside it.
std::filesystem::path show_file_for(const std::filesystem::path& file);

class SessionFiles final : public SessionStore {
public:
    SessionFiles(std::filesystem::path show_file, std::filesystem::path cue_file)
        : show_file_(std::move(show_file)), cue_file_(std::move(cue_file)) {}

    const std::filesystem::path& show_file() const { return show_file_; }
    const std::filesystem::path& cue_file() const { return cue_file_; }

    Result<void> save_show(const Show& show) override;
    Result<void> autosave_show(const Show& show) override;
    Result<void> save_cues(const CueList& cues, const Rig& rig) override;
    Result<void> autosave_cues(const CueList& cues, const Rig& rig) override;

private:
    std::filesystem::path show_file_;
    std::filesystem::path cue_file_;
};

// A show opened for a session: the show (an .mvr as a show, with what it holds that previs does
// not take in `notes`), with the gobo library when asked for, its cue list when its file exists
// (a cue file given as `cue_option` must exist), and the files it saves to.
struct OpenedShow {
    Show show;
    CueList cues;
    SessionFiles files;
    std::vector<std::string> notes;
};
Result<OpenedShow> open_show(const std::filesystem::path& file, const std::filesystem::path& cue_option,
                             bool gobo_library);

}  // namespace previs::io
