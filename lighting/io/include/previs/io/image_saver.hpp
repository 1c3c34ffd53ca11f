// Saves images on a worker thread, so that encoding a still overlaps rendering the next one.
// Saves run in the order given; the first that fails stops the rest (nothing after it is written).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "previs/core/image.hpp"
#include "previs/core/result.hpp"

namespace previs::io {

class ImageSaver {
public:
    // `queue`: how many images may wait beside the one being saved; submit() blocks beyond that,
    // which bounds the memory held to queue + 1 images.
    explicit ImageSaver(std::size_t queue = 1);
    ~ImageSaver();  // finishes what was submitted
    ImageSaver(const ImageSaver&) = delete;
    ImageSaver& operator=(const ImageSaver&) = delete;

    // Queues a save_image. Once a save has failed, returns that failure and queues nothing.
    Result<void> submit(std::filesystem::path file, DisplayImage image);
    // Waits until every queued save is done: the first failure, if any.
    Result<void> finish();
    // Saves completed, all successful (those before a failure).
    std::size_t saved() const;

private:
    struct Job {
        std::filesystem::path file;
        DisplayImage image;
    };
    void run(std::stop_token stop);

    const std::size_t queue_;
    mutable std::mutex mutex_;
    std::condition_variable_any changed_;
    std::deque<Job> jobs_;
    bool busy_ = false;  // the worker holds a job
    std::size_t saved_ = 0;
    std::optional<Error> failure_;
    std::jthread worker_;  // last: joined before the members it uses are gone
};

}  // namespace previs::io
