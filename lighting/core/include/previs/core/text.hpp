// Text from outside (files, command lines, the network) is bounded where it is read, and messages
// quote only an excerpt of it, so that no name or message grows with what a user pastes and
// everything the window draws stays within what its text renderer holds.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "previs/core/result.hpp"

namespace previs {

// A name: a fixture's, a type's or mode's, a wheel slot's, a cue's label, a camera's (UTF-8 bytes).
inline constexpr std::size_t kMaxNameBytes = 255;
// Any other text a file holds (a file name, a mode's description): PATH_MAX.
inline constexpr std::size_t kMaxTextBytes = 4096;
// A line of the window's command line or a --command.
inline constexpr std::size_t kMaxCommandBytes = 1024;
// What messages quote of a value (docs/show-format.md: 40 to 240 characters).
inline constexpr std::size_t kQuotedBytes = 80;

// `text` cut to at most `max` bytes (ending "..."), at a UTF-8 character boundary.
std::string excerpt(std::string_view text, std::size_t max);

// `text` with each word (between spaces) of more than `max_word` bytes excerpted: a library's
// message that quotes a value whole keeps its words around it.
std::string excerpt_words(std::string_view text, std::size_t max_word);

// "\"TEXT\"" with TEXT excerpted to kQuotedBytes: how messages quote what they were given.
std::string in_quotes(std::string_view text);

// Refuses text longer than `max` bytes: `300 bytes "Spot...": at most 255`.
Result<void> check_length(std::string_view text, std::size_t max);

// Refuses a name longer than kMaxNameBytes: `WHAT: 300 bytes "Spot...": at most 255`.
Result<void> check_name(std::string_view what, std::string_view name);

// A whole word as an integer in [lo, hi] ("12"; not "12x", "+3", " 4" or out of range), as command
// lines and selections read numbers.
std::optional<int> whole_number(std::string_view word, int lo, int hi);

}  // namespace previs
