// Key matching over many long, overlapping keys and aliases (the trie in text_to_sounds.cpp)
// against a brute-force reference: at each position the longest case-folded key or alias
// wins, a pose key wins over an alias that folds to the same text, and a letter no key
// starts with is reported. 3,000 long keys once made `say` take 49 s on 8,000 letters.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "articula/io/case_fold.hpp"
#include "articula/speech/text_to_sounds.hpp"
#include "speech_test_library.hpp"

namespace articula {
namespace {

// Greedy longest match over byte strings, as the rule is stated in the header.
std::vector<std::string> referenceKeys(
    const std::string& folded, const std::vector<std::pair<std::string, std::string>>& keys) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < folded.size();) {
        std::size_t best = 0;
        std::string pose;
        for (const auto& [key, target] : keys)
            if (key.size() > best && folded.compare(i, key.size(), key) == 0)
                best = key.size(), pose = target;
        if (best == 0) {
            out.push_back("?");
            i += 2;  // every letter here is two bytes
            continue;
        }
        out.push_back(pose);
        i += best;
    }
    return out;
}

TEST(KeyMatching, ThousandsOfLongOverlappingKeysMatchLongestFirst) {
    PoseLibrary lib = test::speechTestLibrary();
    lib.aliases.clear();
    lib.poses.resize(1);  // rest only
    std::mt19937 random(13);
    const std::string letters[] = {"м", "а", "о", "л"};
    auto word = [&](std::size_t length) {
        std::string w;
        for (std::size_t k = 0; k < length; ++k) w += letters[random() % 4];
        return w;
    };
    // (folded key, pose key) in precedence order: pose keys first, then aliases.
    std::vector<std::pair<std::string, std::string>> reference;
    auto addPose = [&](const std::string& key) {
        for (const auto& [k, p] : reference)
            if (k == toLowerCase(key)) return;
        lib.poses.push_back(test::speechPose(key, 0.1, 0));
        reference.emplace_back(toLowerCase(key), key);
    };
    for (const char* l : {"м", "а", "о"}) addPose(l);  // л has no pose of its own
    for (int k = 0; k < 3000; ++k) addPose(word(1 + random() % 40));
    addPose("МАМАМА");            // upper case: folded
    lib.aliases["мамама"] = "м";  // folds like a pose key: the key wins
    lib.aliases["лллллллллм"] = "а";
    for (const auto& [alias, target] : lib.aliases) {
        bool taken = false;
        for (const auto& [k, p] : reference) taken = taken || k == alias;
        if (!taken) reference.emplace_back(alias, target);
    }

    std::string text;
    for (int k = 0; k < 400; ++k) text += word(1 + random() % 30);
    text += "МАМАМА" + std::string("лллллллллм");
    TextOptions options;
    const SoundSequence seq = textToSounds(text, lib, options);
    std::vector<std::string> got;
    for (const Sound& s : seq.sounds) got.push_back(s.key);
    // Unknown letters are reported and skipped (no fallback): mark them where they were.
    std::vector<std::string> expected = referenceKeys(toLowerCase(text), reference);
    std::vector<std::string> expectedKnown;
    for (const auto& e : expected)
        if (e != "?") expectedKnown.push_back(e);
    ASSERT_EQ(got, expectedKnown);
    EXPECT_EQ(seq.reports.size(), expected.size() - expectedKnown.size());
    EXPECT_EQ(got[got.size() - 2], "МАМАМА");
    EXPECT_EQ(got.back(), "а");
}

}  // namespace
}  // namespace articula
