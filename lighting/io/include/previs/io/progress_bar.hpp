// A headless command's progress, "stills [#####.....] 12/24 cue 5.5 foh", redrawn in place on
// standard error (previs stills and replay).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace previs::io {

// Drawn only when standard error is a terminal (a log file gets no carriage-return noise); the
// line is cleared when done.
class ProgressBar {
public:
    ProgressBar(std::string title, std::size_t total);
    ~ProgressBar() { clear(); }
    ProgressBar(const ProgressBar&) = delete;
    ProgressBar& operator=(const ProgressBar&) = delete;

    void show(std::size_t done, std::string_view what);
    void clear();

private:
    std::string title_;
    std::size_t total_;
    bool terminal_;
    bool drawn_ = false;
};

}  // namespace previs::io
