// The FrameSampler against the whole-net recipe it replaces: the probe-only landmarks equal
// MouthMeter on PoseField::net to 1e-12 over every frame of a real phrase with the shipped
// poses/ru.json, in every blend mode; amplitudes and net are the PoseField's.
#include "articula/speech/frame_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "articula/library/library_io.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/speech/track_export.hpp"

namespace articula {
namespace {

const PoseLibrary& ru() {
    static const PoseLibrary lib = [] {
        const LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
        if (!r.ok()) throw std::runtime_error("poses/ru.json does not load");
        return *r.library;
    }();
    return lib;
}

constexpr const char* kPhrase =
    "Съешь же ещё этих мягких французских булок, да выпей чаю! Широкая электрификация южных "
    "губерний — и щётка, и вьюга.";

class EveryBlend : public ::testing::TestWithParam<BlendMode> {};

TEST_P(EveryBlend, ProbeLandmarksEqualTheWholeNetMeasuredFrameByFrame) {
    SpeechOptions options;
    options.blend = GetParam();
    const Speech speech = speak(kPhrase, ru(), options);
    const PoseField field(ru());
    const MouthMeter meter(ru().head);
    FrameSampler probes(speech.timeline, field);  // the defaults: probes, no net
    const double fps = 90;                        // every sound sampled many times over
    const std::size_t frames = frameCount(speech.timeline.duration(), fps);
    ASSERT_GT(frames, 500u);
    std::vector<PoseWeight> state;
    std::vector<glm::dvec3> net;
    double worst = 0.0, largestOpen = 0.0, smallestOpen = 1e9;
    for (std::size_t k = 0; k < frames; ++k) {
        const double t = frameTime(k, fps);
        probes.sample(t);
        speech.timeline.stateAt(t, state);
        field.net(state, net);
        const MouthMetrics want = meter.measure(net);
        const MouthMetrics got = probes.mouth();
        worst = std::max({worst, std::fabs(got.open - want.open), std::fabs(got.width - want.width),
                          std::fabs(got.protrusion - want.protrusion)});
        largestOpen = std::max(largestOpen, want.open);
        smallestOpen = std::min(smallestOpen, want.open);
        ASSERT_EQ(probes.sound(), speech.timeline.soundAt(t));
        ASSERT_TRUE(probes.net().empty()) << "the net is not evaluated unless asked";
    }
    EXPECT_LT(worst, 1e-12);
    // The phrase really moves the mouth (the comparison is not of a face at rest).
    EXPECT_GT(largestOpen - smallestOpen, 0.05);
}

INSTANTIATE_TEST_SUITE_P(FrameSampler, EveryBlend,
                         ::testing::Values(BlendMode::Linear, BlendMode::Eased, BlendMode::Hold,
                                           BlendMode::Dominance),
                         [](const auto& info) { return std::string(blendModeName(info.param)); });

TEST(FrameSampler, GivesThePoseFieldsAmplitudesAndNetWhenAsked) {
    SpeechOptions options;
    options.blend = BlendMode::Dominance;
    const Speech speech = speak("мама мыла раму", ru(), options);
    const PoseField field(ru());
    SamplerOptions all;
    all.net = true;
    all.landmarkPath = LandmarkPath::FullNet;
    FrameSampler sampler(speech.timeline, field, all);
    for (const double t : {0.0, 0.31, 0.77, 1.5, speech.timeline.duration()}) {
        sampler.sample(t);
        const std::vector<PoseWeight> state = speech.timeline.stateAt(t);
        ASSERT_EQ(sampler.state().size(), state.size());
        const std::vector<MuscleActivation> amps = field.amplitudes(state);
        ASSERT_EQ(sampler.amplitudes().size(), amps.size());
        for (std::size_t m = 0; m < amps.size(); ++m) {
            EXPECT_EQ(sampler.amplitudes()[m].alpha0, amps[m].alpha0);
            EXPECT_EQ(sampler.amplitudes()[m].beta0, amps[m].beta0);
            EXPECT_EQ(sampler.amplitudes()[m].r0, amps[m].r0);
        }
        const std::vector<glm::dvec3> net = field.net(state);
        ASSERT_EQ(sampler.net().size(), net.size());
        for (std::size_t p = 0; p < net.size(); ++p) ASSERT_EQ(sampler.net()[p], net[p]);
        EXPECT_EQ(sampler.mouth().open, MouthMeter(ru().head).measure(net).open);
    }
    SamplerOptions none;
    none.amplitudes = none.landmarks = false;
    FrameSampler bare(speech.timeline, field, none);
    bare.sample(0.5);
    EXPECT_TRUE(bare.amplitudes().empty());
    EXPECT_TRUE(bare.net().empty());
    EXPECT_EQ(bare.mouth().open, 0.0);
    EXPECT_EQ(bare.sound(), speech.timeline.soundAt(0.5));
}

// The old whole-net path and the probes write the same track (numbers read back agree).
TEST(FrameSampler, WriteTrackOnTheProbesMatchesTheWholeNetTrack) {
    const Speech speech = speak("Привет, мир!", ru());
    const PoseField field(ru());
    const TrackHeader header = makeTrackHeader(ru(), speech.timeline, 30, "ru");
    auto write = [&](LandmarkPath path) {
        std::ostringstream out;
        TrackOptions options;
        options.landmarkPath = path;
        writeTrack(speech.timeline, field, header, *makeTrackWriter(TrackFormat::Json, out),
                   options);
        return nlohmann::json::parse(out.str());
    };
    const nlohmann::json probes = write(LandmarkPath::Probes);
    const nlohmann::json full = write(LandmarkPath::FullNet);
    ASSERT_EQ(probes["frames"].size(), full["frames"].size());
    ASSERT_GT(probes["frames"].size(), 30u);
    for (std::size_t k = 0; k < full["frames"].size(); ++k) {
        const auto& a = probes["frames"][k];
        const auto& b = full["frames"][k];
        EXPECT_EQ(a["muscles"], b["muscles"]);
        EXPECT_EQ(a["sound"], b["sound"]);
        for (const char* name : {"mouth_open", "mouth_width", "protrusion"})
            EXPECT_NEAR(a["landmarks"][name].get<double>(), b["landmarks"][name].get<double>(),
                        1e-12)
                << name << " at frame " << k;
    }
}

TEST(PoseMouthMeter, EvaluatesOnlyThePointsUnderTheProbes) {
    const PoseField field(ru());
    const PoseMouthMeter probes(field);
    // Six cubic probes: at most 6 x 16 control points, far fewer than the net's.
    EXPECT_LE(probes.pointCount(), 96u);
    EXPECT_LT(probes.pointCount() * 10, ru().head.rest.size());
    const PoseWeight mix[] = {{static_cast<int>(ru().poses.size()), 1.0}};
    EXPECT_THROW(probes.measure(mix), std::out_of_range);
}

}  // namespace
}  // namespace articula
