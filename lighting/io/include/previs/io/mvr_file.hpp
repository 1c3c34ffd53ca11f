// MVR scenes (DIN SPEC 15801: a zip of GeneralSceneDescription.xml, the fixtures' GDTF files and
// the venue's 3DS and glTF geometry): opened as a show (load_show and load_venue take an .mvr),
// imported into an open show, and a show's rig and venue exported as one. The mapping is
// documented in docs/exchange-formats.md, "MVR scenes".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "previs/core/result.hpp"
#include "previs/core/show.hpp"
#include "previs/io/show_file.hpp"

namespace previs::io {

// Whether `file` is named as an MVR (the extension .mvr, in any case).
bool is_mvr_file(const std::filesystem::path& file);

// The file on disk that a fixture type's path names: for a path through an MVR archive
// ("shows/scene.mvr/Robe@Viva.gdtf") the archive, else the path itself.
std::filesystem::path file_on_disk(const std::filesystem::path& type_path);

// The venue of an MVR: its scene objects, trusses, supports, video screens and projectors with
// their geometry files at their places (millimetres to metres; glTF's Y up turned to Z up), one
// default material, and cameras "foh", "top" and "side" framing the rig and the venue. A scene
// without geometry gets a floor under its rig.
Result<Venue> load_mvr_venue(const std::filesystem::path& file);

// An MVR as a show: its venue (load_mvr_venue, show.venue_file naming the MVR) and its fixtures
// imported as import_mvr does into an empty show. `notes`, where given, gets what the file holds
// that previs does not take (one line per kind) and the fixtures it patched or numbered itself.
Result<Show> load_mvr_show(const std::filesystem::path& file,
                           const std::filesystem::path& gobo_dir = default_gobo_dir(),
                           std::vector<std::string>* notes = nullptr);

// Adds an MVR's fixtures and its venue's objects to `show`, whose file is in `show_dir`: one
// fixture type per GDTF in the archive (TypeRef "FILE.mvr/NAME.gdtf", relative to show_dir, so
// that a saved show reads them from the archive again), each fixture of the GDTFMode it names,
// patched at its Address (fixtures without one at the first free addresses), numbered by its
// FixtureID where that is an integer the show does not use yet (else after the highest number),
// placed by its matrix (its mount point is the GDTF's origin, lens_position) and aimed at its focus
// point, dimmer 0. A patch that clashes is refused with validate_patch's message; on any error
// the show is unchanged.
Result<void> import_mvr(Show& show, const std::filesystem::path& file, const std::filesystem::path& show_dir,
                        const std::filesystem::path& gobo_dir = default_gobo_dir(),
                        std::vector<std::string>* notes = nullptr);

// The MVR of `show` (whose file is in `show_dir`): a layer "Rig" with every fixture (GDTFSpec,
// GDTFMode, absolute DMX address, FixtureID = number, its mount point's matrix, and a focus point
// where its look's beam axis meets the venue) and a layer
// "Venue" with every venue object as a scene object (its mesh as a .glb in the archive), and
// every fixture type's GDTF: the original file's bytes where the type came from one (a .gdtf,
// or a GDTF inside an MVR), else io::gdtf_bytes. load_mvr_show reads it back to the same rig.
Result<std::string> mvr_bytes(const Show& show, const std::filesystem::path& show_dir, const std::string& label);

// mvr_bytes written atomically to `file`.
Result<void> save_mvr(const std::filesystem::path& file, const Show& show, const std::filesystem::path& show_dir);

}  // namespace previs::io
