#include "articula/speech/timeline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "speech_test_library.hpp"

namespace articula {
namespace {

using test::kA;
using test::kM;
using test::kO;
using test::kRest;
using test::speechTestLibrary;

constexpr double kTol = 1e-12;

Timeline makeTimeline(const PoseLibrary& lib, std::string_view text, BlendMode blend,
                      double padding = 0.2) {
    TimelineOptions options;
    options.blend = blend;
    options.restPadding = padding;
    return Timeline(lib, textToSounds(text, lib).sounds, options);
}

std::map<int, double> asMap(const std::vector<PoseWeight>& state) {
    std::map<int, double> m;
    for (const PoseWeight& w : state) {
        EXPECT_EQ(m.count(w.pose), 0u) << "pose " << w.pose << " listed twice";
        EXPECT_NE(w.weight, 0.0);
        m[w.pose] = w.weight;
    }
    return m;
}

// Expects the state at t to be exactly `expected` (pose -> weight), to kTol.
void expectState(const Timeline& tl, double t, std::map<int, double> expected) {
    const std::map<int, double> got = asMap(tl.stateAt(t));
    ASSERT_EQ(got.size(), expected.size()) << "at t = " << t;
    for (const auto& [pose, weight] : expected) {
        ASSERT_TRUE(got.count(pose)) << "pose " << pose << " missing at t = " << t;
        EXPECT_NEAR(got.at(pose), weight, kTol) << "pose " << pose << " at t = " << t;
    }
}

// The time a fraction f into sound k.
double at(const Timeline& tl, std::size_t k, double f) {
    const TimedSound& s = tl.sounds()[k];
    return s.start + f * (s.end - s.start);
}

TEST(Timeline, MamaIsFourSoundsBetweenTwoRests) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "мама", BlendMode::Linear);
    ASSERT_EQ(tl.sounds().size(), 6u);
    EXPECT_NEAR(tl.duration(), 0.2 + 4 * 0.2 + 0.2, kTol);
    const char* keys[] = {"rest", "м", "а", "м", "а", "rest"};
    for (std::size_t k = 0; k < 6; ++k) {
        const TimedSound& s = tl.sounds()[k];
        EXPECT_EQ(s.sound.key, keys[k]);
        EXPECT_NEAR(s.start, 0.2 * k, kTol);
        EXPECT_NEAR(s.end, 0.2 * (k + 1), kTol);
        if (k > 0) {
            EXPECT_EQ(s.start, tl.sounds()[k - 1].end);  // contiguous, exactly
        }
        // Whole nanoseconds: the ends are the doubles nearest 0.6 etc., not 0.6000000000000001.
        const double ends[] = {0.2, 0.4, 0.6, 0.8, 1.0, 1.2};
        EXPECT_EQ(s.end, ends[k]);
    }
    EXPECT_EQ(tl.sounds().front().sound.kind, Sound::Kind::Rest);
    EXPECT_EQ(tl.sounds().back().sound.kind, Sound::Kind::Rest);
    EXPECT_EQ(tl.sounds().back().sound.offset, 8u);  // the end of the text
    EXPECT_EQ(tl.sounds()[2].sound.offset, 2u);
}

TEST(Timeline, SoundAtUsesHalfOpenIntervalsAndClamps) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "мама", BlendMode::Linear);
    EXPECT_EQ(tl.soundAt(-1.0), 0u);
    EXPECT_EQ(tl.soundAt(0.0), 0u);
    EXPECT_EQ(tl.soundAt(std::nextafter(tl.sounds()[1].start, 0.0)), 0u);
    EXPECT_EQ(tl.soundAt(tl.sounds()[1].start), 1u);
    EXPECT_EQ(tl.soundAt(at(tl, 3, 0.5)), 3u);
    EXPECT_EQ(tl.soundAt(tl.duration()), 5u);
    EXPECT_EQ(tl.soundAt(1e9), 5u);
    EXPECT_EQ(tl.soundAt(std::nan("")), 0u);
}

