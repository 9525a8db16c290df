#pragma once
// Where the playhead is while the phrase plays: on the sound's clock while its audio is heard,
// on the frame clock where there is no sound (no device, letters without audio, the rest
// padding before and after the clip). Window- and device-free, so the rule is tested without
// a sound card (tests/editor/playback_clock_test.cpp); the editor feeds it what the
// AudioPlayer reports and does what it answers.
//
// OpenAL reports a source's position once per mixing period (~20 ms), so a playhead set to it
// every frame would stand still for a frame and then jump. Between reports the playhead moves
// by the frame time at the playback speed and is pulled onto the reported position (a fifth
// of the difference a frame); a difference over kSnapSeconds (a seek, a device that stalled)
// is taken at once. While the sound plays the playhead never runs backwards.
#include <optional>

namespace articula::editor {

// Where a clip lies on the timeline: its sample 0 at `start`, its end at `end` (seconds).
struct SoundSpan {
    double start = 0.0, end = 0.0;
    bool operator==(const SoundSpan&) const = default;
};

class PlaybackClock {
  public:
    static constexpr double kSnapSeconds = 0.1;
    static constexpr double kPull = 0.2;  // of the difference to the sound, per frame
    // A started sound that reports no position for this long is given up (frame clock).
    static constexpr double kStartTimeout = 0.5;
    // A clip is not started this close to its end (nothing would be heard).
    static constexpr double kTail = 0.02;

    struct Frame {
        double playhead = 0.0;  // the timeline time in
        double dt = 0.0;        // seconds since the last frame
        double speed = 1.0;     // playback speed (the sound's pitch follows it)
        double duration = 0.0;  // the timeline's
        bool loop = false;
        std::optional<SoundSpan> span;  // the clip on the timeline (none: a silent phrase)
        bool device = false;            // a sound can be started
        std::optional<double> heard;    // the clip position heard now (seconds into the clip;
                                        // none: the sound is not playing)
    };
    enum class SoundCommand { None, Start, Stop };
    struct Step {
        double playhead = 0.0;
        bool playing = true;  // false: the end was reached without loop
        SoundCommand sound = SoundCommand::None;
        double startAt = 0.0;  // Start: seconds into the clip
        bool onSound = false;  // the playhead follows the sound this frame
    };

    // One frame of playback.
    Step advance(const Frame& f);
    // Playback stopped or paused (the caller stops the sound): the next advance starts afresh.
    void reset();

  private:
    std::optional<double> last_;     // the playhead advance() last returned
    bool soundOn_ = false;           // a Start was answered and the sound has not ended
    bool heardOnce_ = false;         // the started sound has reported a position
    bool passDone_ = false;          // the clip played to its end in this pass
    double waited_ = 0.0;            // seconds since Start without a reported position
    std::optional<SoundSpan> span_;  // the clip the sound was started for
};

}  // namespace articula::editor
