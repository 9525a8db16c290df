#pragma once
// Sound out of the editor through OpenAL Soft: one source fed from a queue of short buffers
// cut from an AudioClip, so a long clip costs no upfront upload and a start at any offset is
// immediate. The position heard is the queue's played samples plus the source's
// AL_SAMPLE_OFFSET (minus the output latency where AL_SOFT_source_latency reports it), which
// the playback clock follows (playback_clock.hpp).
//
// Where no device opens (alcOpenDevice returns null: no sound card, no server, Xvfb in CI)
// the player is silent: play() does nothing, heard() is none and the editor runs on the frame
// clock. The reason is kept for the status line and the Help window, and nothing is printed:
// the device probe's own messages (libasound's and OpenAL's on stderr) are muted while it runs.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "articula/audio/audio_clip.hpp"

namespace articula::editor {

class AudioPlayer {
  public:
    AudioPlayer();  // opens the default device, or none
    ~AudioPlayer();
    AudioPlayer(const AudioPlayer&) = delete;
    AudioPlayer& operator=(const AudioPlayer&) = delete;

    bool hasDevice() const { return context_ != nullptr; }
    // "OpenAL Soft: <device name>" or why there is no sound.
    const std::string& description() const { return description_; }

    // Plays `clip` from `seconds` into it at `speed` (the pitch: the sound is faster and
    // higher, like a tape). `length` limits how much is played (a scrub's grain). Replaces
    // what was playing.
    void play(std::shared_ptr<const AudioClip> clip, double seconds, double speed,
              std::optional<double> length = {});
    void stop();
    void setSpeed(double speed);
    // Keeps the queue filled; call every frame. A queue that ran dry (a frame that took longer
    // than the queued sound) is restarted where it stopped.
    void update();
    // The clip position heard now (seconds into the clip); none when nothing plays.
    std::optional<double> heard() const;
    bool playing() const { return clip_ != nullptr; }

  private:
    void queueMore();

    void* device_ = nullptr;   // ALCdevice*
    void* context_ = nullptr;  // ALCcontext*
    std::string description_;
    unsigned source_ = 0;
    std::vector<unsigned> buffers_;      // all of ours
    std::vector<unsigned> freeBuffers_;  // not queued
    bool latencyExtension_ = false;      // AL_SOFT_source_latency

    std::shared_ptr<const AudioClip> clip_;  // what plays (null: nothing)
    std::size_t queuedEnd_ = 0;              // the next sample to queue
    std::size_t stopAt_ = 0;                 // one past the last sample to play
    std::size_t headSample_ = 0;             // the first sample of the oldest queued buffer
    std::vector<std::size_t> queuedSizes_;   // samples per queued buffer, oldest first
    double speed_ = 1.0;
    std::vector<std::int16_t> scratch_;
};

}  // namespace articula::editor
