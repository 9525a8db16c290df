#include "video_job.hpp"

#include "articula/head/muscle_field.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/phrase_frames.hpp"
#include "articula/render/video_render.hpp"
#include "articula/speech/pipeline.hpp"

namespace articula::editor {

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
        const Speech speech = speak(input_.text, lib, input_.speech);
        const Timeline& timeline = speech.timeline;
        const PoseField field(lib);
        const std::size_t frames = frameCount(timeline.duration(), input_.fps);
        total_ = frames;
        render::VideoSettings settings;
        settings.width = input_.width;
        settings.height = input_.height;
        settings.captionText = input_.text;
        // The sink is destroyed before the job says it finished: a cancelled video's
        // temporary file is gone by then.
        auto sink = render::openFrameSink(input_.output, input_.width, input_.height, input_.fps);
        const bool complete = render::renderVideo(lib.head, settings, frames,
                                                  render::phraseFrames(timeline, field, input_.fps),
                                                  *sink, [&](std::size_t done, std::size_t) {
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
