// The prompt a newer autosave gets at start (a modal): recover it or discard it. Shared by the
// show and the cue list, which differ only in what recovering reads.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace previs::app {

// The modal `title` offering `*autosave` (of `what`: "the show") in place of `file`, while
// `autosave` is set. Either choice ends the offer (resets `autosave`); discarding removes the
// autosave (a failure goes into `message`). Returns the autosave when the designer chose to
// recover it, for the caller to read.
std::optional<std::filesystem::path> recovery_prompt(const char* title, const char* what,
                                                     const std::filesystem::path& file,
                                                     std::optional<std::filesystem::path>& autosave,
                                                     std::string& message);

}  // namespace previs::app
