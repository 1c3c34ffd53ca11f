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
    std::string file;  // as a show names it (TypeRef::file): "profile_1200" for a built-in type, an
                       // absolute path for a library's file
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

// QLC+'s fixture library (qlcplus_dir()/fixtures: Debian's qlcplus-data), or none.
std::vector<KnownType> qlcplus_fixture_types();

// The folder of the designer's own GDTF and QLC+ files: `given` if not empty, else
// $PREVIS_FIXTURE_DIR, else none (empty).
std::filesystem::path user_fixture_dir(const std::filesystem::path& given);

// Whether every word of `query` is in "<manufacturer> <name>", ignoring ASCII case ("robe bmfl").
bool matches(const KnownType& type, std::string_view query);

// Where a show's name for a type file points: a bare name is built-in (builtin_profile_dir()/NAME.json),
// anything with a slash or a dot is a path relative to the show's folder.
std::filesystem::path fixture_type_path(const std::string& file, const std::filesystem::path& show_dir);

// The index in show.rig.types of the type `file` names (as a show file does): the show's own if
// one of its type_refs names that file, else loaded and appended to rig.types, with a TypeRef
// (named after the file's stem, made unique) and every gobo image of its wheels that show.gobos
// lacks ("open" too). Nothing is added if anything fails to load.
Result<std::size_t> add_fixture_type(Show& show, const std::string& file, const std::filesystem::path& show_dir,
                                     const std::filesystem::path& gobo_dir = default_gobo_dir());

}  // namespace previs::io
