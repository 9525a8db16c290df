#pragma once
// Export video in the editor's own process: a worker thread with its own offscreen GL context
// (EGL, surfaceless: independent of the window's GLX context) renders the phrase with the
// engine's video renderer and frame sink, from a copy of the library and the phrase taken when
// the export starts, so editing during the export is safe. The editor polls progress() and
// may cancel(); a cancelled or failed video leaves no file (the sink writes to a temporary
// file renamed into place at the end).
#include <atomic>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

#include "articula/head/pose_library.hpp"
#include "articula/speech/speech_options.hpp"
#include "articula/speech/timeline.hpp"

namespace articula::editor {

struct VideoJobInput {
    PoseLibrary library;   // a copy: the document may change while the job runs
    std::string text;      // the phrase
    SpeechOptions speech;  // the editor's, as Speak and the track export use them
    std::string output;    // .mp4 / .mkv / .mov, or a frames/%05d.png pattern
    int width = 720, height = 720;
    double fps = 30.0;
};

class VideoJob {
  public:
    explicit VideoJob(VideoJobInput input);  // starts the thread
    ~VideoJob();                             // cancels and waits for the thread
    VideoJob(const VideoJob&) = delete;
    VideoJob& operator=(const VideoJob&) = delete;

    void cancel() { cancel_ = true; }
    bool finished() const { return finished_; }
    std::size_t framesDone() const { return done_; }
    std::size_t framesTotal() const { return total_; }
    // After finished(): what happened (error() is empty on success and on cancel).
    bool cancelled() const { return cancelled_; }
    std::string error() const;
    const std::string& output() const { return input_.output; }

  private:
    void run();
    VideoJobInput input_;
    std::atomic<bool> cancel_{false}, finished_{false}, cancelled_{false};
    std::atomic<std::size_t> done_{0}, total_{0};
    mutable std::mutex errorMutex_;
    std::string error_;
    std::thread thread_;
};

}  // namespace articula::editor
