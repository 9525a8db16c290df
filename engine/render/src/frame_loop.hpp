#pragma once
// The loop every video shares, whatever it draws (the built-in head, a character's mesh):
// per frame, sample what the face does, draw it into the framebuffer, read it back, hand it to
// the sink through the bounded queue, whose writer thread smooths its edges (FXAA) and
// captions it before the sink encodes it (frame k+1 draws while frame k is finished and
// encoded), report progress; the times of each phase (with no queue, the smoothing and the
// caption are done on this thread and timed as readBack and caption).
#include <chrono>
#include <cstddef>
#include <functional>

#include "articula/render/framebuffer.hpp"
#include "articula/render/video_render.hpp"

namespace articula::render {

using VideoClock = std::chrono::steady_clock;
// Seconds from `mark` to now; moves `mark` to now (the phases' times).
double secondsSince(VideoClock::time_point& mark);

struct CaptionSpan {
    std::size_t offset = 0, length = 0;  // bytes of the caption text being spoken
};

struct FrameLoop {
    // Samples frame k (the caller keeps what it sampled for draw) and says which sound it is.
    std::function<CaptionSpan(std::size_t frame)> sample;
    // Draws the frame last sampled into the bound framebuffer.
    std::function<void()> draw;
    // Frame 0 was sampled already (a caller that needed it to set up), so sample(0) is skipped.
    bool firstSampled = false;
    CaptionSpan firstCaption;
};

// settings: caption, captionText, queueDepth. The framebuffer must be the current context's.
bool runFrameLoop(const VideoSettings& settings, Framebuffer& framebuffer, std::size_t frames,
                  const FrameLoop& loop, FrameSink& sink, const VideoProgress& progress,
                  VideoTimes& times, bool timed);

}  // namespace articula::render
