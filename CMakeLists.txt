cmake_minimum_required(VERSION 3.25)
project(previs LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PREVIS_SANITIZE "Build with a sanitizer: address, undefined or thread" "")
add_compile_options(-Wall -Wextra -Werror)
if(PREVIS_SANITIZE)
  # Undefined behaviour stops the test that hit it, rather than printing and going on.
  add_compile_options(-fsanitize=${PREVIS_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # GCC 12's flow analysis is confused by the sanitizers' instrumentation and reports uninitialised
  # members inside libstdc++ (<regex>'s std::function states); the normal build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=${PREVIS_SANITIZE})
endif()

find_package(glm CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(MODBUS REQUIRED IMPORTED_TARGET libmodbus)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(pugixml CONFIG REQUIRED)
# PNG gobos are read with libpng itself (lighting/io/src/gobo_file.cpp says why).
find_package(PNG REQUIRED)
# OpenImageIO through pkg-config: Debian's CMake package insists on OpenCV's headers and OIIO's
# command-line tools, neither of which we use.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET GLOBAL OpenImageIO)
add_library(OpenImageIO::OpenImageIO ALIAS PkgConfig::OIIO)

# Where the data folders (gobos/, venues/) live when running from the build tree.
set(PREVIS_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(lighting/core)
add_subdirectory(lighting/io)
add_subdirectory(shaders)
add_subdirectory(lighting/render)
add_subdirectory(lighting/control)
add_subdirectory(lighting/bench)
add_subdirectory(app)
add_subdirectory(gobos)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
