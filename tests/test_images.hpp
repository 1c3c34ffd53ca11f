// Where tests write pictures for a look: $PREVIS_TEST_IMAGES when set, else the build's
// tests/test-images (PREVIS_TEST_IMAGES_DIR, from tests/CMakeLists.txt); never the current
// directory, which may be the work tree.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace previs::test {

// The folder, created if missing.
inline std::filesystem::path test_images_dir() {
    const char* env = std::getenv("PREVIS_TEST_IMAGES");
    const std::filesystem::path dir = env && *env ? env : PREVIS_TEST_IMAGES_DIR;
    std::error_code ignored;  // a folder that cannot be made shows in the save's error
    std::filesystem::create_directories(dir, ignored);
    return dir;
}

}  // namespace previs::test
