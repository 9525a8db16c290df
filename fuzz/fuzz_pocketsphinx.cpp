// The PocketSphinx path (align/pocketsphinx_alignment.hpp, pocketsphinx_recognition.hpp):
// whatever recording and transcript a user gives `align --voice en` / `export --audio`.
// Input: the transcript up to the first line break (at most 200 bytes), then the recording's
// file bytes (any container libsndfile reads). A recording it refuses ends the run; one it
// reads (at most 2 s, to keep each execution short) is aligned to the transcript, or, for an
// empty transcript, its words are recognised and those aligned; for the transcript ".", its
// phones are heard by the phone loop (recognizePhones: no words). The aligner either refuses
// with std::invalid_argument (nothing to say, an unknown word, no path) or returns phonemes
// in order inside the recording, each in a word of the transcript; never a crash, a hang or
// a leak (the decoder, its grammar and its temporary dictionary are freed on every path).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "articula/align/pocketsphinx_alignment.hpp"
#include "articula/align/pocketsphinx_recognition.hpp"
#include "articula/audio/audio_file.hpp"

namespace {

namespace fs = std::filesystem;

const std::string& recordingFile() {
    static const std::string path = [] {
        const char* tmp = std::getenv("TMPDIR");
        return (fs::path(tmp && *tmp ? tmp : "/tmp") /
                ("articula-fuzz-pocketsphinx-" + std::to_string(::getpid())))
            .string();
    }();
    return path;
}

void check(bool condition) {
    if (!condition) std::abort();
}

void checkAlignment(const articula::Alignment& a, double duration) {
    double previous = 0.0;
    for (const articula::AlignedPhoneme& p : a.phonemes) {
        check(p.start >= previous - 1e-9 && p.end >= p.start && p.end <= duration + 1e-6);
        check(a.words.empty() ? p.word == -1
                              : p.word >= 0 && static_cast<std::size_t>(p.word) < a.words.size());
        check(p.confidence >= 0.0 && p.confidence <= 1.0);
        previous = p.end;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace articula;
    if (!pocketsphinxAvailable()) return 0;
    std::size_t cut = 0;
    while (cut < size && cut < 200 && data[cut] != '\n') ++cut;
    if (cut == size || data[cut] != '\n') return 0;
    const std::string transcript(reinterpret_cast<const char*>(data), cut);
    const std::string& path = recordingFile();
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data + cut + 1), std::streamsize(size - cut - 1));
        if (!out) std::abort();
    }
    AudioClip clip;
    try {
        clip = readAudioFile(path);
    } catch (const AudioFileError&) {
        return 0;
    }
    if (clip.duration() > 2.0) return 0;
    if (transcript == ".") {
        checkAlignment(recognizePhones(clip), clip.duration());
        return 0;
    }
    try {
        const std::string text = transcript.empty() ? recognizeEnglish(clip) : transcript;
        if (text.empty()) return 0;
        checkAlignment(alignWithPocketSphinx(clip, text), clip.duration());
    } catch (const std::invalid_argument&) {
    }
    return 0;
}
