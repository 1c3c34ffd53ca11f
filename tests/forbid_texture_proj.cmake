# Fails if any source of the project calls GLSL's projective texture lookup: previs writes the
# divide by w, the [0,1] mapping and the frustum test out (shared/gobo-projection.md). The
# function's name is only ever spelled split in this file, so that it does not match itself.
set(forbidden "texture" "Proj")
string(CONCAT forbidden ${forbidden})
file(GLOB_RECURSE sources "${ROOT}/shaders/*" "${ROOT}/lighting/*" "${ROOT}/app/*" "${ROOT}/tests/*")
foreach(file IN LISTS sources)
  file(STRINGS "${file}" hits REGEX "${forbidden}")
  if(hits)
    message(FATAL_ERROR "${file}: uses ${forbidden}: ${hits}")
  endif()
endforeach()
list(LENGTH sources count)
message(STATUS "no ${forbidden} in ${count} files")
