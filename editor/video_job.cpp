#include "video_job.hpp"

#include "articula/head/muscle_field.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/video_render.hpp"
#include "articula/speech/text_to_sounds.hpp"

namespace articula::editor {
namespace {

// The face at frame k: the timeline's state at t = k / fps, its net, the sound spoken.
// (The one place of the export that turns a frame number into what the renderer draws.)
void sampleFrame(const Timeline& timeline, const PoseField& field, double fps, std::size_t k,
                 std::vector<PoseWeight>& state, render::VideoFrameContent& out) {
    const double t = frameTime(k, fps);
    timeline.stateAt(t, state);
    field.net(state, out.net);
    const Sound& sound = timeline.sounds()[timeline.soundAt(t)].sound;
    out.captionOffset = sound.offset;
    out.captionLength = sound.length;
}

}  // namespace

VideoJob::VideoJob(VideoJobInput input) : input_(std::move(input)) {
    thread_ = std::thread([this] { run(); });
}

VideoJob::~VideoJob() {
    cancel_ = true;
    thread_.join();
}

std::string VideoJob::error() const {
    std::lock_guard lock(errorMutex_);
    return error_;
}

void VideoJob::run() {
    try {
        const PoseLibrary& lib = input_.library;
        TextOptions textOptions;
        textOptions.lenient = true;
        TimelineOptions timelineOptions;
        timelineOptions.blend = input_.blend;
        const Timeline timeline(lib, textToSounds(input_.text, lib, textOptions).sounds,
                                timelineOptions);
        const PoseField field(lib);
        const std::size_t frames = frameCount(timeline.duration(), input_.fps);
        total_ = frames;
        render::VideoSettings settings;
        settings.width = input_.width;
        settings.height = input_.height;
        settings.captionText = input_.text;
        std::vector<PoseWeight> state;
        // The sink is destroyed before the job says it finished: a cancelled video's
        // temporary file is gone by then.
        auto sink = render::openFrameSink(input_.output, input_.width, input_.height, input_.fps);
        const bool complete = render::renderVideo(
            lib.head, settings, frames,
            [&](std::size_t k, render::VideoFrameContent& c) {
                sampleFrame(timeline, field, input_.fps, k, state, c);
            },
            *sink,
            [&](std::size_t done, std::size_t) {
                done_ = done;
                return !cancel_;
            });
        sink.reset();
        cancelled_ = !complete;
    } catch (const std::exception& e) {
        std::lock_guard lock(errorMutex_);
        error_ = e.what();
    }
    finished_ = true;
}

}  // namespace articula::editor
