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

namespace {

VideoJobResult renderPhraseVideo(const VideoJobInput& input, JobControl& control) {
    const PoseLibrary& lib = input.library;
    const Speech speech = speakExportPhrase(input.phrase, lib);
    const Timeline& timeline = speech.timeline;
    const PoseField field(lib);
    VideoJobResult result;
    result.frames = frameCount(timeline.duration(), input.fps);
    control.setProgress(0, result.frames);
    render::VideoSettings settings;
    settings.width = input.width;
    settings.height = input.height;
    settings.captionText = input.phrase.text;
    std::optional<TemporaryWav> wav;
    if (speech.audio && render::frameSinkKind(input.output) == render::FrameSinkKind::Video)
        wav.emplace(input.output, *speech.audio);
    result.withSound = wav.has_value();
    // The sink is destroyed before the job says it finished: a cancelled video's temporary
    // file is gone by then.
    auto sink = render::openFrameSink(input.output, input.width, input.height, input.fps,
                                      wav ? wav->path() : "");
    const bool complete = render::renderVideo(lib.head, settings, result.frames,
                                              render::phraseFrames(timeline, field, input.fps),
                                              *sink, [&](std::size_t done, std::size_t total) {
                                                  control.setProgress(done, total);
                                                  return !control.cancelRequested();
                                              });
    sink.reset();
    if (!complete) throw JobCancelled();
    return result;
}

}  // namespace

VideoJob::VideoJob(VideoJobInput input) : BackgroundJob(std::move(input), &renderPhraseVideo) {}

}  // namespace articula::editor
