#include "articula/render/video_render.hpp"

#include <chrono>

#include "articula/render/offscreen_renderer.hpp"
#include "frame_loop.hpp"

namespace articula::render {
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
    const auto start = VideoClock::now();
    auto mark = start;
    const Camera camera = videoCamera(s.view);
    const Sampling finest{kDefaultSamplesU, kDefaultSamplesV};
    VideoFrameContent content;
    FrameLoop loop;
    if (frames > 0) {
        sampler(0, content);
        loop.firstSampled = true;
        loop.firstCaption = {content.captionOffset, content.captionLength};
    }
    // The face's size on screen hardly changes while it speaks: one sampling for the video,
    // from the first frame.
    t.sampling = s.sampling
                     ? *s.sampling
                     : samplingForScreen(head.spec, content.net, camera, s.width, s.height, finest);
    OffscreenRenderer renderer(head, s.width, s.height, t.sampling.su, t.sampling.sv,
                               s.multisamples);
    DrawOptions draw;
    draw.controlNet = s.controlNet;
    loop.sample = [&](std::size_t k) {
        sampler(k, content);
        return CaptionSpan{content.captionOffset, content.captionLength};
    };
    loop.draw = [&] { renderer.draw(content.net, camera, draw); };
    t.sample += secondsSince(mark);
    const bool complete =
        runFrameLoop(s, renderer.framebuffer(), frames, loop, sink, progress, t, times != nullptr);
    t.total = std::chrono::duration<double>(VideoClock::now() - start).count();
    return complete;
}

}  // namespace articula::render
