#include "inside_folder.hpp"

#include <algorithm>
#include <system_error>

#include "input.hpp"

namespace previs::io {

namespace {

// A name as a message quotes it: up to a NUL, which would end it on a terminal too.
std::string quoted(std::string_view name) { return "\"" + excerpt(name.substr(0, name.find('\0')), 240) + "\""; }

// `path` made absolute, with its links and ".." resolved as far as it exists (the rest
// lexically); empty where the file system cannot say.
std::filesystem::path resolved(const std::filesystem::path& path) {
    std::error_code ec;
    const std::filesystem::path absolute = std::filesystem::absolute(path.empty() ? "." : path, ec);
    if (ec) return {};
    std::filesystem::path out = std::filesystem::weakly_canonical(absolute, ec);
    return ec ? std::filesystem::path() : out;
}

}  // namespace

bool is_inside(const std::filesystem::path& folder, const std::filesystem::path& path) {
    const std::filesystem::path root = resolved(folder), file = resolved(path);
    if (root.empty() || file.empty()) return false;
    // Component by component: "/a/bc" is not inside "/a/b".
    return std::mismatch(root.begin(), root.end(), file.begin(), file.end()).first == root.end();
}

std::expected<std::filesystem::path, std::string> resolve_inside(const std::filesystem::path& folder,
                                                                 std::string_view name, std::string_view what) {
    if (name.empty()) return std::unexpected("an empty name names no file in " + std::string(what));
    // The system would read the name only up to the NUL: what is opened is not what was checked.
    if (name.find('\0') != std::string_view::npos) return std::unexpected(quoted(name) + " holds a NUL character");
    const std::filesystem::path given(name);
    if (given.is_absolute())
        return std::unexpected(quoted(name) + " is an absolute path: files are named relative to " + std::string(what) +
                               ", inside it");
    const std::filesystem::path normal = given.lexically_normal();
    if (!normal.empty() && *normal.begin() == "..")
        return std::unexpected(quoted(name) + " leads out of " + std::string(what));
    const std::filesystem::path file = (folder.empty() ? normal : folder / normal).lexically_normal();
    if (!is_inside(folder, file))
        return std::unexpected(quoted(name) + " is a link that leads out of " + std::string(what));
    return file;
}

}  // namespace previs::io
