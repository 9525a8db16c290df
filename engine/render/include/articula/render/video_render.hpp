#pragma once
// A spoken phrase as video frames: the head at each frame's net rendered offscreen (EGL, a
// context of the calling thread's own), the caption drawn on the CPU, and the frames handed
// to a FrameSink through a bounded queue on a writer thread, so that frame k+1 renders while
// frame k is encoded. `articula render TEXT` and the editor's Export video both use it; what
// the face does at frame k comes from the caller (a sampler of its timeline).
#include <cstddef>
#include <functional>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "articula/head/head_model.hpp"
#include "articula/render/camera.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/screen_sampling.hpp"

namespace articula::render {

// What a sampler gives for frame k.
struct VideoFrameContent {
    std::vector<glm::dvec3> net;  // the deformed control net (nu*nv)
    // The sound being spoken, as bytes of VideoSettings::captionText.
    std::size_t captionOffset = 0, captionLength = 0;
};

struct VideoSettings {
    int width = 720, height = 720;
    ViewPreset view = ViewPreset::Front;
    bool controlNet = false;
    bool caption = true;
    std::string captionText;  // the phrase as typed
    // The tessellation: by default from the face's size on screen (screen_sampling.hpp) up
    // to the default 320x240; set it to force one (the benchmark's "before").
    std::optional<Sampling> sampling;
    int multisamples = 4;  // MSAA samples (0: none)
    // FXAA on each read-back frame (edge_smoothing.hpp): the cheap antialiasing, with
    // multisamples = 0, for a character's mesh.
    bool smoothEdges = false;
    glm::vec3 background{0.20f, 0.22f, 0.25f};  // behind a character's mesh (renderMeshVideo)
    std::size_t queueDepth = 3;  // frames waiting for the writer; 0 writes on this thread
};

// The camera of the phrase videos: the preset, closer, aimed at the mouth.
Camera videoCamera(ViewPreset view);

// Where the time went (seconds, wall clock on the rendering thread).
struct VideoTimes {
    double sample = 0, draw = 0, readBack = 0, caption = 0, queueWait = 0, finish = 0, total = 0;
    Sampling sampling;
};

using VideoSampler = std::function<void(std::size_t frame, VideoFrameContent& content)>;
// Called after each frame is handed on; returning false cancels.
using VideoProgress = std::function<bool(std::size_t done, std::size_t total)>;

// Renders frames 0..frames-1 into sink and finishes it. Returns false when progress asked to
// stop: the sink is then not finished (destroy it: a video leaves no file). Throws
// std::runtime_error (no GL, no font, the sink's errors) or std::invalid_argument (size).
bool renderVideo(const HeadModel& head, const VideoSettings& settings, std::size_t frames,
                 const VideoSampler& sampler, FrameSink& sink, const VideoProgress& progress = {},
                 VideoTimes* times = nullptr);

}  // namespace articula::render