TEST(Timeline, LinearMovesFromTheStartStateToThePoseReachedAtTheEnd) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "мама", BlendMode::Linear);
    expectState(tl, 0.0, {{kRest, 1.0}});
    expectState(tl, at(tl, 0, 0.5), {{kRest, 1.0}});        // rest to rest
    expectState(tl, tl.sounds()[1].start, {{kRest, 1.0}});  // м starts from rest
    expectState(tl, at(tl, 1, 0.5), {{kRest, 0.5}, {kM, 0.5}});
    expectState(tl, at(tl, 1, 0.25), {{kRest, 0.75}, {kM, 0.25}});
    expectState(tl, tl.sounds()[2].start, {{kM, 1.0}});  // м reached at its end
    expectState(tl, at(tl, 2, 0.25), {{kM, 0.75}, {kA, 0.25}});
    expectState(tl, at(tl, 5, 0.5), {{kA, 0.5}, {kRest, 0.5}});
    expectState(tl, tl.duration(), {{kRest, 1.0}});
    expectState(tl, 99.0, {{kRest, 1.0}});
}

TEST(Timeline, EasedUsesSmoothstepInTime) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "мама", BlendMode::Eased);
    const double s = 0.25 * 0.25 * (3 - 2 * 0.25);  // 0.15625
    expectState(tl, at(tl, 2, 0.25), {{kM, 1 - s}, {kA, s}});
    expectState(tl, at(tl, 2, 0.5), {{kM, 0.5}, {kA, 0.5}});
    expectState(tl, at(tl, 2, 0.75), {{kM, s}, {kA, 1 - s}});
    expectState(tl, tl.sounds()[2].start, {{kM, 1.0}});
    expectState(tl, tl.sounds()[3].start, {{kA, 1.0}});
}

TEST(Timeline, HoldSwitchesAtTheIntervalStart) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "мама", BlendMode::Hold);
    expectState(tl, std::nextafter(tl.sounds()[1].start, 0.0), {{kRest, 1.0}});
    expectState(tl, tl.sounds()[1].start, {{kM, 1.0}});
    expectState(tl, at(tl, 1, 0.5), {{kM, 1.0}});
    expectState(tl, std::nextafter(tl.sounds()[2].start, 0.0), {{kM, 1.0}});
    expectState(tl, tl.sounds()[2].start, {{kA, 1.0}});
    expectState(tl, tl.duration(), {{kRest, 1.0}});
}

TEST(Timeline, DominanceOfTwoSoundsFollowsCohenMassaro) {
    // No padding: м [0, 0.2) centred at 0.1, а [0.2, 0.4) centred at 0.3.
    PoseLibrary lib = speechTestLibrary();
    {
        const Timeline tl = makeTimeline(lib, "ма", BlendMode::Dominance, 0.0);
        expectState(tl, 0.2, {{kM, 0.5}, {kA, 0.5}});  // equal distance, equal rates
        const double dm = std::exp(-12 * 0.05), da = std::exp(-12 * 0.15);  // t = 0.15
        expectState(tl, 0.15, {{kM, dm / (dm + da)}, {kA, da / (dm + da)}});
    }
    lib.poses[kM].dominance = Dominance{2.0, 12.0, 12.0};
    expectState(makeTimeline(lib, "ма", BlendMode::Dominance, 0.0), 0.2,
                {{kM, 2.0 / 3}, {kA, 1.0 / 3}});
    lib.poses[kM].dominance = Dominance{1.0, 12.0, 24.0};  // м decays twice as fast
    {
        const double dm = std::exp(-24 * 0.1), da = std::exp(-12 * 0.1);
        expectState(makeTimeline(lib, "ма", BlendMode::Dominance, 0.0), 0.2,
                    {{kM, dm / (dm + da)}, {kA, da / (dm + da)}});
    }
    // theta = 2: D = exp(-rate * |t - c|^2).
    lib.poses[kM].dominance.reset();
    TimelineOptions options;
    options.blend = BlendMode::Dominance;
    options.restPadding = 0.0;
    options.dominanceShape = 2.0;
    const Timeline squared(lib, textToSounds("ма", lib).sounds, options);
    const double dm = std::exp(-12 * 0.08 * 0.08), da = std::exp(-12 * 0.12 * 0.12);  // t=0.18
    expectState(squared, 0.18, {{kM, dm / (dm + da)}, {kA, da / (dm + da)}});
}

