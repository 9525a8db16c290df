#include "frame_loop.hpp"

#include <chrono>
#include <memory>

#include "articula/render/caption.hpp"
#include "articula/render/edge_smoothing.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/queued_frame_sink.hpp"

namespace articula::render {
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
    std::unique_ptr<QueuedFrameSink> queue;
    if (s.queueDepth > 0) queue = std::make_unique<QueuedFrameSink>(sink, s.queueDepth);
    t.sample += secondsSince(mark);
    for (std::size_t k = 0; k < frames; ++k) {
        const CaptionSpan span = k == 0 && loop.firstSampled ? loop.firstCaption : loop.sample(k);
        t.sample += secondsSince(mark);
        framebuffer.bind();
        loop.draw();
        if (timed) glFinish();  // count the driver's work as drawing
        t.draw += secondsSince(mark);
        Image frame = framebuffer.read();
        if (s.smoothEdges) frame = smoothEdges(frame);
        t.readBack += secondsSince(mark);
        if (caption) caption->draw(frame, span.offset, span.length);
        t.caption += secondsSince(mark);
        if (queue)
            queue->write(std::move(frame));
        else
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
