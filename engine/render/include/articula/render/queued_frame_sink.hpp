#pragma once
// A FrameSink in front of another one, with a writer thread: write() hands the frame to a
// bounded queue and returns, the thread writes it on (to ffmpeg's pipe, to PNG files), so the
// next frame renders while this one is encoded. At most `capacity` frames wait (memory stays
// bounded: capacity x width x height x 3 bytes); a full queue makes write() wait.
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>

#include "articula/render/frame_sink.hpp"

namespace articula::render {

class QueuedFrameSink : public FrameSink {
  public:
    // inner must outlive this object. capacity >= 1.
    QueuedFrameSink(FrameSink& inner, std::size_t capacity);
    // Stops the thread without finishing the inner sink (frames still queued are dropped):
    // an unfinished video leaves no file.
    ~QueuedFrameSink() override;

    void write(const Image& frame) override;
    void write(Image&& frame);
    // Waits for the queue to drain, then finishes the inner sink. Throws the first error
    // the writer met (also rethrown by the next write()).
    void finish() override;

    // Seconds write() spent waiting for room (the encoder is the bottleneck when this grows).
    double waitSeconds() const { return waited_; }

  private:
    void run();
    void rethrowWriterError();
    FrameSink& inner_;
    std::size_t capacity_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Image> queue_;
    bool closing_ = false, busy_ = false;
    std::exception_ptr error_;
    double waited_ = 0.0;
    std::thread writer_;
};

}  // namespace articula::render
