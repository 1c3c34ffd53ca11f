// What every reader shares: input files checked before they are opened (a regular file of bounded
// size, never a device or a FIFO, which would be read forever or block), and the short one-line
// excerpts messages quote of what they hold; and the macros that pass a Result's error on.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "previs/core/result.hpp"
#include "previs/core/text.hpp"

namespace previs::io {

// The size of `file`, which must be a regular file of at most `max_bytes`. `kind` names such
// files in messages ("JSON file"); `missing` is the message for a file that does not exist.
Result<std::uintmax_t> check_input_file(const std::filesystem::path& file, std::string_view kind,
                                        std::uintmax_t max_bytes, std::string_view missing);

// The whole of such a file.
Result<std::string> read_input_file(const std::filesystem::path& file, std::string_view kind, std::uintmax_t max_bytes,
                                    std::string_view missing);

// A number as messages show it: its shortest decimal form ("190", "0.5", "1e+30", "nan").
std::string format_number(double value);

using previs::excerpt;  // core's: text from outside is bounded the same in every library

// A path as messages show it: a name taken from a file can be any length.
std::string path_text(const std::filesystem::path& path);

// `text` (a library's message) on one line: line breaks become "; ", trailing ones go.
std::string one_line(std::string_view text);

}  // namespace previs::io

// Unwraps a Result into `var`, or returns its error from the enclosing function.
#define PREVIS_TRY(var, expr)                                        \
    auto var##_result = (expr);                                      \
    if (!var##_result) return std::unexpected(var##_result.error()); \
    auto var = std::move(*var##_result)

// Returns the error of a Result<void> from the enclosing function, if it holds one.
#define PREVIS_CHECK(expr)                                                                           \
    do {                                                                                             \
        if (auto check_result = (expr); !check_result) return std::unexpected(check_result.error()); \
    } while (false)
