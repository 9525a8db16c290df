// The playback clock (playback_clock.hpp): the playhead on the sound's clock while a clip is
// heard, on the frame clock elsewhere, started, stopped and restarted where it should be.
#include "audio/playback_clock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <vector>

namespace articula::editor {
namespace {

using Command = PlaybackClock::SoundCommand;

// A sound device as OpenAL behaves: the position advances with the wall clock at the speed,
// but is reported only once per mixing period (quantized to whole periods), late by a
// fixed output latency.
struct FakeSound {
    double period = 1024.0 / 48000.0;  // ~21 ms
    double latency = 0.04;
    double clipLength = 1.0;
    bool on = false;
    double startAt = 0.0, startedWall = 0.0;
    double speed = 1.0;
    int starts = 0;

    double truePosition(double wall) const { return startAt + (wall - startedWall) * speed; }
    std::optional<double> heard(double wall) const {
        if (!on) return std::nullopt;
        const double mixed = std::floor((wall - startedWall) / period) * period;
        const double p = startAt + mixed * speed;
        if (p >= clipLength) return std::nullopt;  // played out
        return std::max(0.0, p - latency * speed);
    }
    void apply(const PlaybackClock::Step& s, double wall) {
        if (s.sound == Command::Stop) on = false;
        if (s.sound == Command::Start) {
            on = true;
            startAt = s.startAt;
            startedWall = wall;
            ++starts;
        }
    }
};

PlaybackClock::Frame frame(double playhead, double dt, double duration,
                           std::optional<SoundSpan> span, bool device, std::optional<double> heard,
                           double speed = 1.0, bool loop = false) {
    PlaybackClock::Frame f;
    f.playhead = playhead;
    f.dt = dt;
    f.speed = speed;
    f.duration = duration;
    f.loop = loop;
    f.span = span;
    f.device = device;
    f.heard = heard;
    return f;
}

TEST(PlaybackClock, WithoutSoundTheFrameClockRunsAndStopsAtTheEnd) {
    PlaybackClock clock;
    double t = 0.0;
    int frames = 0;
    for (bool playing = true; playing; ++frames) {
        const auto s = clock.advance(frame(t, 0.1, 1.0, SoundSpan{0.2, 0.8}, false, {}, 0.5));
        EXPECT_EQ(s.sound, Command::None);  // no device: never started
        EXPECT_FALSE(s.onSound);
        t = s.playhead;
        playing = s.playing;
    }
    EXPECT_EQ(t, 1.0);
    EXPECT_EQ(frames, 20);  // 1 s at half speed in 0.1 s frames
}

TEST(PlaybackClock, LoopsOnTheFrameClock) {
    PlaybackClock clock;
    const auto s = clock.advance(frame(0.95, 0.1, 1.0, std::nullopt, true, {}, 1.0, true));
    EXPECT_TRUE(s.playing);
    EXPECT_NEAR(s.playhead, 0.05, 1e-12);
}

// The clip from 0.2 s to 1.2 s of a 1.4 s timeline, played at 60 fps with uneven frames: the
// sound starts where the playhead enters the clip, and from then the playhead follows what is
// heard: never more than a mixing period off it, never backwards, though the reports come in
// 21 ms steps.
void followsTheSound(double speed) {
    PlaybackClock clock;
    FakeSound sound;
    sound.speed = speed;
    const SoundSpan span{0.2, 1.2};
    double wall = 0.0, t = 0.0, maxError = 0.0, settledAt = -1.0;
    bool playing = true;
    for (int k = 0; playing && k < 100000; ++k) {
        const double dt = (k % 3 == 0) ? 0.025 : 0.0125;  // 40 and 80 fps, mixed
        wall += dt;
        const auto s = clock.advance(frame(t, dt, 1.4, span, true, sound.heard(wall), speed));
        sound.apply(s, wall);
        ASSERT_GE(s.playhead, t - 1e-12) << "backwards at frame " << k;
        if (s.sound == Command::Start) {
            EXPECT_NEAR(s.startAt, 0.0, dt * speed + 1e-9);  // entered the clip this frame
            EXPECT_GE(s.playhead, span.start);
        }
        if (s.onSound && sound.on) {
            if (settledAt < 0) settledAt = wall + 0.25;
            // What is heard now: the true position minus the latency.
            const double heardNow = span.start + sound.truePosition(wall) - sound.latency * speed;
            if (wall > settledAt) maxError = std::max(maxError, std::abs(s.playhead - heardNow));
        }
        t = s.playhead;
        playing = s.playing;
    }
    EXPECT_FALSE(playing);
    EXPECT_EQ(t, 1.4);
    EXPECT_EQ(sound.starts, 1);  // started once, not again after it played out
    EXPECT_GT(settledAt, 0.0);
    EXPECT_LT(maxError, sound.period * speed + 0.004) << "speed " << speed;
}

TEST(PlaybackClock, FollowsTheSoundAtFullSpeed) {
    followsTheSound(1.0);
}
TEST(PlaybackClock, FollowsTheSoundAtHalfSpeed) {
    followsTheSound(0.5);
}
TEST(PlaybackClock, FollowsTheSoundAtDoubleSpeed) {
    followsTheSound(2.0);
}

TEST(PlaybackClock, ASoundRunningLateHoldsThePlayheadInsteadOfJumpingBack) {
    PlaybackClock clock;
    const SoundSpan span{0.0, 10.0};
    auto s = clock.advance(frame(1.0, 0.016, 10.0, span, true, {}));
    ASSERT_EQ(s.sound, Command::Start);
    // The sound reports 50 ms behind the frame clock (output latency): the playhead waits.
    const double before = s.playhead;
    s = clock.advance(frame(s.playhead, 0.016, 10.0, span, true, 0.97));
    EXPECT_TRUE(s.onSound);
    EXPECT_GE(s.playhead, before);
    EXPECT_LT(s.playhead, before + 0.016);
}

TEST(PlaybackClock, ASeekRestartsTheSoundWhereThePlayheadWasPut) {
    PlaybackClock clock;
    const SoundSpan span{0.2, 3.0};
    auto s = clock.advance(frame(0.5, 0.016, 4.0, span, true, {}));
    ASSERT_EQ(s.sound, Command::Start);
    EXPECT_NEAR(s.startAt, 0.316, 1e-12);
    s = clock.advance(frame(s.playhead, 0.016, 4.0, span, true, 0.33));
    EXPECT_EQ(s.sound, Command::None);
    // Home: the playhead back to 0, before the clip: the sound stops, the frame clock runs.
    s = clock.advance(frame(0.0, 0.016, 4.0, span, true, 0.35));
    EXPECT_EQ(s.sound, Command::Stop);
    EXPECT_FALSE(s.onSound);
    EXPECT_NEAR(s.playhead, 0.016, 1e-12);
    // A click at 2 s: the sound starts again there.
    s = clock.advance(frame(2.0, 0.016, 4.0, span, true, {}));
    EXPECT_EQ(s.sound, Command::Start);
    EXPECT_NEAR(s.startAt, 1.816, 1e-12);
}

TEST(PlaybackClock, ALoopStartsTheSoundAgain) {
    PlaybackClock clock;
    const SoundSpan span{0.0, 1.0};
    auto s = clock.advance(frame(0.0, 0.016, 1.2, span, true, {}, 1.0, true));
    ASSERT_EQ(s.sound, Command::Start);
    // A sound exactly on time, until the clip ends; then the rest padding on the frame clock,
    // and the clip is not restarted.
    int starts = 0;
    while (s.playhead < 1.15) {
        const std::optional<double> heard =
            s.playhead < 1.0 ? std::optional<double>(s.playhead) : std::nullopt;
        s = clock.advance(frame(s.playhead, 0.016, 1.2, span, true, heard, 1.0, true));
        starts += s.sound == Command::Start;
    }
    EXPECT_EQ(starts, 0);
    EXPECT_FALSE(s.onSound);
    // Wrapping round: the clip again from (about) its start.
    while (s.playhead > 0.5) {
        s = clock.advance(frame(s.playhead, 0.016, 1.2, span, true, std::nullopt, 1.0, true));
        EXPECT_TRUE(s.playing);
        starts += s.sound == Command::Start;
    }
    EXPECT_EQ(starts, 1);
    EXPECT_LT(s.playhead, 0.016);
}

TEST(PlaybackClock, ASoundThatNeverStartsIsGivenUpOnce) {
    PlaybackClock clock;
    const SoundSpan span{0.0, 5.0};
    double t = 0.0;
    int starts = 0;
    for (int k = 0; k < 100; ++k) {
        const auto s = clock.advance(frame(t, 0.02, 5.0, span, true, std::nullopt));
        starts += s.sound == Command::Start;
        t = s.playhead;
    }
    EXPECT_EQ(starts, 1);
    EXPECT_NEAR(t, 2.0, 1e-9);  // the frame clock all along
}

TEST(PlaybackClock, ANewClipRestartsTheSound) {
    PlaybackClock clock;
    auto s = clock.advance(frame(0.5, 0.01, 4.0, SoundSpan{0.0, 3.0}, true, {}));
    ASSERT_EQ(s.sound, Command::Start);
    s = clock.advance(frame(s.playhead, 0.01, 4.0, SoundSpan{0.0, 2.0}, true, 0.5));
    EXPECT_EQ(s.sound, Command::Start);  // stop the old, start the new from the playhead
    EXPECT_NEAR(s.startAt, 0.52, 1e-12);
}

}  // namespace
}  // namespace articula::editor
