#include "audio/playback_clock.hpp"

#include <algorithm>
#include <cmath>

namespace articula::editor {

void PlaybackClock::reset() {
    last_.reset();
    soundOn_ = heardOnce_ = passDone_ = false;
    waited_ = 0.0;
    span_.reset();
}

PlaybackClock::Step PlaybackClock::advance(const Frame& f) {
    Step s;
    const double t = f.playhead;
    // Someone else moved the playhead (Home, a click on the timeline), or the clip changed:
    // the sound starts again from there.
    const bool seek = last_ && std::abs(t - *last_) > 1e-9;
    if (seek || span_ != f.span) {
        if (soundOn_) s.sound = SoundCommand::Stop;
        soundOn_ = heardOnce_ = passDone_ = false;
        span_ = f.span;
    }
    double next = t + f.dt * f.speed;
    if (soundOn_ && f.span) {
        if (f.heard) {
            heardOnce_ = true;
            waited_ = 0.0;
            const double onSound = f.span->start + *f.heard;
            const double error = onSound - next;
            next = std::abs(error) > kSnapSeconds ? onSound : std::max(t, next + error * kPull);
            s.onSound = true;
        } else if (heardOnce_ || (waited_ += f.dt) > kStartTimeout) {
            // The clip played to its end (or never started): the frame clock from here.
            if (heardOnce_) next = std::max(next, f.span->end);
            soundOn_ = heardOnce_ = false;
            passDone_ = true;
        }
    }
    if (next >= f.duration) {
        if (soundOn_) s.sound = SoundCommand::Stop;
        soundOn_ = heardOnce_ = passDone_ = false;
        if (f.loop && f.duration > 0.0) {
            next = std::fmod(next, f.duration);
        } else {
            s.playhead = f.duration;
            s.playing = false;
            s.onSound = false;
            reset();
            return s;
        }
    }
    if (f.device && f.span && !soundOn_ && !passDone_ && next >= f.span->start &&
        next < f.span->end - kTail) {
        s.sound = SoundCommand::Start;
        s.startAt = next - f.span->start;
        soundOn_ = true;
        heardOnce_ = false;
        waited_ = 0.0;
    }
    s.playhead = next;
    last_ = next;
    return s;
}

}  // namespace articula::editor
