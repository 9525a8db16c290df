// The hint for a transcript in another alphabet than the take's voice (language_hint.hpp).
#include "session/language_hint.hpp"

#include <gtest/gtest.h>

namespace articula::editor {
namespace {

TEST(LanguageHint, TheScriptOfMostLetters) {
    EXPECT_EQ(dominantScript("hello world, 42!"), Script::Latin);
    EXPECT_EQ(dominantScript("мама мыла раму"), Script::Cyrillic);
    EXPECT_EQ(dominantScript("Мама мыла, Windows"), Script::Cyrillic);  // 8 letters of 15
    EXPECT_EQ(dominantScript("ab где"), Script::Cyrillic);
    EXPECT_EQ(dominantScript("ab вг"), Script::Unknown);  // half and half
    EXPECT_EQ(dominantScript("42 ... !"), Script::Unknown);
    EXPECT_EQ(dominantScript("λόγος"), Script::Greek);
    EXPECT_EQ(dominantScript("ça déjà"), Script::Latin);
}

TEST(LanguageHint, TheScriptAVoiceReads) {
    EXPECT_EQ(voiceScript("ru"), Script::Cyrillic);
    EXPECT_EQ(voiceScript("uk"), Script::Cyrillic);
    EXPECT_EQ(voiceScript("en-us"), Script::Latin);
    EXPECT_EQ(voiceScript("roa/it"), Script::Latin);
    EXPECT_EQ(voiceScript("el"), Script::Greek);
    EXPECT_EQ(voiceScript("cmn"), Script::Unknown);
}

TEST(LanguageHint, EnglishTextWithTheRussianVoiceNamesBothAndWhatToDo) {
    const auto hint = languageMismatch("hello world", "ru");
    ASSERT_TRUE(hint);
    EXPECT_EQ(*hint,
              "The transcript is written in Latin letters, but the take's voice is ru, which "
              "reads Cyrillic: open a library with a voice for the transcript's language "
              "(File › Open…, e.g. poses/en.json) and open the audio again, or type the "
              "transcript as it is spoken in ru.");
    EXPECT_NE(languageMismatch("мама", "en-us")->find("e.g. poses/ru.json"), std::string::npos);
    EXPECT_FALSE(languageMismatch("hello", "en"));
    EXPECT_FALSE(languageMismatch("мама", "uk"));
    EXPECT_FALSE(languageMismatch("42", "ru"));      // no letters
    EXPECT_FALSE(languageMismatch("hello", "cmn"));  // a voice of no known script
}

}  // namespace
}  // namespace articula::editor
