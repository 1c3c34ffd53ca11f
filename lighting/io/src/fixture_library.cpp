#include "previs/io/fixture_library.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>
#include <tuple>

#include "input.hpp"
#include "previs/io/fixture_type_file.hpp"
#include "previs/io/gobo_file.hpp"
#include "previs/io/qxf_file.hpp"

namespace previs::io {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// The show's name for a new type: the file's stem, with " 2", " 3"... if the show uses it already.
std::string type_ref_name(const Show& show, const std::string& file) {
    const std::string stem = std::filesystem::path(file).stem().string();
    const auto taken = [&](const std::string& name) {
        return std::any_of(show.type_refs.begin(), show.type_refs.end(),
                           [&](const TypeRef& r) { return r.name == name; });
    };
    std::string name = stem;
    for (int n = 2; taken(name); ++n) name = stem + " " + std::to_string(n);
    return name;
}

}  // namespace

Result<std::vector<KnownType>> builtin_fixture_types(const std::filesystem::path& gobo_dir) {
    const std::filesystem::path dir = builtin_profile_dir();
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
        if (entry.path().extension() == ".json") files.push_back(entry.path());
    if (ec) return fail(path_text(dir) + ": cannot list fixture types: " + ec.message());
    std::vector<KnownType> types;
    for (const auto& file : files) {
        PREVIS_TRY(type, load_fixture_type(file, gobo_dir));
        types.push_back({file.stem().string(), type.manufacturer, type.name});
    }
    std::sort(types.begin(), types.end(), [](const KnownType& a, const KnownType& b) {
        return std::tie(a.manufacturer, a.name, a.file) < std::tie(b.manufacturer, b.name, b.file);
    });
    return types;
}

std::vector<KnownType> library_fixture_types(const std::filesystem::path& dir) {
    // Bounds a folder named by mistake (a home directory, "/"): QLC+'s library is 1,400 files in
    // two levels.
    constexpr std::size_t kMaxEntries = 100000;
    constexpr int kMaxDepth = 4;
    std::vector<KnownType> types;
    std::error_code ec;
    std::size_t seen = 0;
    auto it =
        std::filesystem::recursive_directory_iterator(dir, std::filesystem::directory_options::skip_permission_denied,
                                                      ec);
    for (; !ec && it != std::filesystem::recursive_directory_iterator() && ++seen <= kMaxEntries; it.increment(ec)) {
        if (it.depth() >= kMaxDepth) it.disable_recursion_pending();
        const std::filesystem::path& path = it->path();
        const std::string extension = lower(path.extension().string());
        if ((extension != ".qxf" && extension != ".gdtf") || !it->is_regular_file(ec)) continue;
        KnownType known{std::filesystem::absolute(path, ec).lexically_normal().string(), "", ""};
        if (extension == ".qxf") {
            const QxfHeader header = read_qxf_header(path);
            known.manufacturer = header.manufacturer;
            known.name = header.model;
        } else if (const std::string stem = path.stem().string(); stem.find('@') != std::string::npos) {
            const std::size_t at = stem.find('@'), next = stem.find('@', at + 1);
            known.manufacturer = stem.substr(0, at);
            known.name = stem.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1);
            std::replace(known.manufacturer.begin(), known.manufacturer.end(), '_', ' ');
            std::replace(known.name.begin(), known.name.end(), '_', ' ');
        }
        if (known.manufacturer.empty()) known.manufacturer = path.parent_path().filename().string();
        if (known.name.empty()) known.name = path.stem().string();
        types.push_back(std::move(known));
    }
    std::sort(types.begin(), types.end(), [](const KnownType& a, const KnownType& b) {
        return std::tie(a.manufacturer, a.name, a.file) < std::tie(b.manufacturer, b.name, b.file);
    });
    return types;
}

std::vector<KnownType> qlcplus_fixture_types() {
    std::vector<KnownType> types = library_fixture_types(qlcplus_dir() / "fixtures");
    for (KnownType& t : types) t.file = portable_type_name(t.file, {});
    return types;
}

std::filesystem::path user_fixture_dir(const std::filesystem::path& given) {
    if (!given.empty()) return given;
    if (const char* dir = std::getenv("PREVIS_FIXTURE_DIR")) return dir;
    return {};
}

bool matches(const KnownType& type, std::string_view query) {
    const std::string haystack = lower(type.manufacturer + " " + type.name);
    std::istringstream words{std::string(query)};
    for (std::string word; words >> word;)
        if (haystack.find(lower(word)) == std::string::npos) return false;
    return true;
}