TEST(Timeline, DominanceMatchesTheFullSumOverEverySound) {
    PoseLibrary lib = speechTestLibrary();
    lib.poses[kA].dominance = Dominance{0.7, 8.0, 15.0};
    lib.poses[kO].dominance = Dominance{1.5, 20.0, 6.0};
    const Timeline tl = makeTimeline(lib, "мама мыло, ёлка. ама", BlendMode::Dominance);
    const double padding = tl.sounds().front().end, end = tl.duration();
    for (double t = 0.0; t <= tl.duration(); t += 0.0371) {
        std::map<int, double> expected;
        double total = 0;
        for (const TimedSound& s : tl.sounds()) {
            const Pose& pose = lib.poses[s.sound.pose];
            const Dominance d = pose.dominance.value_or(Dominance{});
            const double c = (s.start + s.end) / 2;
            const double D = d.strength * std::exp(-(t < c ? d.rise : d.decay) * std::abs(t - c));
            expected[s.target] += D;
            total += D;
        }
        // The fade to exact rest within the padding at both ends.
        const double w = t < padding ? t / padding : t > end - padding ? (end - t) / padding : 1;
        for (auto& [pose, weight] : expected) weight *= w;
        expected[kRest] += (1 - w) * total;
        const std::map<int, double> got = asMap(tl.stateAt(t));
        double sum = 0;
        for (const auto& [pose, weight] : got) {
            EXPECT_NEAR(weight, expected[pose] / total, 1e-5) << "pose " << pose << " t " << t;
            sum += weight;
        }
        EXPECT_NEAR(sum, 1.0, kTol);
        for (const auto& [pose, weight] : expected)
            if (weight / total > 1e-5) {
                EXPECT_TRUE(got.count(pose)) << pose << " at " << t;
            }
    }
}

TEST(Timeline, DominanceStartsAndEndsAtExactRest) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "ма", BlendMode::Dominance);
    expectState(tl, 0.0, {{kRest, 1.0}});
    expectState(tl, tl.duration(), {{kRest, 1.0}});
    // Mid-padding: half the dominance blend, half rest.
    const double t = 0.1;
    const double dr = std::exp(0.0), dm = std::exp(-12 * 0.2), da = std::exp(-12 * 0.4),
                 de = std::exp(-12 * 0.6), total = dr + dm + da + de;
    expectState(
        tl, t,
        {{kRest, 0.5 + 0.5 * (dr + de) / total}, {kM, 0.5 * dm / total}, {kA, 0.5 * da / total}});
    // From the end of the first padding on, the pure dominance blend.
    const Timeline bare = makeTimeline(lib, "ма", BlendMode::Dominance, 0.0);
    EXPECT_GT(asMap(bare.stateAt(0.0)).at(kA), 0.0);  // anticipation without padding
}

TEST(Timeline, MinHoldLengthensShortSoundsAndShiftsTheRest) {
    PoseLibrary lib = speechTestLibrary();
    lib.poses[kO].minHold = 0.35;
    lib.poses[kM].minHold = 0.1;  // shorter than the sound: no effect
    const Timeline tl = makeTimeline(lib, "мом", BlendMode::Hold);
    ASSERT_EQ(tl.sounds().size(), 5u);
    EXPECT_NEAR(tl.sounds()[1].end, 0.4, kTol);
    EXPECT_NEAR(tl.sounds()[2].start, 0.4, kTol);
    EXPECT_NEAR(tl.sounds()[2].end, 0.75, kTol);  // о lasts its minHold
    EXPECT_NEAR(tl.sounds()[3].start, 0.75, kTol);
    EXPECT_NEAR(tl.duration(), 1.15, kTol);
    expectState(tl, 0.74, {{kO, 1.0}});
    // Linear: the movement towards о takes the whole lengthened interval.
    const Timeline linear = makeTimeline(lib, "мом", BlendMode::Linear);
    expectState(linear, 0.4 + 0.35 / 2, {{kM, 0.5}, {kO, 0.5}});
    // minHold is not divided by the rate.
    TextOptions fast;
    fast.rate = 4.0;
    const Timeline quick(lib, textToSounds("мом", lib, fast).sounds);
    EXPECT_NEAR(quick.sounds()[1].end - quick.sounds()[1].start, 0.1, kTol);
    EXPECT_NEAR(quick.sounds()[2].end - quick.sounds()[2].start, 0.35, kTol);
}

TEST(Timeline, SoftSignKeepsThePreviousShape) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "мьа", BlendMode::Linear);
    ASSERT_EQ(tl.sounds().size(), 5u);
    EXPECT_EQ(tl.sounds()[2].sound.key, "ь");
    EXPECT_EQ(tl.sounds()[2].target, kM);
    expectState(tl, at(tl, 2, 0.5), {{kM, 1.0}});  // held, not moving towards ь
    expectState(tl, at(tl, 3, 0.5), {{kM, 0.5}, {kA, 0.5}});
    const Timeline first = makeTimeline(lib, "ьа", BlendMode::Hold);
    EXPECT_EQ(first.sounds()[1].target, kRest);  // nothing before it: rest
    expectState(first, at(first, 1, 0.5), {{kRest, 1.0}});
}

