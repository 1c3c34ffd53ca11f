# previs::io - reading show, venue, fixture type (JSON, GDTF, QLC+), gobo (libpng, OpenImageIO, librsvg),
# mesh (assimp), MVR (libzip, pugixml) and cue files; show and cue files written atomically, with
# autosaves.
add_library(previs_io
  src/atomic_file.cpp
  src/autosave.cpp
  src/camera_fields.cpp
  src/cue_effects.cpp
  src/cue_file.cpp
  src/cue_show.cpp
  src/fixture_library.cpp
  src/contact_sheet.cpp
  src/fixture_type_file.cpp
  src/frame_size.cpp
  src/frame_sequence.cpp
  src/framing_cameras.cpp
  src/gdtf_common.cpp
  src/gdtf_file.cpp
  src/gdtf_modes.cpp
  src/gdtf_writer.cpp
  src/glb_writer.cpp
  src/gobo_file.cpp
  src/image_file.cpp
  src/image_saver.cpp
  src/input.cpp
  src/inside_folder.cpp
  src/json_reader.cpp
  src/json_writer.cpp
  src/mesh_file.cpp
  src/mvr_file.cpp
  src/mvr_scene.cpp
  src/mvr_writer.cpp
  src/png_reader.cpp
  src/pool_fields.cpp
  src/qxf_channel.cpp
  src/qxf_file.cpp
  src/qxf_role.cpp
  src/show_file.cpp
  src/review_page.cpp
  src/session_files.cpp
  src/show_save_as.cpp
  src/show_writer.cpp
  src/venue_file.cpp
  src/xml_reader.cpp
  src/zip_archive.cpp
)
add_library(previs::io ALIAS previs_io)
target_include_directories(previs_io PUBLIC include PRIVATE src)
target_link_libraries(previs_io
  PUBLIC previs::core
  PRIVATE OpenImageIO::OpenImageIO PNG::PNG PkgConfig::RSVG PkgConfig::LIBZIP pugixml::pugixml assimp::assimp
          nlohmann_json::nlohmann_json)
target_compile_definitions(previs_io PRIVATE PREVIS_DATA_DIR="${PREVIS_DATA_DIR}")
