# The `previs` executable: command line, headless render and bench, the GLFW + Dear ImGui window.
add_executable(previs
  main.cpp
  bench_command.cpp
  camera_presets_panel.cpp
  console_command.cpp
  command_line_panel.cpp
  cue_panel.cpp
  effects_list.cpp
  dmx_input_panel.cpp
  exposure_panel.cpp
  export_command.cpp
  fixture_command.cpp
  fixture_panel.cpp
  group_panel.cpp
  haze_panel.cpp
  help_panel.cpp
  option_checks.cpp
  recovery_prompt.cpp
  panel_digest.cpp
  patch_panel.cpp
  preset_panel.cpp
  render_command.cpp
  replay_command.cpp
  rig_view.cpp
  serve_command.cpp
  show_panel.cpp
  stills_command.cpp
  stop_signal.cpp
  text_field.cpp
  window_app.cpp
  window_font.cpp
  window_input.cpp
  window_view.cpp
  window_layout.cpp
)
target_link_libraries(previs PRIVATE previs::core previs::io previs::render previs::control previs::bench CLI11::CLI11 glfw
                      imgui_backends)
target_compile_definitions(previs PRIVATE PREVIS_DATA_DIR="${PREVIS_DATA_DIR}")

# Debian's libimgui-dev: one static library with the core and every backend; we use the GLFW
# and OpenGL 3 backends, untouched. pkg-config brings its stb dependency; its OpenGL loader opens
# libGL at run time.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(imgui_backends INTERFACE)
target_include_directories(imgui_backends SYSTEM INTERFACE ${IMGUI_INCLUDEDIR} ${IMGUI_INCLUDEDIR}/backends)
target_link_libraries(imgui_backends INTERFACE PkgConfig::IMGUI ${CMAKE_DL_LIBS})
