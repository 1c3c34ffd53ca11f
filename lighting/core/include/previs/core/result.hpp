// Expected failures (a file, a value, a socket) travel as a Result carrying a one-line message
// that names the file, the field or JSON path, and the value. Bugs are asserts instead.
#pragma once

#include <expected>
#include <string>

namespace previs {

struct Error {
    std::string message;
};

template <class T>
using Result = std::expected<T, Error>;

inline std::unexpected<Error> fail(std::string message) { return std::unexpected<Error>(Error{std::move(message)}); }

}  // namespace previs
