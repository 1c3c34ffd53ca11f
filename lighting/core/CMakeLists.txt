# previs::core - GL-free, I/O-free model of the venue, the fixtures and their projector math.
add_library(previs_core
  src/aim.cpp
  src/atmosphere.cpp
  src/autosave_clock.cpp
  src/body_detail.cpp
  src/camera.cpp
  src/cell_spots.cpp
  src/cue.cpp
  src/cue_edit.cpp
  src/command_line.cpp
  src/cue_session.cpp
  src/dmx.cpp
  src/effect.cpp
  src/effect_syntax.cpp
  src/exposure.cpp
  src/fixture_model.cpp
  src/fixture_numbers.cpp
  src/fixture_spot.cpp
  src/fixture_type.cpp
  src/free_slots.cpp
  src/frame_step.cpp
  src/image.cpp
  src/input_queue.cpp
  src/light_count.cpp
  src/mesh.cpp
  src/network_source.cpp
  src/projector.cpp
  src/raycast.cpp
  src/render_scale.cpp
  src/rig.cpp
  src/rig_edit.cpp
  src/rig_motion.cpp
  src/orbit_camera.cpp
  src/param.cpp
  src/photometry.cpp
  src/playback.cpp
  src/show.cpp
  src/text.cpp
  src/type_report.cpp
  src/show_document.cpp
  src/show_session.cpp
  src/stage.cpp
  src/timeline.cpp
  src/transform.cpp
  src/view_pick.cpp
  src/view_redraw.cpp
)
add_library(previs::core ALIAS previs_core)
target_include_directories(previs_core PUBLIC include)
target_link_libraries(previs_core PUBLIC glm::glm)
target_compile_definitions(previs_core PUBLIC GLM_FORCE_XYZW_ONLY)
