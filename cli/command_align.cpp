// articula align: a recording and its transcript -> word and phoneme timings (docs/ALIGN.md).
//   articula align line.wav "text" | -f transcript.txt [--voice V] [--library F]
//                  [--format tsv|json] [-o out] [--take line.take.json]
//   articula align line.wav          (no transcript: the rough speech/silence segments)
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "articula/align/pocketsphinx_alignment.hpp"
#include "articula/align/pocketsphinx_recognition.hpp"
#include "articula/align/take.hpp"
#include "articula/audio/audio_file.hpp"
#include "articula/audio/spectral_features.hpp"
#include "articula/audio/voice_activity.hpp"
#include "articula/io/atomic_file.hpp"
#include "articula/library/library_io.hpp"
#include "articula/library/voice_library.hpp"
#include "command_registry.hpp"
#include "head_source.hpp"
#include "phrase.hpp"
#include "recording_phrase.hpp"

namespace articula::cli {
namespace {

struct AlignCliOptions {
    std::string audio;
    PhraseOptions phrase;  // TEXT, -f, --library, --voice (the rest is unused here)
    std::string format = "tsv";
    std::string output = "-";
    std::string take;
};

std::string fixed(double v, int digits = 3) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

// Tabs and line breaks in a word would break the columns.
std::string cell(std::string s) {
    for (char& c : s)
        if (c == '\t' || c == '\n' || c == '\r') c = ' ';
    return s;
}

std::string alignmentTsv(const Take& take, const std::string& audio) {
    std::ostringstream out;
    const Alignment& a = *take.alignment;
    out << "# articula align " << audio << " (" << fixed(a.duration) << " s), voice " << take.voice
        << "\n# kind\tstart\tend\tlabel\tconfidence\tflag\n";
    for (const TimeSpan& s : a.pauses)
        out << "pause\t" << fixed(s.start) << '\t' << fixed(s.end) << "\t_\t\t\n";
    for (const AlignedWord& w : a.words)
        out << "word\t" << fixed(w.start) << '\t' << fixed(w.end) << '\t' << cell(w.text) << '\t'
            << fixed(w.confidence, 2) << '\t' << (w.confidence < 0.5 ? "low" : "") << '\n';
    for (const AlignedPhoneme& p : a.phonemes)
        out << "phoneme\t" << fixed(p.start) << '\t' << fixed(p.end) << '\t' << cell(p.mnemonic)
            << '\t' << fixed(p.confidence, 2) << '\t' << (p.lowConfidence ? "low" : "") << '\n';
    return out.str();
}

std::string roughTsv(const AudioClip& clip, const std::string& audio) {
    const SpectralFeatures f = spectralFeatures(resampled(clip, 16000));
    const VoiceActivity v = detectVoiceActivity(f);
    std::ostringstream out;
    out << "# articula align " << audio << " (" << fixed(clip.duration())
        << " s): ROUGH, no transcript: speech and silence by loudness only\n"
           "# kind\tstart\tend\tlabel\tconfidence\tflag\n";
    double at = 0;
    for (const TimeSpan& s : v.silences) {
        if (s.start > at)
            out << "speech\t" << fixed(at) << '\t' << fixed(s.start) << "\t\t\trough\n";
        out << "pause\t" << fixed(s.start) << '\t' << fixed(s.end) << "\t_\t\trough\n";
        at = s.end;
    }
    if (clip.duration() > at)
        out << "speech\t" << fixed(at) << '\t' << fixed(clip.duration()) << "\t\t\trough\n";
    return out.str();
}

int write(const std::string& path, const std::string& bytes) {
    if (path == "-") {
        std::cout << bytes;
        std::cout.flush();
        return std::cout ? 0 : 3;
    }
    try {
        writeFileAtomically(path, bytes);
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "articula align: %s\n", e.what());
        return 3;
    }
    return 0;
}

int runAlign(const AlignCliOptions& o) {
    try {
        const bool haveText = textGiven(o.phrase) || !o.phrase.file.empty();
        const AudioClip clip = readRecording(o.audio);
        // No transcript, --voice en: the words PocketSphinx recognises are the transcript.
        std::string recognised;
        if (!haveText && voiceLanguage(o.phrase.voice) == "en" && pocketsphinxAvailable() &&
            o.phrase.aligner != "dtw") {
            try {
                recognised = recognizeEnglish(clip);
            } catch (const std::runtime_error& e) {
                throw PhraseError(1, o.audio + ": " + e.what());
            }
            std::fprintf(stderr,
                         "articula align: %s: no transcript: recognised \"%s\" (PocketSphinx)\n",
                         o.audio.c_str(), recognised.c_str());
        }
        if (!haveText && recognised.empty()) {
            if (o.format == "json" || !o.take.empty()) {
                std::fprintf(stderr,
                             "articula align: --format json and --take need a transcript "
                             "(TEXT or -f FILE)\n");
                return 2;
            }
            std::fprintf(stderr, "articula align: %s: no transcript: ROUGH speech/silence only\n",
                         o.audio.c_str());
            return write(o.output, roughTsv(clip, o.audio));
        }
        const InputText text = haveText ? readInput(o.phrase) : InputText{recognised, o.audio};
        const PoseLibrary library = chooseLibrary(o.phrase).library;
        Take take;
        take.recording = o.audio;
        if (!o.take.empty()) {
            // Relative to the take's folder, so the pair can be moved together.
            const auto base = std::filesystem::absolute(o.take).parent_path();
            take.recording = std::filesystem::absolute(o.audio).lexically_relative(base).string();
        }
        take.transcript = text.bytes;
        take.voice = alignmentVoice(o.phrase.voice, library);
        std::string aligner;
        take.alignment =
            alignForCli(clip, o.audio, text.bytes, take.voice, o.phrase.aligner, &aligner);
        std::fprintf(stderr, "articula align: aligner %s\n", aligner.c_str());
        if (!o.take.empty()) {
            try {
                writeTake(o.take, take);
            } catch (const std::runtime_error& e) {
                std::fprintf(stderr, "articula align: %s\n", e.what());
                return 3;
            }
        }
        return write(o.output, o.format == "json" ? takeToJson(take) : alignmentTsv(take, o.audio));
    } catch (const PhraseError& e) {
        std::fprintf(stderr, "articula align: %s\n", e.what());
        return e.code;
    }
}

const bool registered = registerCommand(
    "align", "Align a recording to its transcript: word and phoneme timings (TSV or JSON)",
    [](CLI::App& sub) {
        auto o = std::make_shared<AlignCliOptions>();
        sub.add_option("AUDIO", o->audio, "the recording (WAV, FLAC, Ogg/Vorbis)")->required();
        o->phrase.textOption = sub.add_option("TEXT", o->phrase.text, "the transcript (UTF-8)");
        o->phrase.textFlag = sub.add_option("--text", o->phrase.text, "the transcript, as TEXT");
        sub.add_option("-f,--file", o->phrase.file, "read the transcript from FILE (- for stdin)");
        sub.add_option("--library", o->phrase.library,
                       "pose library JSON: its espeak voice or language picks the voice "
                       "(default: the shipped library of --voice's language)");
        addVoiceOptions(sub, o->phrase,
                        "eSpeak NG voice (language) of the transcript (en, ru, uk); picks the "
                        "library when there is no --library");
        sub.add_option("--format", o->format, "tsv or json (a take document)")
            ->check(CLI::IsMember({"tsv", "json"}))
            ->capture_default_str();
        sub.add_option("-o,--output", o->output, "output file (- for stdout)")
            ->capture_default_str();
        sub.add_option("--take", o->take, "also save the alignment as a take (*.take.json)");
        return [o] { return runAlign(*o); };
    });

}  // namespace
}  // namespace articula::cli
