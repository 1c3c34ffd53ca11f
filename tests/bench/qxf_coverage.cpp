// The .qxf importer's coverage (a benchmark, not a test): every fixture definition of QLC+'s
// library (qlcplus_dir()/fixtures, or the folder given) loaded, and a table printed per QLC+
// fixture type (<Type>) of how many load, every rejection counted by its reason, and how many
// loaded files report each kind of loss. Run by hand: build/tests/qxf_coverage [FOLDER]; every
// rejection's message goes to stderr. Given a file, it prints what that file loads to.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "previs/io/fixture_library.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/qxf_file.hpp"

namespace {

// A message without its file and with its numbers and quoted names blanked, so that one reason
// counts once: "FixtureDefinition/Channel/Capability: Min N is above Max N".
std::string reason(const std::string& message, const std::string& file) {
    std::string rest = message.starts_with(file + ": ") ? message.substr(file.size() + 2) : message;
    std::string out;
    int depth = 0;
    for (std::size_t i = 0; i < rest.size(); ++i) {
        const char c = rest[i];
        if (c == '[') ++depth;
        else if (c == ']' && depth > 0) --depth;
        else if (depth > 0) continue;
        else if (c >= '0' && c <= '9') {
            if (out.empty() || out.back() != 'N') out += 'N';
        } else if (c == '"') {
            const std::size_t end = rest.find('"', i + 1);
            out += "\"...\"";
            i = end == std::string::npos ? rest.size() : end;
        } else {
            out += c;
        }
    }
    return out;
}

// "12 channels not modelled: A, B" -> "channel not modelled": a kind counts once whether one or
// several of it (plural words lose their "s"; "capabilities" becomes "capability").
std::string loss_kind(const std::string& line) {
    const std::size_t space = line.find(' '), colon = line.find(": ");
    std::string kind = line.substr(space + 1, colon - space - 1), out, word;
    const auto flush = [&] {
        if (word.ends_with("ies")) word = word.substr(0, word.size() - 3) + "y";
        else if (word.size() > 3 && word.ends_with("s") && !word.ends_with("ss")) word.pop_back();
        out += word;
        word.clear();
    };
    for (char c : kind) {
        if (std::isalpha(static_cast<unsigned char>(c))) {
            word += c;
        } else {
            flush();
            out += c;
        }
    }
    flush();
    return out;
}

}  // namespace

// One file's modes and losses, for looking at what the mapping makes of it.
int describe(const std::filesystem::path& file) {
    const auto type = previs::io::load_fixture_type(file);
    if (!type) {
        std::printf("%s\n", type.error().message.c_str());
        return 1;
    }
    std::printf("%s / %s: pan %g, tilt %g, beam %g-%g deg, %g lm\n", type->manufacturer.c_str(), type->name.c_str(),
                type->pan_range_deg, type->tilt_range_deg, type->zoom_min_deg, type->zoom_max_deg,
                type->luminous_flux_lm);
    for (const auto& mode : type->modes) {
        std::printf("mode %s (%d):", mode.name.c_str(), mode.footprint);
        for (const auto& c : mode.channels)
            std::printf(" %d%s=%s", c.coarse + 1, c.fine ? ("+" + std::to_string(*c.fine + 1)).c_str() : "",
                        std::string(previs::attribute_name(c.attribute)).c_str());
        std::printf("\n");
    }
    if (type->color_wheel) std::printf("colour wheel: %zu slots\n", type->color_wheel->slots.size());
    for (const auto& wheel : type->gobo_wheels)
        std::printf("gobo wheel %s: %zu slots\n", wheel.name.c_str(), wheel.slots.size());
    if (type->prism_wheel) std::printf("prism wheel: %zu slots\n", type->prism_wheel->slots.size());
    for (const auto& line : type->import_losses) std::printf("- %s\n", line.c_str());
    return 0;
}

int main(int argc, char** argv) {
    if (argc > 1 && std::filesystem::is_regular_file(argv[1])) return describe(argv[1]);
    const std::filesystem::path dir =
        argc > 1 ? std::filesystem::path(argv[1]) : previs::io::qlcplus_dir() / "fixtures";
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != decltype(it)();
         it.increment(ec))
        if (it->path().extension() == ".qxf") files.push_back(it->path());
    if (ec || files.empty()) {
        std::fprintf(stderr, "%s: no .qxf files (%s)\n", dir.c_str(), ec ? ec.message().c_str() : "empty");
        return 1;
    }
    std::sort(files.begin(), files.end());

    struct Count {
        int files = 0, loaded = 0;
    };
    std::map<std::string, Count> by_type;
    std::map<std::string, int> rejections, losses;
    std::map<std::string, std::string> labels;  // a loss kind's words
    const auto start = std::chrono::steady_clock::now();
    for (const auto& file : files) {
        const std::string kind = previs::io::read_qxf_header(file).type;
        Count& count = by_type[kind.empty() ? "(none)" : kind];
        ++count.files;
        const auto type = previs::io::load_fixture_type(file);
        if (type) {
            ++count.loaded;
            std::vector<std::string> kinds;
            for (const auto& line : type->import_losses) {
                kinds.push_back(loss_kind(line));
                // Shown as the plural's words where there is one.
                std::string& label = labels[kinds.back()];
                if (label.empty() || !line.starts_with("1 "))
                    label = line.substr(line.find(' ') + 1, line.find(": ") - line.find(' ') - 1);
            }
            std::sort(kinds.begin(), kinds.end());
            kinds.erase(std::unique(kinds.begin(), kinds.end()), kinds.end());
            for (const auto& k : kinds) ++losses[k];
        } else {
            ++rejections[reason(type.error().message, file.string())];
            std::fprintf(stderr, "%s\n", type.error().message.c_str());
        }
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // What the Patch tab does at start: the same folder listed from the files' headers.
    const auto list_start = std::chrono::steady_clock::now();
    const std::size_t listed = previs::io::library_fixture_types(dir).size();
    const double list_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - list_start).count();

    int total = 0, loaded = 0;
    std::printf("| QLC+ type | files | load | %% |\n|---|---:|---:|---:|\n");
    for (const auto& [kind, count] : by_type) {
        std::printf("| %s | %d | %d | %.1f |\n", kind.c_str(), count.files, count.loaded,
                    100.0 * count.loaded / count.files);
        total += count.files;
        loaded += count.loaded;
    }
    std::printf("| all | %d | %d | %.1f |\n\n", total, loaded, 100.0 * loaded / total);
    std::printf("%zu files loaded in %.2f s (%.1f ms a file); listed from their headers in %.0f ms (%zu)\n\n",
                files.size(), seconds, 1000.0 * seconds / files.size(), list_ms, listed);
    std::printf("| rejected because | files |\n|---|---:|\n");
    for (const auto& [why, n] : rejections) std::printf("| %s | %d |\n", why.c_str(), n);
    if (rejections.empty()) std::printf("| (none) | 0 |\n");
    std::vector<std::pair<int, std::string>> sorted;
    for (const auto& [kind, n] : losses) sorted.push_back({n, kind});
    std::sort(sorted.rbegin(), sorted.rend());
    std::printf("\n| loss (loaded files that report it) | files |\n|---|---:|\n");
    for (const auto& [n, kind] : sorted) std::printf("| %s | %d |\n", labels[kind].c_str(), n);
    return 0;
}
