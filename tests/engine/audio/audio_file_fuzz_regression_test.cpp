// Recordings the fuzzer (fuzz/fuzz_audio.cpp) found mishandled, with their fix, and its whole
// corpus (fuzz/corpus/fuzz_audio) read as the fuzz target reads it.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <new>

#include "articula/audio/audio_file.hpp"

namespace articula {
namespace {

const std::filesystem::path kCorpus =
    std::filesystem::path(ARTICULA_TEST_DATA) / "../../fuzz/corpus/fuzz_audio";

std::string errorOf(const std::filesystem::path& path) {
    try {
        readAudioFile(path.string());
    } catch (const AudioFileError& e) {
        return e.what();
    }
    return "";
}

#if defined(__SANITIZE_ADDRESS__)
#define ARTICULA_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARTICULA_ASAN 1
#endif
#endif

// 295 bytes of FLAC whose STREAMINFO announces 170,000,000 frames at 48 kHz (59 minutes,
// inside the limits) but holds 400: the reader allocated the announced 680 MB up front
// (10.8 GB and 51 s for a header claiming an hour at 768 kHz). It grows as it decodes now.
TEST(AudioFileFuzzRegression, AHeadersFrameCountDoesNotDecideTheMemory) {
    const auto file = kCorpus / "claims_an_hour.flac";
    EXPECT_EQ(errorOf(file),
              file.string() + ": truncated: read 400 of the 170000000 frames the header gives");
#ifndef ARTICULA_ASAN  // ASan reserves terabytes of shadow memory: no address-space limit there
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // 256 MiB more address space than now: far less than the 680 MB announced.
        struct rlimit limit {};
        std::size_t now = 0;
        if (FILE* f = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(f, "%zu", &now) != 1) now = 0;
            std::fclose(f);
        }
        limit.rlim_cur = limit.rlim_max = now * sysconf(_SC_PAGESIZE) + (256u << 20);
        setrlimit(RLIMIT_AS, &limit);
        try {
            readAudioFile(file.string());
        } catch (const AudioFileError&) {
            _exit(0);
        } catch (const std::bad_alloc&) {
            _exit(2);
        }
        _exit(1);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "2: out of memory, 1: read without an error";
#endif
}

TEST(AudioFileFuzzRegression, MoreFramesThanAnHourAt48kHzAreRefusedFromTheHeader) {
    const auto file = kCorpus / "claims_over_the_frame_limit.flac";  // 768 kHz, 2.7e9 frames
    EXPECT_EQ(errorOf(file), file.string() +
                                 ": huge: 2700000000 frames, more than the limit of 172800000 "
                                 "(an hour at 48 kHz)");
}

// A WAV whose LIST chunk holds a sub-chunk of 4294967287 bytes: libsndfile 1.2.0's count of
// the LIST's bytes wraps around and sf_open never returns. Refused before it is opened.
TEST(AudioFileFuzzRegression, ALISTSubChunkPastItsChunkIsRefusedBeforeLibsndfileLoops) {
    const auto file = kCorpus / "list_subchunk_wraps.wav";
    EXPECT_EQ(errorOf(file), file.string() +
                                 ": bad header: chunk \"LIST\" at byte 36: its sub-chunk \"IS?T\" "
                                 "at byte 48 runs past the end of the LIST (4294967287 bytes)");
}

TEST(AudioFileFuzzRegression, EveryCorpusFileReadsOrIsRefusedNamingIt) {
    std::size_t files = 0, read = 0;
    for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
        ++files;
        try {
            const AudioClip clip = readAudioFile(entry.path().string());
            ++read;
            EXPECT_FALSE(clip.samples.empty()) << entry.path();
            for (float s : clip.samples) ASSERT_TRUE(std::isfinite(s)) << entry.path();
            EXPECT_EQ(resampled(clip, 16000).sampleRate, 16000);
        } catch (const AudioFileError& e) {
            EXPECT_EQ(std::string(e.what()).rfind(entry.path().string() + ": ", 0), 0u) << e.what();
        }
    }
    EXPECT_GE(files, 10u);
    EXPECT_GE(read, 6u);  // the seeds of every container
}

}  // namespace
}  // namespace articula
