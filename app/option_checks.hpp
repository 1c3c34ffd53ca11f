// Checks for numeric command-line options that say what is wrong as a person would write it:
// "--fps: nan is not a number from 1 to 240" (CLI11's own ranges let NaN through and print their
// bounds with six decimals).
#pragma once

#include <CLI/CLI.hpp>

namespace previs::app {

// A finite number in [lo, hi].
CLI::Validator number_in(double lo, double hi);
// A whole number in [lo, hi].
CLI::Validator whole_number_in(long long lo, long long hi);

}  // namespace previs::app
