#include "articula/character/speech_animation.hpp"

#include <gtest/gtest.h>

#include "articula/exchange/gltf_export.hpp"
#include "articula/library/library_io.hpp"
#include "articula/speech/pipeline.hpp"

namespace articula::character {
namespace {

PoseLibrary russian() {
    LoadResult r = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/ru.json");
    EXPECT_TRUE(r.ok()) << r.formatted();
    return *r.library;
}

TEST(SpeechAnimation, TheFirstSpeakingSetCarriesThePipelinesWeights) {
    const PoseLibrary library = russian();
    const Timeline timeline = speak("мама", library).timeline;
    const auto recipes =
        visemeTargets(library, {VisemeSet::ArkitMouth, VisemeSet::Oculus, VisemeSet::VRChat});
    const SpeechAnimation s = speechAnimation(library, timeline, recipes, 30.0, "мама");
    ASSERT_EQ(s.driver, VisemeSet::Oculus);  // arkit-mouth cannot speak; oculus comes first
    const PoseWeightTrack track = poseWeightTrack(library, timeline, 30.0);
    EXPECT_EQ(s.animation.interpolation, track.interpolation);
    ASSERT_EQ(s.animation.times.size(), track.times.size());
    const std::size_t n = recipes.size(), poses = library.poses.size();
    ASSERT_EQ(s.animation.weights.size(), track.times.size() * n);
    const int m = library.poseIndex("м"), a = library.poseIndex("а");
    std::size_t pp = 0, aa = 0;
    for (std::size_t t = 0; t < n; ++t) {
        if (recipes[t].name == "viseme_PP") pp = t;
        if (recipes[t].name == "viseme_aa") aa = t;
    }
    double most = 0.0;
    for (std::size_t k = 0; k < track.times.size(); ++k) {
        // м is Oculus PP and а is aa in the Russian cue map: their weights land there.
        EXPECT_FLOAT_EQ(s.animation.weights[k * n + pp], track.weights[k * poses + std::size_t(m)]);
        EXPECT_FLOAT_EQ(s.animation.weights[k * n + aa], track.weights[k * poses + std::size_t(a)]);
        for (std::size_t t = 0; t < n; ++t)
            if (recipes[t].set != VisemeSet::Oculus) {
                EXPECT_EQ(s.animation.weights[k * n + t], 0.0f) << recipes[t].name;
            }
        most = std::max(most, double(s.animation.weights[k * n + pp]));
    }
    EXPECT_GT(most, 0.9);  // the lips do close
}

TEST(SpeechAnimation, ArkitAloneHasNoDriver) {
    const PoseLibrary library = russian();
    const Timeline timeline = speak("мама", library).timeline;
    const auto recipes = visemeTargets(library, VisemeSet::ArkitMouth);
    const SpeechAnimation s = speechAnimation(library, timeline, recipes, 30.0, "speech");
    EXPECT_FALSE(s.driver);
    for (float w : s.animation.weights) EXPECT_EQ(w, 0.0f);
}

}  // namespace
}  // namespace articula::character
