#include "previs/io/show_save_as.hpp"

#include <fstream>
#include <iterator>
#include <system_error>
#include <vector>

#include "input.hpp"
#include "previs/io/atomic_file.hpp"
#include "previs/io/cue_file.hpp"
#include "previs/io/fixture_library.hpp"
#include "previs/io/show_file.hpp"

namespace previs::io {

namespace {

// The folders `dir` would need created, outermost first.
std::vector<std::filesystem::path> missing_folders(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> missing;
    std::error_code ec;
    for (std::filesystem::path d = std::filesystem::absolute(dir, ec); !d.empty() && !std::filesystem::exists(d, ec);
         d = d.parent_path()) {
        missing.insert(missing.begin(), d);
        if (d == d.parent_path()) break;
    }
    return missing;
}

// Both files to temporaries, then renamed into place: the cue list first, so that a show file
// that is there has its list; if the show's rename then fails, the cue file goes back to what it
// was. The temporaries are gone when this returns.
Result<void> write_show_and_cues(const Show& show, const std::filesystem::path& show_file, const CueList& cues) {
    PREVIS_TRY(show_temporary, TemporaryFile::create(show_file, "cannot save"));
    PREVIS_TRY(cues_temporary, TemporaryFile::create(show.cues, "cannot save"));
    PREVIS_CHECK(show_temporary.write(show_to_json(show, show_file)));
    PREVIS_CHECK(cues_temporary.write(cues_to_json(cues, show.rig)));
    std::error_code ec;
    const bool had_cues = std::filesystem::is_regular_file(show.cues, ec);
    std::string old_cues;
    if (had_cues) {
        std::ifstream in(show.cues, std::ios::binary);
        old_cues.assign(std::istreambuf_iterator<char>(in), {});
        if (in.bad()) return fail(path_text(show.cues) + ": cannot save: read the file it replaces");
    }
    PREVIS_CHECK(cues_temporary.commit());
    if (auto committed = show_temporary.commit(); !committed) {
        if (had_cues) (void)write_file_atomic(show.cues, old_cues);
        else std::filesystem::remove(show.cues, ec);
        return committed;
    }
    return {};
}

}  // namespace

Show with_absolute_names(Show show, const std::filesystem::path& show_file) {
    const std::filesystem::path dir = show_file.parent_path();
    const auto absolute = [&](const std::string& name) {
        return std::filesystem::absolute(dir / name).lexically_normal().string();
    };
    if (!show.venue_file.empty()) show.venue_file = absolute(show.venue_file);
    for (TypeRef& t : show.type_refs)
        if (!is_named_type(t.file)) t.file = absolute(t.file);
    return show;
}

Result<std::filesystem::path> save_show_as(const Show& show, const std::filesystem::path& show_file,
                                           const CueList& cues, const std::filesystem::path& new_show_file) {
    if (new_show_file.extension() != ".json")
        return fail("save as: " + path_text(new_show_file) + " is not named .json (a show file)");
    Show named = with_absolute_names(show, show_file);
    named.cues = new_show_file.parent_path() / (new_show_file.stem().string() + ".cues.json");
    const std::vector<std::filesystem::path> created = missing_folders(new_show_file.parent_path());
    // Folders this save made, gone again when it fails (innermost first; only while empty).
    const auto undo_folders = [&] {
        std::error_code ec;
        for (auto it = created.rbegin(); it != created.rend(); ++it) std::filesystem::remove(*it, ec);
    };
    if (!created.empty()) {
        std::error_code ec;
        if (std::filesystem::create_directories(new_show_file.parent_path(), ec); ec) {
            undo_folders();
            return fail(path_text(new_show_file) + ": cannot save: create the folder: " + ec.message());
        }
    }
    if (auto written = write_show_and_cues(named, new_show_file, cues); !written) {
        undo_folders();
        return std::unexpected(written.error());
    }
    return named.cues;
}

}  // namespace previs::io
