# Runs glslangValidator (VALIDATOR) on SHADER with its #include "NAME" lines expanded from the
# shader's folder, as build_program expands them (glslang follows includes only when it makes
# SPIR-V, which these OpenGL shaders are not written for). FLAGS: extra validator arguments.
file(READ "${SHADER}" text)
get_filename_component(dir "${SHADER}" DIRECTORY)
get_filename_component(name "${SHADER}" NAME)
string(REPLACE "#extension GL_GOOGLE_include_directive : require\n" "" text "${text}")
string(REGEX MATCHALL "#include \"[^\"]+\"" includes "${text}")
foreach(line IN LISTS includes)
  string(REGEX REPLACE "#include \"([^\"]+)\"" "\\1" included "${line}")
  file(READ "${dir}/${included}" body)
  string(REPLACE "${line}" "${body}" text "${text}")
endforeach()
set(expanded "${OUTPUT_DIR}/${TAG}-${name}")  # one file per test: they run in parallel
file(WRITE "${expanded}" "${text}")
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
execute_process(COMMAND ${VALIDATOR} ${flags} "${expanded}" RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "${name} does not validate")
endif()
