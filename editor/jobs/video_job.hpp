#pragma once
// Export video in the editor's own process: a worker thread with its own offscreen GL context
// (EGL, surfaceless: independent of the window's GLX context) renders the phrase with the
// engine's video renderer and frame sink, from a copy of the library and the phrase taken when
// the export starts, so editing during the export is safe. The editor polls progress() and
// may cancel(); a cancelled or failed video leaves no file (the sink writes to a temporary
// file renamed into place at the end).
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "articula/align/forced_alignment.hpp"
#include "articula/audio/audio_clip.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/speech/speech_options.hpp"
#include "articula/speech/timeline.hpp"
#include "jobs/background_job.hpp"

namespace articula::editor {

// What every export of the phrase speaks, taken on the editor's thread when the export
// starts (Editor::exportPhrase). Without a take: `text` (the spoken text, or an imported cue
// file's bytes) through the editor's options, as Speak makes the timeline. With an aligned
// take open: its transcript timed by its recording (AlignedRecordingSource, options.source
// Recording, no rest padding), the pipeline of `articula say|render|export --audio`, and
// what is heard is the recording.
struct ExportPhrase {
    std::string text;      // the text spoken (the take's transcript), the video's caption
    SpeechOptions speech;  // the editor's, as Speak uses them (a take's: see above)
    std::optional<Alignment> alignment;          // the take's alignment
    std::shared_ptr<const AudioClip> recording;  // the take's recording (with alignment)
    std::string recordingPath;                   // its file: cue files' soundFile
};

// The phrase's speech; Speech::audio is what is heard on the timeline's clock (the
// recording for a take, eSpeak's voice for the espeak source, none for the letter rules).
// Throws what speak() throws.
Speech speakExportPhrase(const ExportPhrase& phrase, const PoseLibrary& library);

struct VideoJobInput {
    PoseLibrary library;  // a copy: the document may change while the job runs
    ExportPhrase phrase;  // what is spoken and heard (muxed into a video)
    std::string output;   // .mp4 / .mkv / .mov, or a frames/%05d.png pattern
    int width = 720, height = 720;
    double fps = 30.0;
};

struct VideoJobResult {
    std::size_t frames = 0;
    bool withSound = false;  // the video carries what is heard
};

class VideoJob : public BackgroundJob<VideoJobInput, VideoJobResult> {
  public:
    explicit VideoJob(VideoJobInput input);  // starts the thread
    std::size_t framesDone() const { return progressDetail().done(); }
    std::size_t framesTotal() const { return progressDetail().total(); }
    bool withSound() const { return result().withSound; }  // after success
    const std::string& output() const { return input().output; }
};

}  // namespace articula::editor
