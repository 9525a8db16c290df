#include "frame_loop.hpp"

#include <chrono>
#include <deque>
#include <memory>
#include <mutex>

#include "articula/render/caption.hpp"
#include "articula/render/edge_smoothing.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/queued_frame_sink.hpp"

namespace articula::render {
namespace {

// The CPU's part of a frame after the read-back (FXAA, then the caption over it), done by the
// queue's writer thread before the frame goes on to the sink: the drawing thread (llvmpipe,
// the bound of a video) starts the next frame meanwhile. Frames come in order, so each takes
// the caption span queued first.
class FinishingSink : public FrameSink {
  public:
    FinishingSink(FrameSink& inner, bool smooth, CaptionPainter* caption)
        : inner_(inner), smooth_(smooth), caption_(caption) {}
    void queue(CaptionSpan span) {
        std::lock_guard lock(mutex_);
        spans_.push_back(span);
    }
    void write(const Image& frame) override {
        CaptionSpan span;
        {
            std::lock_guard lock(mutex_);
            if (!spans_.empty()) {
                span = spans_.front();
                spans_.pop_front();
            }
        }
        if (!smooth_ && !caption_) return inner_.write(frame);
        Image finished = smooth_ ? smoother_.smooth(frame) : frame;
        if (caption_) caption_->draw(finished, span.offset, span.length);
        inner_.write(finished);
    }
    void finish() override { inner_.finish(); }

  private:
    FrameSink& inner_;
    const bool smooth_;
    EdgeSmoother smoother_;  // frames come in order: only what changed is smoothed again
    CaptionPainter* caption_;
    std::mutex mutex_;
    std::deque<CaptionSpan> spans_;
};

}  // namespace

double secondsSince(VideoClock::time_point& t) {
    const auto now = VideoClock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
}

bool runFrameLoop(const VideoSettings& s, Framebuffer& framebuffer, std::size_t frames,
                  const FrameLoop& loop, FrameSink& sink, const VideoProgress& progress,
                  VideoTimes& t, bool timed) {
    const auto start = VideoClock::now();
    auto mark = start;
    std::unique_ptr<CaptionPainter> caption;
    if (s.caption) caption = std::make_unique<CaptionPainter>(s.captionText);
    std::unique_ptr<FinishingSink> finishing;
    std::unique_ptr<QueuedFrameSink> queue;
    if (s.queueDepth > 0) {
        finishing = std::make_unique<FinishingSink>(sink, s.smoothEdges, caption.get());
        queue = std::make_unique<QueuedFrameSink>(*finishing, s.queueDepth);
    }
    EdgeSmoother smoother;  // without the queue
    t.sample += secondsSince(mark);
    for (std::size_t k = 0; k < frames; ++k) {
        const CaptionSpan span = k == 0 && loop.firstSampled ? loop.firstCaption : loop.sample(k);
        t.sample += secondsSince(mark);
        framebuffer.bind();
        loop.draw();
        if (timed) glFinish();  // count the driver's work as drawing
        t.draw += secondsSince(mark);
        Image frame = framebuffer.read();
        if (s.smoothEdges && !queue) frame = smoother.smooth(frame);
        t.readBack += secondsSince(mark);
        if (caption && !queue) caption->draw(frame, span.offset, span.length);
        t.caption += secondsSince(mark);
        if (queue) {
            finishing->queue(span);
            queue->write(std::move(frame));
        } else
            sink.write(frame);
        t.queueWait += secondsSince(mark);
        if (progress && !progress(k + 1, frames)) return false;
        mark = VideoClock::now();
    }
    if (queue)
        queue->finish();
    else
        sink.finish();
    t.finish += secondsSince(mark);
    return true;
}

}  // namespace articula::render
