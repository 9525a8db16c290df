#include "phrase.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "articula/io/utf8.hpp"
#include "articula/library/cue_map_io.hpp"
#include "articula/library/library_io.hpp"
#include "articula/library/voice_library.hpp"
#include "articula/speech/cue_reader.hpp"
#include "articula/speech/pipeline.hpp"
#include "finite_range.hpp"
#include "head_source.hpp"
#include "recording_phrase.hpp"

namespace articula::cli {
namespace {

// Texts larger than this are refused before they are read whole: the sounds list costs
// ~130 bytes a letter, so 1 MiB (~500,000 Cyrillic letters, hours of speech) stays near
// 150 MB.
constexpr std::size_t kMaxTextBytes = 1u << 20;
// Timelines longer than this (seconds) are refused before any frame is made. 48 h: the
// largest text (1 MiB, ~550,000 letters) spoken at the default rate (~31 h) always fits.
constexpr double kMaxTrackSeconds = 48 * 3600;
// Reports beyond this many are counted, not printed one by one.
constexpr std::size_t kMaxPrintedReports = 50;

std::string readStream(std::istream& in, const std::string& name,
                       std::size_t limit = kMaxTextBytes) {
    std::string bytes;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        bytes.append(buf, static_cast<std::size_t>(in.gcount()));
        if (bytes.size() > limit)
            throw PhraseError(1, name + ": the " + (limit == kMaxTextBytes ? "text" : "file") +
                                     " is larger than " + std::to_string(limit >> 20) + " MiB");
    }
    if (in.bad()) throw PhraseError(1, "cannot read " + name);
    return bytes;
}

}  // namespace

InputText readInput(const PhraseOptions& o) {
    if (!o.file.empty() && o.file != "-") {
        std::ifstream in(o.file, std::ios::binary);
        if (!in) throw PhraseError(1, "cannot read " + o.file + ": " + std::strerror(errno));
        return {readStream(in, o.file), o.file};
    }
    if (o.file == "-" || o.text == "-") return {readStream(std::cin, "<stdin>"), "<stdin>"};
    if (o.text.size() > kMaxTextBytes)
        throw PhraseError(
            1, "<text>: the text is larger than " + std::to_string(kMaxTextBytes >> 20) + " MiB");
    return {o.text, "<text>"};
}

void printReports(const std::string& command, const InputText& input,
                  const std::vector<TextReport>& reports) {
    if (reports.empty()) return;
    const LineIndex lines(input.bytes);
    for (std::size_t k = 0; k < reports.size() && k < kMaxPrintedReports; ++k) {
        const LineColumn at = lines.at(reports[k].offset);
        std::fprintf(stderr, "articula %s: %s:%zu:%zu: %s\n", command.c_str(), input.name.c_str(),
                     at.line, at.column, reports[k].message.c_str());
    }
    if (reports.size() > kMaxPrintedReports)
        std::fprintf(stderr, "articula %s: %s: ... and %zu more characters without a pose\n",
                     command.c_str(), input.name.c_str(), reports.size() - kMaxPrintedReports);
}

namespace {

InputText readCueInput(const std::string& path) {
    if (path == "-") return {readStream(std::cin, "<stdin>", kMaxCueFileBytes), "<stdin>"};
    std::ifstream in(path, std::ios::binary);
    if (!in) throw PhraseError(1, "cannot read " + path + ": " + std::strerror(errno));
    return {readStream(in, path, kMaxCueFileBytes), path};
}

}  // namespace