std::filesystem::path fixture_type_path(const std::string& file, const std::filesystem::path& show_dir) {
    if (file.starts_with(kQlcplusName)) return qlcplus_dir() / "fixtures" / file.substr(kQlcplusName.size());
    if (file.find_first_of("/.") != std::string::npos) return show_dir / file;
    return builtin_profile_dir() / (file + ".json");
}

std::filesystem::path relative_to(const std::filesystem::path& path, const std::filesystem::path& folder) {
    const std::filesystem::path from = std::filesystem::absolute(folder.empty() ? "." : folder).lexically_normal();
    const std::filesystem::path relative = std::filesystem::absolute(path).lexically_normal().lexically_relative(from);
    return relative.empty() ? path : relative;
}

namespace {

// `path` (absolute, normal) inside `folder`: the part below it; else empty.
std::filesystem::path below(const std::filesystem::path& path, const std::filesystem::path& folder) {
    std::error_code ec;
    const std::filesystem::path root = std::filesystem::absolute(folder, ec).lexically_normal();
    if (ec) return {};
    const std::filesystem::path part = path.lexically_relative(root);
    if (part.empty() || *part.begin() == "..") return {};
    return part;
}

}  // namespace

bool is_named_type(const std::string& file) {
    return file.starts_with(kQlcplusName) || file.find_first_of("/.") == std::string::npos;
}

std::string portable_type_name(const std::string& file, const std::filesystem::path& show_dir) {
    const std::filesystem::path path(file);
    if (!path.is_absolute()) return file;
    const std::filesystem::path normal = path.lexically_normal();
    if (const auto builtin = below(normal, builtin_profile_dir());
        !builtin.empty() && builtin.parent_path().empty() && builtin.extension() == ".json")
        return builtin.stem().string();
    if (const auto library = below(normal, qlcplus_dir() / "fixtures"); !library.empty())
        return std::string(kQlcplusName) + library.generic_string();
    const std::string relative = relative_to(normal, show_dir).generic_string();
    // A name without a slash or a dot would read as a built-in type's.
    return relative.find_first_of("/.") == std::string::npos ? "./" + relative : relative;
}

Result<std::size_t> add_fixture_type(Show& show, const std::string& file, const std::filesystem::path& show_dir,
                                     const std::filesystem::path& gobo_dir) {
    const std::filesystem::path path = fixture_type_path(file, show_dir);
    // A path by where it is: the same file whichever folder the show is saved in next.
    const std::string name = is_named_type(file) ? file : std::filesystem::absolute(path).lexically_normal().string();
    for (std::size_t t = 0; t < show.type_refs.size(); ++t)
        if (show.type_refs[t].file == file || show.type_refs[t].file == name) return t;
    std::error_code ec;
    if (file.empty() || !std::filesystem::exists(path, ec))
        return fail("unknown fixture type " + in_quotes(file) + " (no file " + path_text(path) + ")");
    PREVIS_TRY(type, load_fixture_type(path, gobo_dir));

    std::vector<Gobo> gobos;
    const auto add_gobo = [&](const std::string& name) -> Result<void> {
        const auto named = [&](const Gobo& g) { return g.name == name; };
        if (show.find_gobo(name) || std::any_of(gobos.begin(), gobos.end(), named)) return {};
        // A type's own image is named by its path (a QLC+ gobo, a JSON type's own file).
        PREVIS_TRY(image, load_gobo_image(gobo_file(name, gobo_dir)));
        gobos.push_back({name, std::move(image)});
        return {};
    };
    PREVIS_CHECK(add_gobo("open"));
    for (const Wheel& wheel : type.gobo_wheels)
        for (const WheelSlot& slot : wheel.slots) {
            const auto named = [&](const Gobo& g) { return g.name == slot.gobo; };
            if (const Gobo* own = type.find_gobo_image(slot.gobo)) {
                if (!show.find_gobo(own->name) && std::none_of(gobos.begin(), gobos.end(), named))
                    gobos.push_back(*own);
            } else if (!slot.gobo.empty()) {
                PREVIS_CHECK(add_gobo(slot.gobo));
            }
        }

    show.type_refs.push_back({type_ref_name(show, file), name});
    show.rig.types.push_back(std::move(type));
    for (Gobo& g : gobos) show.gobos.push_back(std::move(g));
    return show.rig.types.size() - 1;
}

}  // namespace previs::io
