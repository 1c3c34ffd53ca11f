// The path rule: a file previs reads from outside (a fixture library's .qxf, a venue, a type file,
// a mesh) names other files only inside a folder it is given, so that opening it can never make
// previs read, draw or quote a file elsewhere (docs/exchange-formats.md, "The path rule"). Inside
// an archive (GDTF, MVR) names are members, looked up in the archive and never on disk.
#pragma once

#include <expected>
#include <filesystem>
#include <string>
#include <string_view>

namespace previs::io {

// The file `name` (as a file gives it) stands for inside `folder`: folder / name, lexically
// normal; or why it is refused, as a phrase naming it and `what` (the folder as a message says
// it, "the type file's folder"): an absolute path, a name whose ".." leads out of the folder, a
// link (of the folder's own or on the way) that leads out of it, an empty name or a NUL in one.
std::expected<std::filesystem::path, std::string> resolve_inside(const std::filesystem::path& folder,
                                                                 std::string_view name, std::string_view what);

// Whether `path` (as a library builds it: a glTF's buffer beside it) lies inside `folder`, once
// ".." and links are resolved in both. Neither need exist.
bool is_inside(const std::filesystem::path& folder, const std::filesystem::path& path);

}  // namespace previs::io
