# previs::render - OpenGL 4.5 core through libepoxy: RAII GL objects, EGL headless and GLFW
# window contexts, the scene and output passes, readback to images.
add_library(previs_render
  src/fixture_bodies.cpp
  src/gl_info.cpp
  src/headless_context.cpp
  src/headless_renderer.cpp
  src/image_texture.cpp
  src/program.cpp
  src/shadow_maps.cpp
  src/glare.cpp
  src/venue_geometry.cpp
  src/renderer.cpp
  src/spot_buffer.cpp
  src/window_canvas.cpp
  src/window_context.cpp
)
add_library(previs::render ALIAS previs_render)
target_include_directories(previs_render PUBLIC include)
target_link_libraries(previs_render PUBLIC previs::core PkgConfig::EPOXY PRIVATE previs::shaders glfw)
