# previs::io - reading show, venue, fixture type (JSON, GDTF, QLC+), gobo (libpng, OpenImageIO, librsvg),
# mesh (assimp), MVR (libzip, pugixml) and cue files; show and cue files written atomically, with
# autosaves. PNG goes through libpng; OpenImageIO (JPEG, EXR, ...) through the module previs_oiio,
# opened with dlopen when first needed (src/oiio_module.hpp says why).
add_library(previs_io
  src/atomic_file.cpp
  src/autosave.cpp
  src/camera_fields.cpp
  src/command_file.cpp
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
  src/oiio_module.cpp
  src/png_reader.cpp
  src/png_writer.cpp
  src/progress_bar.cpp
  src/pool_fields.cpp
  src/qxf_channel.cpp
  src/qxf_file.cpp
  src/replay_plan.cpp
  src/stills_plan.cpp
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
  PRIVATE PNG::PNG PkgConfig::RSVG PkgConfig::LIBZIP pugixml::pugixml assimp::assimp
          nlohmann_json::nlohmann_json)
target_compile_definitions(previs_io PRIVATE PREVIS_DATA_DIR="${PREVIS_DATA_DIR}"
                                             PREVIS_OIIO_MODULE="$<TARGET_FILE:previs_oiio>")

# The module, beside the previs executable (where an installed previs looks first), built with
# everything that links io. Only its entry point is exported.
add_library(previs_oiio MODULE src/oiio_codec.cpp)
set_target_properties(previs_oiio PROPERTIES PREFIX "" OUTPUT_NAME previs_oiio LIBRARY_OUTPUT_DIRECTORY
                                             "${CMAKE_BINARY_DIR}/app" CXX_VISIBILITY_PRESET hidden)
target_include_directories(previs_oiio PRIVATE src $<TARGET_PROPERTY:previs_core,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(previs_oiio PRIVATE OpenImageIO::OpenImageIO)
add_dependencies(previs_io previs_oiio)
target_link_libraries(previs_io PRIVATE ${CMAKE_DL_LIBS})
