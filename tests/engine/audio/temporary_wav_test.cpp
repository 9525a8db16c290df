// The WAV muxed into a video: hidden next to the output, readable while it lives, gone
// afterwards.
#include "articula/audio/temporary_wav.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "articula/audio/audio_file.hpp"

namespace articula {
namespace {

TEST(TemporaryWav, HiddenNextToTheOutputReadableThenRemoved) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("articula-temporary-wav-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    AudioClip clip;
    clip.sampleRate = 16000;
    clip.samples.assign(1600, 0.25f);
    std::string path;
    {
        const TemporaryWav wav((dir / "take.mp4").string(), clip);
        path = wav.path();
        EXPECT_EQ(std::filesystem::path(path).parent_path(), dir);
        EXPECT_EQ(std::filesystem::path(path).filename().string(),
                  ".take.audio-" + std::to_string(getpid()) + ".wav");
        const AudioClip back = readAudioFile(path);
        EXPECT_EQ(back.sampleRate, 16000);
        ASSERT_EQ(back.samples.size(), 1600u);
        EXPECT_NEAR(back.samples[800], 0.25f, 1e-3f);
    }
    EXPECT_FALSE(std::filesystem::exists(path));
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace articula
