#include "frame_loop.hpp"

#include <chrono>
#include <memory>

#include "articula/render/caption.hpp"
#include "articula/render/edge_smoothing.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/queued_frame_sink.hpp"

namespace articula::render {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point& t) {
    const auto now = Clock::now();
    const double s = std::chrono::duration<double>(now - t).count();
    t = now;
    return s;
}

}  // namespace

bool runFrameLoop(const VideoSettings& s, Framebuffer& framebuffer, std::size_t frames,
                  const FrameLoop& loop, FrameSink& sink, const VideoProgress& progress,
                  VideoTimes& t, bool timed) {
    const auto start = Clock::now();
    auto mark = start;
    std::unique_ptr<CaptionPainter> caption;
    if (s.caption) caption = std::make_unique<CaptionPainter>(s.captionText);
    std::unique_ptr<QueuedFrameSink> queue;
    if (s.queueDepth > 0) queue = std::make_unique<QueuedFrameSink>(sink, s.queueDepth);
    t.sample += since(mark);
    for (std::size_t k = 0; k < frames; ++k) {
        const CaptionSpan span = k == 0 && loop.firstSampled ? loop.firstCaption : loop.sample(k);
        t.sample += since(mark);
        framebuffer.bind();
        loop.draw();
        if (timed) glFinish();  // count the driver's work as drawing
        t.draw += since(mark);
        Image frame = framebuffer.read();
        if (s.smoothEdges) frame = smoothEdges(frame);
        t.readBack += since(mark);
        if (caption) caption->draw(frame, span.offset, span.length);
        t.caption += since(mark);
        if (queue)
            queue->write(std::move(frame));
        else
            sink.write(frame);
        t.queueWait += since(mark);
        if (progress && !progress(k + 1, frames)) return false;
        mark = Clock::now();
    }
    if (queue)
        queue->finish();
    else
        sink.finish();
    t.finish += since(mark);
    return true;
}

}  // namespace articula::render
