// The fixture types a designer can add to a show, for the window's search box: every built-in
// type (lighting/profiles/), QLC+'s library where it is installed, and the GDTF and QLC+ files of
// a folder the designer names; and loading one into a show together with the gobo images its
// wheels name.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/io/show_file.hpp"

namespace previs::io {

struct KnownType {
    std::string file;  // as a show names it (TypeRef::file): "profile_1200" for a built-in type,
                       // "qlcplus:MAKER/FILE.qxf" for QLC+'s library, an absolute path for a folder's
    std::string manufacturer;
    std::string name;
};

// Every built-in type (builtin_profile_dir()/NAME.json), by manufacturer, then name. A built-in
// file that does not load is an error, with its message.
Result<std::vector<KnownType>> builtin_fixture_types(const std::filesystem::path& gobo_dir = default_gobo_dir());

// The .gdtf and .qxf files under `dir` (its subfolders too, as QLC+'s fixtures/MAKER/ are),
// by manufacturer, then name; none where it does not exist. Listed without loading them: a .qxf
// by its header (read_qxf_header), a .gdtf by its name, "Manufacturer@Model@Revision.gdtf" as
// the GDTF Share names them (else its stem); a file the header does not name by its stem and
// folder. Loading one (add_fixture_type) reads it in full.
std::vector<KnownType> library_fixture_types(const std::filesystem::path& dir);

// QLC+'s fixture library (qlcplus_dir()/fixtures: Debian's qlcplus-data), or none; each file by
// its library name (kQlcplusName).
std::vector<KnownType> qlcplus_fixture_types();

// How a show names a file of QLC+'s library: "qlcplus:Clay_Paky/Clay-Paky-Sharpy.qxf" is
// qlcplus_dir()/fixtures/Clay_Paky/Clay-Paky-Sharpy.qxf on whichever machine opens the show.
inline constexpr std::string_view kQlcplusName = "qlcplus:";

// The folder of the designer's own GDTF and QLC+ files: `given` if not empty, else
// $PREVIS_FIXTURE_DIR, else none (empty).
std::filesystem::path user_fixture_dir(const std::filesystem::path& given);

// Whether every word of `query` is in "<manufacturer> <name>", ignoring ASCII case ("robe bmfl").
bool matches(const KnownType& type, std::string_view query);

// Where a show's name for a type file points: a bare name is built-in (builtin_profile_dir()/NAME.json),
// "qlcplus:PATH" a file of QLC+'s library, anything else with a slash or a dot a path relative to
// the show's folder.
std::filesystem::path fixture_type_path(const std::string& file, const std::filesystem::path& show_dir);

// Whether a show's name for a type file names it by what it is, the same from every folder: a
// built-in's bare name or a QLC+ library file's kQlcplusName; else it is a path.
bool is_named_type(const std::string& file);

// The name a show file in `show_dir` gives the type file a show names `file` (TypeRef::file), so
// that the show opens wherever it is taken: an absolute path to a built-in type by its bare name,
// to a file of QLC+'s library by its kQlcplusName, to any other file relative to `show_dir` (a
// checkout's tests folder, the designer's own folder); names that are not absolute as they are.
std::string portable_type_name(const std::string& file, const std::filesystem::path& show_dir);

// `path` relative to `folder`, both taken from the current directory when relative ("." for the
// folder itself); a path on another root (none relative) as it is.
std::filesystem::path relative_to(const std::filesystem::path& path, const std::filesystem::path& folder);

// The index in show.rig.types of the type `file` names (as a show file does): the show's own if
// one of its type_refs names that file, else loaded and appended to rig.types, with a TypeRef
// (named after the file's stem, made unique; a path by its absolute path, with_absolute_names) and every gobo image of its wheels that show.gobos
// lacks ("open" too). Nothing is added if anything fails to load.
Result<std::size_t> add_fixture_type(Show& show, const std::string& file, const std::filesystem::path& show_dir,
                                     const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io
