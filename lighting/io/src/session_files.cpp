#include "previs/io/session_files.hpp"

#include "previs/io/cue_file.hpp"
#include "previs/io/mvr_file.hpp"
#include "previs/io/show_file.hpp"

namespace previs::io {

std::filesystem::path cue_file_of(const Show& show, const std::filesystem::path& show_file,
                                  const std::filesystem::path& option) {
    if (!option.empty()) return option;
    if (!show.cues.empty()) return show.cues;
    return show_file.parent_path() / (show_file.stem().string() + ".cues.json");
}

std::filesystem::path show_file_for(const std::filesystem::path& file) {
    if (!is_mvr_file(file)) return file;
    const std::string stem = file.stem().string();
    std::filesystem::path json = file.parent_path() / (stem + ".json");
    std::error_code ec;
    for (int n = 2; std::filesystem::exists(json, ec); ++n)
        json = file.parent_path() / (stem + " " + std::to_string(n) + ".json");
    return json;
}

Result<void> SessionFiles::save_show(const Show& show) {
    if (auto saved = io::save_show(show_file_, show); !saved) return saved;
    return discard_autosave(show_file_);
}

Result<void> SessionFiles::autosave_show(const Show& show) { return io::autosave_show(show_file_, show); }

Result<void> SessionFiles::save_cues(const CueList& cues, const Rig& rig) {
    if (auto saved = io::save_cues(cue_file_, cues, rig); !saved) return saved;
    return discard_autosave(cue_file_);
}

Result<void> SessionFiles::autosave_cues(const CueList& cues, const Rig& rig) {
    return io::autosave_cues(cue_file_, cues, rig);
}

Result<OpenedShow> open_show(const std::filesystem::path& file, const std::filesystem::path& cue_option,
                             bool gobo_library) {
    std::vector<std::string> notes;
    auto show = is_mvr_file(file) ? load_mvr_show(file, default_gobo_dir(), &notes) : load_show(file);
    if (!show) return std::unexpected(show.error());
    if (gobo_library)
        if (auto library = add_gobo_library(*show); !library) return std::unexpected(library.error());
    const std::filesystem::path cue_file = cue_file_of(*show, file, cue_option);
    CueList cues;
    if (std::filesystem::exists(cue_file)) {
        auto list = load_cues(cue_file, show->rig, show->presets);
        if (!list) return std::unexpected(list.error());
        cues = std::move(*list);
    } else if (!cue_option.empty()) {
        return fail(cue_option.string() + ": no such file");
    }
    SessionFiles files(show_file_for(file), cue_file);
    return OpenedShow{std::move(*show), std::move(cues), std::move(files), std::move(notes)};
}

}  // namespace previs::io