TEST(Timeline, PausesReturnTowardsRest) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "м, а", BlendMode::Linear);
    ASSERT_EQ(tl.sounds().size(), 5u);
    EXPECT_EQ(tl.sounds()[2].sound.kind, Sound::Kind::Pause);
    EXPECT_NEAR(tl.sounds()[2].end - tl.sounds()[2].start, 0.25, kTol);
    expectState(tl, at(tl, 2, 0.5), {{kM, 0.5}, {kRest, 0.5}});
    expectState(tl, at(tl, 3, 0.5), {{kRest, 0.5}, {kA, 0.5}});
}

TEST(Timeline, EmptyTextIsAShortRestOnlyTimeline) {
    const PoseLibrary lib = speechTestLibrary();
    const Timeline tl = makeTimeline(lib, "", BlendMode::Dominance);
    ASSERT_EQ(tl.sounds().size(), 2u);
    EXPECT_NEAR(tl.duration(), 0.4, kTol);
    for (double t : {0.0, 0.1, 0.2, 0.4}) expectState(tl, t, {{kRest, 1.0}});
    EXPECT_EQ(frameCount(tl.duration(), 30), 13u);
    const Timeline bare = makeTimeline(lib, "", BlendMode::Linear, 0.0);
    ASSERT_EQ(bare.sounds().size(), 1u);
    EXPECT_EQ(bare.duration(), 0.0);
    EXPECT_EQ(frameCount(bare.duration(), 30), 1u);
    expectState(bare, 0.0, {{kRest, 1.0}});
}

TEST(Timeline, WithoutARestPoseRestIsLeftOutOfTheBlend) {
    PoseLibrary lib = speechTestLibrary();
    lib.poses.erase(lib.poses.begin());  // indices shift down by one
    const Timeline tl = makeTimeline(lib, "м", BlendMode::Linear);
    EXPECT_EQ(tl.sounds()[0].target, -1);
    EXPECT_TRUE(tl.stateAt(0.1).empty());
    expectState(tl, at(tl, 1, 0.5), {{kM - 1, 0.5}});
    expectState(tl, tl.sounds()[2].start, {{kM - 1, 1.0}});
}

TEST(Timeline, RefusesBadInput) {
    const PoseLibrary lib = speechTestLibrary();
    TimelineOptions options;
    options.restPadding = -0.1;
    EXPECT_THROW(Timeline(lib, {}, options), std::invalid_argument);
    std::vector<Sound> sounds = textToSounds("м", lib).sounds;
    sounds[0].pose = 99;
    EXPECT_THROW(Timeline(lib, sounds), std::invalid_argument);
    sounds[0].pose = kM;
    sounds[0].duration = -1;
    EXPECT_THROW(Timeline(lib, sounds), std::invalid_argument);
    PoseLibrary bad = lib;
    bad.poses[kM].dominance = Dominance{1.0, 0.0, 12.0};
    options = {};
    options.blend = BlendMode::Dominance;
    EXPECT_THROW(Timeline(bad, textToSounds("м", bad).sounds, options), std::invalid_argument);
    options.blend = BlendMode::Linear;
    EXPECT_NO_THROW(Timeline(bad, textToSounds("м", bad).sounds, options));
}

TEST(Timeline, FrameCountSamplesFromZeroToTheEnd) {
    EXPECT_EQ(frameCount(1.2, 30), 37u);
    EXPECT_EQ(frameCount(0.0, 30), 1u);
    EXPECT_EQ(frameCount(1.0 / 3, 3), 2u);
    EXPECT_EQ(frameCount(0.999, 1), 1u);
    EXPECT_EQ(frameTime(36, 30), 1.2);
    EXPECT_THROW(frameCount(1.0, 0), std::invalid_argument);
    EXPECT_THROW(frameCount(-1.0, 30), std::invalid_argument);
}

TEST(Timeline, BlendModeNamesRoundTrip) {
    for (BlendMode m : {BlendMode::Linear, BlendMode::Eased, BlendMode::Hold, BlendMode::Dominance})
        EXPECT_EQ(parseBlendMode(blendModeName(m)), m);
    EXPECT_FALSE(parseBlendMode("cubic").has_value());
}

}  // namespace
}  // namespace articula
