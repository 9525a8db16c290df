#pragma once
// What is heard, as a hidden WAV next to a video while ffmpeg muxes it into the video
// (`articula render`, the editor's Export video): ".<stem>.audio-<pid>.wav" in the output's
// folder, removed when this object goes, and registered as a pending temporary file
// (io/pending_temp_files.hpp) so Ctrl+C removes it too.
#include <memory>
#include <string>

#include "articula/audio/audio_clip.hpp"

namespace articula {

class PendingTempFile;

class TemporaryWav {
  public:
    // Writes `audio` (wav_writer.hpp). Throws as writeWav.
    TemporaryWav(const std::string& output, const AudioClip& audio);
    ~TemporaryWav();
    TemporaryWav(const TemporaryWav&) = delete;
    TemporaryWav& operator=(const TemporaryWav&) = delete;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
    std::unique_ptr<PendingTempFile> pending_;
};

}  // namespace articula
