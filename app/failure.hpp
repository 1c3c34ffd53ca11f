// How every `previs` command ends on an expected failure: one line on stderr, a non-zero exit.
#pragma once

#include <cstdlib>
#include <iostream>
#include <string>

namespace previs::app {

inline int failure(const std::string& message) {
    std::cerr << "previs: " << message << "\n";
    return EXIT_FAILURE;
}

}  // namespace previs::app