void addPhraseOptions(CLI::App& sub, PhraseOptions& o, const std::string& textHelp) {
    o.textOption = sub.add_option("TEXT", o.text, textHelp);
    o.textFlag = sub.add_option("--text", o.text, "the text, as TEXT");
    sub.add_option("-f,--file", o.file,
                   "read the text from FILE (- for stdin); at most 1 MiB, 48 h of speech");
    sub.add_option("--library", o.library,
                   "pose library JSON (default: the shipped library of --voice's language, "
                   "poses/en.json, ru.json or uk.json; without --voice poses/ru.json)");
    o.blendOption =
        sub.add_option("--blend", o.blend,
                       "linear (the paper), eased, hold or dominance (with --cues: hold)")
            ->check(CLI::IsMember({"linear", "eased", "hold", "dominance"}))
            ->capture_default_str();
    o.rateOption =
        sub.add_option("--rate", o.rate, "speech rate: every sound and pause lasts 1/R as long")
            ->check(finiteRange(0.05, 20.0))
            ->capture_default_str();
    sub.add_flag("--lenient", o.lenient,
                 "replace invalid UTF-8 by U+FFFD (reported) instead of failing");
    sub.add_option("--pause-word", o.pauseWord, "seconds a space / line break pauses")
        ->check(finiteRange(0.0, 10.0));
    sub.add_option("--pause-comma", o.pauseComma, "seconds , ; : - pause")
        ->check(finiteRange(0.0, 10.0));
    sub.add_option("--pause-sentence", o.pauseSentence, "seconds . ! ? ... pause")
        ->check(finiteRange(0.0, 10.0));
    o.paddingOption = sub.add_option("--padding", o.padding,
                                     "seconds of rest before and after the text (with --cues: 0)")
                          ->check(finiteRange(0.0, 10.0))
                          ->capture_default_str();
    sub.add_option("--cues", o.cues,
                   "speak a lip-sync cue file instead of a text: Rhubarb TSV/JSON/XML, Moho "
                   ".dat, Papagayo .pgo or START END KEY lines (docs/CUES.md)");
    sub.add_option("--cue-map", o.cueMap,
                   "cue map file (pose keys <-> mouth shapes) instead of the library's "
                   "\"cue_map\"");
    sub.add_option("--cue-fps", o.cueFps, "frames per second of a --cues .dat file")
        ->check(finiteRange(1.0, 1000.0))
        ->capture_default_str();
    sub.add_option("--phonemizer", o.phonemizer,
                   "sound source: letters (the library's letter rules) or espeak (eSpeak NG's "
                   "phonemes, timed and voiced by the speech; the library's \"espeak\" map); "
                   "default: the library's sound_source")
        ->check(CLI::IsMember({"letters", "espeak"}));
    sub.add_option("--audio", o.audio,
                   "a recording (WAV, FLAC, Ogg) to lip-sync to: the text is its transcript, "
                   "aligned with eSpeak NG (docs/ALIGN.md); without a text: rough, by loudness");
    sub.add_option("--lead", o.lead,
                   "--audio with a transcript: seconds each mouth shape starts before its "
                   "sound (a closure still opens on its burst)")
        ->check(finiteRange(0.0, 0.5))
        ->capture_default_str();
    addVoiceOptions(sub, o,
                    "eSpeak NG voice (language) of the transcript for --audio (default: the "
                    "library's espeak voice, else its language); picks the library when there "
                    "is no --library");
}

void addVoiceOptions(CLI::App& sub, PhraseOptions& o, const std::string& voiceHelp) {
    sub.add_option("--aligner", o.aligner,
                   "the transcript's aligner: pocketsphinx (English, phone level) or dtw "
                   "(eSpeak NG + DTW, every language); default: pocketsphinx for English "
                   "when built with it, dtw otherwise")
        ->check(CLI::IsMember({"pocketsphinx", "dtw"}));
    sub.add_option("--voice,--language", o.voice, voiceHelp);
    sub.add_flag("--force", o.force,
                 "use --library even when its language is not the voice's (--voice/--language)");
}

ChosenLibrary chooseLibrary(const PhraseOptions& o) {
    ChosenLibrary chosen;
    if (!o.library.empty())
        chosen.path = o.library;
    else if (const auto shipped = o.voice.empty() ? std::nullopt : shippedLibraryForVoice(o.voice))
        chosen.path = *shipped;
    else
        chosen.path = defaultLibraryPath();
    try {
        chosen.library = loadLibraryOrThrow(chosen.path);
    } catch (const LibraryLoadFailure& e) {
        throw PhraseError(1, e.messages());
    }
    if (!o.voice.empty() && !o.force)
        if (const auto refusal = libraryVoiceMismatch(chosen.library, chosen.path, o.voice))
            throw PhraseError(1, *refusal);
    return chosen;
}

SpeechOptions speechOptions(const PhraseOptions& o, const PoseLibrary& library) {
    SpeechOptions speech;
    speech.source = o.phonemizer.empty()
                        ? preferredSoundSource(library)
                        : parseSoundSource(o.phonemizer).value_or(SoundSourceKind::LetterRules);
    speech.lenient = o.lenient;
    speech.rate = o.rate;
    speech.wordPause = o.pauseWord;
    speech.commaPause = o.pauseComma;
    speech.sentencePause = o.pauseSentence;
    speech.restPadding = o.padding;
    speech.blend = parseBlendMode(o.blend).value_or(BlendMode::Linear);
    return speech;
}

