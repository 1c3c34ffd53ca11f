#include "previs/core/text.hpp"
#include "previs/io/cue_show.hpp"

#include <algorithm>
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

namespace {

// The show with its exposure as asked; without_cue_file: a show that has no cue file (and was
// given none) opens with no list.
Result<CueShow> open_show_and_list(const std::filesystem::path& show_file, const std::filesystem::path& cue_option,
                                   std::string_view option_name, std::optional<float> ev, bool without_cue_file) {
    auto show = load_show(show_file);
    if (!show) return std::unexpected(show.error());
    if (ev) show->exposure_ev100 = *ev;
    std::error_code ec;
    if (without_cue_file && cue_option.empty() &&
        !std::filesystem::is_regular_file(cue_file_of(*show, show_file, cue_option), ec))
        return CueShow{std::move(*show), {}, {}};
    auto file = existing_cue_file(*show, show_file, cue_option, option_name);
    if (!file) return std::unexpected(file.error());
    auto list = load_cues(*file, show->rig, show->presets);
    if (!list) return std::unexpected(list.error());
    if (list->cues.empty()) return fail(file->string() + ": the cue list has no cues");
    return CueShow{std::move(*show), std::move(*file), std::move(*list)};
}

}  // namespace

Result<CueShow> open_cue_show(const std::filesystem::path& show_file, const std::filesystem::path& cue_option,
                              std::string_view option_name, std::optional<float> ev) {
    return open_show_and_list(show_file, cue_option, option_name, ev, false);
}

Result<CueShow> open_show_for_stills(const std::filesystem::path& show_file, const std::filesystem::path& cue_option,
                                     std::string_view option_name, std::optional<float> ev) {
    return open_show_and_list(show_file, cue_option, option_name, ev, true);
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
        return fail(std::string(what) + ": " + in_quotes(number) + " is not a cue number (such as 1, 1.5 or 12.125)");
    if (const auto found = list.find(*parsed)) return *found;
    return fail(std::string(what) + ": no cue " + parsed->text() + " in " + cue_file.string() +
                " (cues: " + cue_numbers(list) + ")");
}

std::string camera_names(const Show& show) {
    std::string names;
    for (const Camera& c : show.cameras()) names += (names.empty() ? "" : ", ") + c.name;
    return names;
}

Result<std::size_t> camera_index(const Show& show, const std::filesystem::path& show_file, const std::string& name) {
    if (show.camera_count() == 0) return fail(show_file.string() + ": the venue has no cameras");
    if (name.empty()) return 0;
    if (const auto found = show.find_camera(name)) return *found;
    return fail(show_file.string() + ": unknown camera " + in_quotes(name) + " (cameras: " + camera_names(show) + ")");
}

namespace {

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string_view::npos) return {};
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

}  // namespace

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
        if (item.empty()) return fail("--cues: an empty entry in " + in_quotes(text));
        const std::size_t dash = item.find('-');
        const auto first = cue_index(list, cue_file, "--cues", trim(item.substr(0, dash)));
        if (!first) return std::unexpected(first.error());
        std::size_t last = *first;
        if (dash != std::string_view::npos) {
            const auto to = cue_index(list, cue_file, "--cues", trim(item.substr(dash + 1)));
            if (!to) return std::unexpected(to.error());
            if (*to < *first)
                return fail("--cues: " + in_quotes(item) + " runs backwards (cue " + list.cues[*first].number.text() +
                            " comes after cue " + list.cues[*to].number.text() + ")");
            last = *to;
        }
        for (std::size_t i = *first; i <= last; ++i) chosen[i] = true;
    }
    std::vector<std::size_t> cues;
    for (std::size_t i = 0; i < chosen.size(); ++i)
        if (chosen[i]) cues.push_back(i);
    return cues;
}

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

std::string look_still_file(std::string_view camera) { return "look-" + file_part(camera) + ".png"; }

Result<void> check_distinct_files(const Show& show, const std::filesystem::path& show_file,
                                  const std::vector<std::size_t>& cameras) {
    for (std::size_t a = 0; a < cameras.size(); ++a)
        for (std::size_t b = a + 1; b < cameras.size(); ++b) {
            const std::string& first = show.camera(cameras[a]).name;
            const std::string& second = show.camera(cameras[b]).name;
            if (file_part(first) == file_part(second))
                return fail(show_file.string() + ": cameras " + in_quotes(first) + " and " + in_quotes(second) +
                            " would write the same files (" + still_file("N", first) + "); rename one");
        }
    return {};
}

}  // namespace previs::io
