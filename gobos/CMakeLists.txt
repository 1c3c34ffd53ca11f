# Generator for the built-in gobo images (the PNGs beside this file are its committed output).
# Regenerate: build/gobos/previs-make-gobos gobos
add_executable(previs-make-gobos make_gobos.cpp)
target_link_libraries(previs-make-gobos PRIVATE OpenImageIO::OpenImageIO)