bool textGiven(const PhraseOptions& o) {
    return (o.textOption && o.textOption->count() > 0) || (o.textFlag && o.textFlag->count() > 0);
}

bool hasPhrase(const PhraseOptions& o) {
    return textGiven(o) || !o.file.empty() || !o.cues.empty() || !o.audio.empty();
}

std::string phraseName(const PhraseOptions& o, const Phrase& phrase) {
    const std::string& source = !o.cues.empty() ? o.cues : o.audio;
    if (textGiven(o) || !o.file.empty() || source.empty()) return phrase.input.bytes;
    return std::filesystem::path(source).stem().string();
}

Phrase preparePhrase(const PhraseOptions& o, const std::string& command) {
    const bool haveText = textGiven(o);
    const bool cues = !o.cues.empty();
    if (!o.audio.empty() && !o.phonemizer.empty())
        throw PhraseError(2,
                          "--phonemizer does not apply to --audio (the recording, aligned to "
                          "its transcript, gives the sounds)");
    if (!o.audio.empty() && !cues) return prepareRecordingPhrase(o, command);
    if (cues && (haveText || !o.file.empty()))
        throw PhraseError(2, "--cues replaces the text: give TEXT, -f FILE or --cues FILE");
    if (cues && (o.rateOption->count() > 0 || o.pauseWord || o.pauseComma || o.pauseSentence))
        throw PhraseError(2,
                          "--rate and --pause-* do not apply to --cues (the times are the "
                          "cue file's)");
    if (!cues && haveText == !o.file.empty())
        throw PhraseError(2, "give the text as TEXT, or -f FILE, or - for stdin");
    Phrase p;
    p.input = cues ? readCueInput(o.cues) : readInput(o);
    ChosenLibrary chosen = chooseLibrary(o);
    p.libraryPath = std::move(chosen.path);
    p.library = std::move(chosen.library);
    if (!o.cueMap.empty()) {
        try {
            p.library.cueMap = loadCueMapFile(o.cueMap, p.library);
        } catch (const std::runtime_error& e) {
            throw PhraseError(1, e.what());
        }
    }
    if (cues && !o.phonemizer.empty())
        throw PhraseError(2,
                          "--phonemizer does not apply to --cues (the cue file gives the sounds)");
    SpeechOptions options = speechOptions(o, p.library);
    if (cues) {
        options.source = SoundSourceKind::Cues;
        options.cueFps = o.cueFps;
        if (o.blendOption->count() == 0) options.blend = BlendMode::Hold;
        if (o.paddingOption->count() == 0) options.restPadding = 0.0;
    }
    p.source = options.source;
    if (options.source == SoundSourceKind::Espeak &&
        (o.pauseWord || o.pauseComma || o.pauseSentence))
        throw PhraseError(2,
                          "--pause-word, --pause-comma and --pause-sentence apply to the "
                          "letters source; eSpeak NG times its own pauses");
    try {
        Speech speech = speak(p.input.bytes, p.library, options);
        printReports(command, p.input, speech.reports);
        if (!(speech.timeline.duration() <= kMaxTrackSeconds))
            throw PhraseError(1, p.input.name + ": the speech lasts " +
                                     std::to_string(speech.timeline.duration()) +
                                     " s, longer than the limit of " +
                                     std::to_string(int(kMaxTrackSeconds)) + " s");
        p.timeline.emplace(std::move(speech.timeline));
        p.audio = std::move(speech.audio);
    } catch (const CueError& e) {
        throw PhraseError(1, cueErrorMessage(p.input.name, e));
    } catch (const Utf8Error& e) {
        const LineColumn at = LineIndex(p.input.bytes).at(e.offset());
        throw PhraseError(1, p.input.name + ":" + std::to_string(at.line) + ":" +
                                 std::to_string(at.column) + ": " + e.what());
    } catch (const PhraseError&) {
        throw;
    } catch (const std::exception& e) {
        // The source refused the input or the library (no eSpeak map, an unknown voice, a
        // rate eSpeak cannot speak, a build without eSpeak NG).
        throw PhraseError(1, p.libraryPath + ": " + e.what());
    }
    if (cues && !o.audio.empty()) {  // the recording the cue file was made from, heard as is
        p.audio = readRecording(o.audio);
        p.audioPath = o.audio;
    }
    return p;
}

}  // namespace articula::cli
