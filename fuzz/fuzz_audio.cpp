// Recordings (audio/audio_file.hpp): whatever a file named as a take's recording holds,
// readAudioFile reads it through libsndfile (WAV, FLAC, Ogg, AIFF, ...: told by the content)
// or refuses it with an AudioFileError naming the file; never a crash, a hang or memory
// beyond what the samples it decodes need (a header's frame count is not trusted for that).
// A clip read is then resampled to the aligner's 16 kHz (libsamplerate). The reader takes a
// path, so the input's bytes go to a file in $TMPDIR first.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "articula/audio/audio_file.hpp"

namespace {

namespace fs = std::filesystem;

const std::string& recordingFile() {
    static const std::string path = [] {
        const char* tmp = std::getenv("TMPDIR");
        return (fs::path(tmp && *tmp ? tmp : "/tmp") /
                ("articula-fuzz-audio-" + std::to_string(::getpid())))
            .string();
    }();
    return path;
}

void check(bool condition) {
    if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace articula;
    const std::string& path = recordingFile();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
        if (!out) std::abort();
    }
    try {
        const AudioClip clip = readAudioFile(path);
        check(clip.sampleRate >= kMinAudioRate && clip.sampleRate <= kMaxAudioRate);
        check(!clip.samples.empty() && clip.duration() <= kMaxAudioSeconds);
        for (float s : clip.samples) check(std::isfinite(s));
        const AudioClip at16k = resampled(clip, 16000);
        check(at16k.sampleRate == 16000);
        check(std::abs(at16k.duration() - clip.duration()) < 0.01 + 1e-3 * clip.duration());
    } catch (const AudioFileError& e) {
        check(std::string(e.what()).rfind(path + ": ", 0) == 0);
    }
    return 0;
}
