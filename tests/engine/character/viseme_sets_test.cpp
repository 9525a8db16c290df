#include "articula/character/viseme_sets.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "articula/library/library_io.hpp"

namespace articula::character {
namespace {

PoseLibrary shipped(const std::string& language) {
    LoadResult result = loadLibrary(std::string(ARTICULA_POSES_DIR) + "/" + language + ".json");
    EXPECT_TRUE(result.ok()) << result.formatted();
    return *result.library;
}

std::vector<std::string> names(const std::vector<TargetRecipe>& targets) {
    std::vector<std::string> out;
    for (const TargetRecipe& t : targets) out.push_back(t.name);
    return out;
}

TEST(VisemeSets, EveryShippedLibraryGivesTheFifteenOculusAndVrchatTargets) {
    const std::vector<std::string> oculus = {"viseme_sil", "viseme_PP", "viseme_FF", "viseme_TH",
                                             "viseme_DD",  "viseme_kk", "viseme_CH", "viseme_SS",
                                             "viseme_nn",  "viseme_RR", "viseme_aa", "viseme_E",
                                             "viseme_I",   "viseme_O",  "viseme_U"};
    const std::vector<std::string> vrchat = {"vrc.v_sil", "vrc.v_pp", "vrc.v_ff", "vrc.v_th",
                                             "vrc.v_dd",  "vrc.v_kk", "vrc.v_ch", "vrc.v_ss",
                                             "vrc.v_nn",  "vrc.v_rr", "vrc.v_aa", "vrc.v_e",
                                             "vrc.v_ih",  "vrc.v_oh", "vrc.v_ou"};
    // Every library shipped in poses/ (schema.json is not one).
    std::vector<std::string> languages;
    for (const auto& entry : std::filesystem::directory_iterator(ARTICULA_POSES_DIR))
        if (entry.path().extension() == ".json" && entry.path().stem() != "schema")
            languages.push_back(entry.path().stem().string());
    EXPECT_GE(languages.size(), 3u);
    for (const std::string& language : languages) {
        SCOPED_TRACE(language);
        const PoseLibrary library = shipped(language);
        const auto targets = visemeTargets(library, {VisemeSet::Oculus, VisemeSet::VRChat});
        std::vector<std::string> expected = oculus;
        expected.insert(expected.end(), vrchat.begin(), vrchat.end());
        EXPECT_EQ(names(targets), expected);
        EXPECT_EQ(std::set<std::string>(expected.begin(), expected.end()).size(), 30u);
        // Each is the cue map's pose: sil is rest (no muscle), PP a closure, aa opens the jaw.
        EXPECT_TRUE(targets[0].pose.muscles.empty());
        EXPECT_EQ(targets[1].madeOf.find("library pose"), 0u) << targets[1].madeOf;
        EXPECT_LT(targets[10].pose.muscles.at("jaw_open").beta0, -0.8);
        EXPECT_GT(targets[1].pose.muscles.at("upper_lip").r0 + 1.0, 1.0);
        // The VRChat target shows the same muscles as its Oculus twin.
        for (std::size_t i = 0; i < 15; ++i) {
            EXPECT_EQ(targets[i].pose.muscles.size(), targets[15 + i].pose.muscles.size());
            EXPECT_EQ(targets[15 + i].pose.key, targets[15 + i].name);
        }
    }
}

TEST(VisemeSets, PosesSetIsOneTargetPerPoseKey) {
    const PoseLibrary library = shipped("ru");
    const auto targets = visemeTargets(library, VisemeSet::Poses);
    ASSERT_EQ(targets.size(), library.poses.size());
    for (std::size_t i = 0; i < targets.size(); ++i)
        EXPECT_EQ(targets[i].name, library.poses[i].key);
}

TEST(VisemeSets, ArkitMouthNamesAndSides) {
    const auto targets = visemeTargets(shipped("en"), VisemeSet::ArkitMouth);
    EXPECT_EQ(
        names(targets),
        (std::vector<std::string>{
            "jawOpen", "mouthClose", "mouthFunnel", "mouthPucker", "mouthSmile_L", "mouthSmile_R",
            "mouthLowerDown_L", "mouthLowerDown_R", "mouthUpperUp_L", "mouthUpperUp_R",
            "mouthPress_L", "mouthPress_R", "mouthRollLower", "mouthRollUpper"}));
    for (const TargetRecipe& t : targets) {
        EXPECT_FALSE(t.pose.muscles.empty()) << t.name;
        const char last = t.name.back();
        const bool sided = t.name[t.name.size() - 2] == '_';
        EXPECT_EQ(t.side, !sided        ? TargetSide::Both
                          : last == 'L' ? TargetSide::Left
                                        : TargetSide::Right)
            << t.name;
    }
}

TEST(VisemeSets, ALibraryWithoutTheCueMapIsRefusedWithWhy) {
    PoseLibrary library = shipped("en");
    library.cueMap = CueMap{};
    try {
        visemeTargets(library, VisemeSet::Oculus);
        ADD_FAILURE() << "no error";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("no Oculus cue map"), std::string::npos) << e.what();
    }
    EXPECT_NO_THROW(visemeTargets(library, VisemeSet::ArkitMouth));
}

TEST(VisemeSets, PosesAndOculusMayShareNoName) {
    PoseLibrary library = shipped("en");
    library.poses[1].key = "viseme_PP";  // a user's pose named like a viseme
    EXPECT_THROW(visemeTargets(library, {VisemeSet::Oculus, VisemeSet::Poses}),
                 std::invalid_argument);
    EXPECT_EQ(parseVisemeSet("arkit-mouth"), VisemeSet::ArkitMouth);
    EXPECT_FALSE(parseVisemeSet("ARKit"));
}

}  // namespace
}  // namespace articula::character
