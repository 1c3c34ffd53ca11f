#include "previs/io/cue_show.hpp"

#include <system_error>

#include "previs/io/cue_file.hpp"
#include "previs/io/session_files.hpp"
#include "previs/io/show_file.hpp"

namespace previs::io {

Result<std::filesystem::path> existing_cue_file(const Show& show, const std::filesystem::path& show_file,
                                                const std::filesystem::path& option, std::string_view option_name) {
    const std::filesystem::path file = cue_file_of(show, show_file, option);
    std::error_code ec;
    if (std::filesystem::is_regular_file(file, ec)) return file;
    if (!option.empty()) return fail(std::string(option_name) + ": " + file.string() + ": no such file");
    const std::string missing =
        show_file.string() + ": the show has no cue file (" + file.string() + " does not exist)";
    return fail(option_name.empty() ? missing : missing + "; give one with " + std::string(option_name) + " FILE");
}

Result<CueShow> open_cue_show(const std::filesystem::path& show_file, const std::filesystem::path& cue_option,
                              std::string_view option_name, std::optional<float> ev) {
    auto show = load_show(show_file);
    if (!show) return std::unexpected(show.error());
    if (ev) show->exposure_ev100 = *ev;
    auto file = existing_cue_file(*show, show_file, cue_option, option_name);
    if (!file) return std::unexpected(file.error());
    auto list = load_cues(*file, show->rig);
    if (!list) return std::unexpected(list.error());
    if (list->cues.empty()) return fail(file->string() + ": the cue list has no cues");
    return CueShow{std::move(*show), std::move(*file), std::move(*list)};
}

std::string cue_numbers(const CueList& list) {
    constexpr std::size_t shown = 12;
    std::string text;
    for (std::size_t i = 0; i < list.cues.size() && i < shown; ++i)
        text += (i ? ", " : "") + list.cues[i].number.text();
    if (list.cues.size() > shown)
        text += ", ... " + list.cues.back().number.text() + ", " + std::to_string(list.cues.size()) + " in all";
    return text;
}

Result<std::size_t> cue_index(const CueList& list, const std::filesystem::path& cue_file, std::string_view what,
                              std::string_view number) {
    const auto parsed = CueNumber::parse(number);
    if (!parsed)
        return fail(std::string(what) + ": \"" + std::string(number) +
                    "\" is not a cue number (such as 1, 1.5 or 12.125)");
    if (const auto found = list.find(*parsed)) return *found;
    return fail(std::string(what) + ": no cue " + parsed->text() + " in " + cue_file.string() +
                " (cues: " + cue_numbers(list) + ")");
}

std::string camera_names(const Show& show) {
    std::string names;
    for (const Camera& c : show.venue.cameras) names += (names.empty() ? "" : ", ") + c.name;
    return names;
}

Result<std::size_t> camera_index(const Show& show, const std::filesystem::path& show_file, const std::string& name) {
    if (show.venue.cameras.empty()) return fail(show_file.string() + ": the venue has no cameras");
    if (name.empty()) return 0;
    if (const auto found = show.find_camera(name)) return *found;
    return fail(show_file.string() + ": unknown camera \"" + name + "\" (cameras: " + camera_names(show) + ")");
}

}  // namespace previs::io
