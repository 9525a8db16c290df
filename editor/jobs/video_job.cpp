#include "jobs/video_job.hpp"

#include <cstdio>

#include "articula/align/aligned_source.hpp"
#include "articula/audio/temporary_wav.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/phrase_frames.hpp"
#include "articula/render/video_render.hpp"
#include "articula/speech/pipeline.hpp"

namespace articula::editor {

Speech speakExportPhrase(const ExportPhrase& phrase, const PoseLibrary& library) {
    if (!phrase.alignment) return speak(phrase.text, library, phrase.speech);
    const AlignedRecordingSource source(*phrase.alignment, phrase.text);
    Speech speech = speak(phrase.text, library, phrase.speech, source);
    if (phrase.recording) speech.audio = *phrase.recording;  // on the timeline's clock: no padding
    return speech;
}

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
        const Speech speech = speakExportPhrase(input_.phrase, lib);
        const Timeline& timeline = speech.timeline;
        const PoseField field(lib);
        const std::size_t frames = frameCount(timeline.duration(), input_.fps);
        total_ = frames;
        render::VideoSettings settings;
        settings.width = input_.width;
        settings.height = input_.height;
        settings.captionText = input_.phrase.text;
        std::optional<TemporaryWav> wav;
        if (speech.audio && render::frameSinkKind(input_.output) == render::FrameSinkKind::Video)
            wav.emplace(input_.output, *speech.audio);
        withSound_ = wav.has_value();
        // The sink is destroyed before the job says it finished: a cancelled video's
        // temporary file is gone by then.
        auto sink = render::openFrameSink(input_.output, input_.width, input_.height, input_.fps,
                                          wav ? wav->path() : "");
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
