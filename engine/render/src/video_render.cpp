#include "articula/render/video_render.hpp"

#include <chrono>
#include <memory>

#include "articula/render/caption.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/offscreen_renderer.hpp"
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

Camera videoCamera(ViewPreset view) {
    Camera camera = Camera::preset(view);
    camera.target = {0.0f, -0.1f, 0.1f};
    camera.distance = 3.6f;
    return camera;
}

bool renderVideo(const HeadModel& head, const VideoSettings& s, std::size_t frames,
                 const VideoSampler& sampler, FrameSink& sink, const VideoProgress& progress,
                 VideoTimes* times) {
    VideoTimes local;
    VideoTimes& t = times ? *times : local;
    t = {};
    const auto start = Clock::now();
    auto mark = start;
    const Camera camera = videoCamera(s.view);
    const Sampling finest{kDefaultSamplesU, kDefaultSamplesV};
    VideoFrameContent content;
    if (frames > 0) sampler(0, content);
    // The face's size on screen hardly changes while it speaks: one sampling for the video,
    // from the first frame.
    t.sampling = s.sampling
                     ? *s.sampling
                     : samplingForScreen(head.spec, content.net, camera, s.width, s.height, finest);
    OffscreenRenderer renderer(head, s.width, s.height, t.sampling.su, t.sampling.sv,
                               s.multisamples);
    std::unique_ptr<CaptionPainter> caption;
    if (s.caption) caption = std::make_unique<CaptionPainter>(s.captionText);
    std::unique_ptr<QueuedFrameSink> queue;
    if (s.queueDepth > 0) queue = std::make_unique<QueuedFrameSink>(sink, s.queueDepth);
    DrawOptions draw;
    draw.controlNet = s.controlNet;
    t.sample += since(mark);
    for (std::size_t k = 0; k < frames; ++k) {
        if (k > 0) {
            sampler(k, content);
            t.sample += since(mark);
        }
        renderer.draw(content.net, camera, draw);
        if (times) glFinish();  // llvmpipe draws on its threads: count that as drawing
        t.draw += since(mark);
        Image frame = renderer.read();
        t.readBack += since(mark);
        if (caption) caption->draw(frame, content.captionOffset, content.captionLength);
        t.caption += since(mark);
        if (queue)
            queue->write(std::move(frame));
        else
            sink.write(frame);
        t.queueWait += since(mark);
        if (progress && !progress(k + 1, frames)) {
            t.total = std::chrono::duration<double>(Clock::now() - start).count();
            return false;
        }
        mark = Clock::now();
    }
    if (queue)
        queue->finish();
    else
        sink.finish();
    t.finish += since(mark);
    t.total = std::chrono::duration<double>(Clock::now() - start).count();
    return true;
}

}  // namespace articula::render
