#include "previs/io/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace previs::io {

ProgressBar::ProgressBar(std::string title, std::size_t total)
    : title_(std::move(title)), total_(std::max<std::size_t>(total, 1)), terminal_(isatty(STDERR_FILENO) == 1) {}

void ProgressBar::show(std::size_t done, std::string_view what) {
    if (!terminal_) return;
    constexpr std::size_t width = 20;
    const std::size_t filled = std::min(width, done * width / total_);
    const std::string bar = std::string(filled, '#') + std::string(width - filled, '.');
    // \x1b[K clears what a longer previous line left at the end.
    std::fprintf(stderr, "\r%s [%s] %zu/%zu %.*s\x1b[K", title_.c_str(), bar.c_str(), done, total_, int(what.size()),
                 what.data());
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::clear() {
    if (!drawn_) return;
    std::fprintf(stderr, "\r\x1b[K");
    std::fflush(stderr);
    drawn_ = false;
}

}  // namespace previs::io
