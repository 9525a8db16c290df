#pragma once
// A spoken phrase's frames as renderVideo draws them: frame k is the timeline at t = k / fps
// (timeline.hpp's frameTime), its deformed net from the engine's FrameSampler and the caption
// span of the sound being spoken. The one recipe of `articula render TEXT` and the editor's
// Export video.
#include "articula/head/muscle_field.hpp"
#include "articula/render/video_render.hpp"
#include "articula/speech/timeline.hpp"

namespace articula::render {

// Keeps references to timeline and field: both must outlive the sampler returned. Not
// thread-safe: call it from the rendering thread only (renderVideo does).
VideoSampler phraseFrames(const Timeline& timeline, const PoseField& field, double fps);

}  // namespace articula::render
