#include "previs/io/image_saver.hpp"

#include "previs/io/image_file.hpp"

namespace previs::io {

ImageSaver::ImageSaver(std::size_t queue) : queue_(queue), worker_([this](std::stop_token stop) { run(stop); }) {}

ImageSaver::~ImageSaver() {
    (void)finish();
    worker_.request_stop();
}

void ImageSaver::run(std::stop_token stop) {
    std::unique_lock lock(mutex_);
    while (changed_.wait(lock, stop, [&] { return !jobs_.empty(); })) {
        Job job = std::move(jobs_.front());
        jobs_.pop_front();
        busy_ = true;
        lock.unlock();
        auto saved = save_image(job.file, job.image);
        lock.lock();
        busy_ = false;
        if (saved) {
            ++saved_;
        } else {
            failure_ = saved.error();
            jobs_.clear();  // the first failure stops the rest
        }
        changed_.notify_all();
    }
}

Result<void> ImageSaver::submit(std::filesystem::path file, DisplayImage image) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return failure_ || jobs_.size() < queue_; });
    if (failure_) return std::unexpected(*failure_);
    jobs_.push_back({std::move(file), std::move(image)});
    changed_.notify_all();
    return {};
}

Result<void> ImageSaver::finish() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return jobs_.empty() && !busy_; });
    if (failure_) return std::unexpected(*failure_);
    return {};
}

std::size_t ImageSaver::saved() const {
    std::lock_guard lock(mutex_);
    return saved_;
}

}  // namespace previs::io
