// Undo and redo as snapshots: a bounded history of whole states of a document. Whoever edits
// commits the state once an edit is done (the window: each frame in which nothing is being
// dragged or typed), so a slider's drag or a typed label is one step, however many frames it took.
#pragma once

#include <cassert>
#include <cstddef>
#include <deque>
#include <optional>
#include <utility>

namespace previs {

inline constexpr std::size_t kHistoryCapacity = 100;

template <class T>
class History {
public:
    explicit History(T current, std::size_t capacity = kHistoryCapacity)
        : current_(std::move(current)), capacity_(capacity) {
        assert(capacity_ > 0);
    }

    // `now` becomes the current state. If it differs from the last, that was an edit: the last
    // state becomes the newest undo step (the oldest is dropped beyond the capacity) and what
    // could be redone is gone. Returns whether it was an edit.
    bool commit(T now) {
        if (now == current_) return false;
        undo_.push_back(std::exchange(current_, std::move(now)));
        if (undo_.size() > capacity_) undo_.pop_front();
        redo_.clear();
        return true;
    }

    // The state before the last edit, now current (for the caller to restore); nullopt if none.
    std::optional<T> undo() { return step(undo_, redo_); }
    // The state the last undo left, now current again; nullopt if none.
    std::optional<T> redo() { return step(redo_, undo_); }

    const T& current() const { return current_; }
    std::size_t undo_steps() const { return undo_.size(); }
    std::size_t redo_steps() const { return redo_.size(); }

private:
    std::optional<T> step(std::deque<T>& from, std::deque<T>& to) {
        if (from.empty()) return std::nullopt;
        to.push_back(std::exchange(current_, std::move(from.back())));
        from.pop_back();
        return current_;
    }

    T current_;
    std::size_t capacity_;
    std::deque<T> undo_;
    std::deque<T> redo_;
};

}  // namespace previs
