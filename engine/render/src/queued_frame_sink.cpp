#include "articula/render/queued_frame_sink.hpp"

#include <chrono>
#include <stdexcept>

namespace articula::render {

QueuedFrameSink::QueuedFrameSink(FrameSink& inner, std::size_t capacity)
    : inner_(inner), capacity_(capacity < 1 ? 1 : capacity) {
    writer_ = std::thread([this] { run(); });
}

QueuedFrameSink::~QueuedFrameSink() {
    {
        std::lock_guard lock(mutex_);
        closing_ = true;
        queue_.clear();
    }
    changed_.notify_all();
    writer_.join();
}

void QueuedFrameSink::run() {
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [this] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) return;  // closing with nothing left to write
        Image frame = std::move(queue_.front());
        queue_.pop_front();
        busy_ = true;
        changed_.notify_all();
        lock.unlock();
        std::exception_ptr error;
        try {
            inner_.write(frame);
        } catch (...) {
            error = std::current_exception();
        }
        lock.lock();
        busy_ = false;
        if (error) {
            error_ = error;
            queue_.clear();
            closing_ = true;
            changed_.notify_all();
            return;
        }
        changed_.notify_all();
    }
}

void QueuedFrameSink::rethrowWriterError() {
    if (error_) std::rethrow_exception(error_);
}

void QueuedFrameSink::write(const Image& frame) {
    write(Image(frame));
}

void QueuedFrameSink::write(Image&& frame) {
    std::unique_lock lock(mutex_);
    rethrowWriterError();
    if (closing_) throw std::logic_error("QueuedFrameSink: write after finish");
    if (queue_.size() >= capacity_) {
        const auto start = std::chrono::steady_clock::now();
        changed_.wait(lock, [this] { return queue_.size() < capacity_ || error_; });
        waited_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        rethrowWriterError();
    }
    queue_.push_back(std::move(frame));
    changed_.notify_all();
}

void QueuedFrameSink::finish() {
    {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return (queue_.empty() && !busy_) || error_; });
        rethrowWriterError();
        closing_ = true;
    }
    changed_.notify_all();
    writer_.join();
    writer_ = std::thread([] {});  // the destructor joins something
    rethrowWriterError();
    inner_.finish();
}

}  // namespace articula::render
