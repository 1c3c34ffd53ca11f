# GLSL sources, embedded into the binary at build time (previs::shaders::find("scene.frag")).
set(PREVIS_SHADERS
  ${CMAKE_CURRENT_SOURCE_DIR}/scene.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/scene.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/fullscreen.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/tonemap.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/accumulate.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/edge_mask.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/recentre.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/edge_stencil.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/glare_down.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/glare_up.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/depth.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/body.vert
  ${CMAKE_CURRENT_SOURCE_DIR}/body.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/cull.comp
  ${CMAKE_CURRENT_SOURCE_DIR}/haze.frag
  ${CMAKE_CURRENT_SOURCE_DIR}/haze_composite.frag)
set(PREVIS_SHADERS ${PREVIS_SHADERS} PARENT_SCOPE)  # for the glslangValidator tests
# Included by the shaders above (#include "NAME", expanded by build_program); not shaders alone.
set(PREVIS_SHADER_INCLUDES
  ${CMAKE_CURRENT_SOURCE_DIR}/spot_light.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/spot_texels.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/cone.glsl
  ${CMAKE_CURRENT_SOURCE_DIR}/unproject.glsl)

string(REPLACE ";" "|" shader_list "${PREVIS_SHADERS};${PREVIS_SHADER_INCLUDES}")  # a ;-list would split the command
set(generated ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${generated}
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${shader_list}" -DOUTPUT=${generated}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${PREVIS_SHADERS} ${PREVIS_SHADER_INCLUDES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)
add_library(previs_shaders STATIC ${generated})
add_library(previs::shaders ALIAS previs_shaders)
target_include_directories(previs_shaders PUBLIC include)
