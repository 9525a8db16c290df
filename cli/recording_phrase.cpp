#include "recording_phrase.hpp"

#include <cstdio>
#include <optional>

#include "articula/align/aligned_source.hpp"
#include "articula/align/loudness_source.hpp"
#include "articula/align/pocketsphinx_alignment.hpp"
#include "articula/align/pocketsphinx_recognition.hpp"
#include "articula/audio/audio_file.hpp"
#include "articula/library/library_io.hpp"
#include "articula/speech/pipeline.hpp"
#include "head_source.hpp"
#include "phrase.hpp"

namespace articula::cli {

std::string alignmentVoice(const std::string& flag, const PoseLibrary& library) {
    if (!flag.empty()) return flag;
    if (library.espeak && !library.espeak->voice.empty()) return library.espeak->voice;
    if (!library.language.empty()) return library.language;
    return "en";
}

AudioClip readRecording(const std::string& path) {
    try {
        return readAudioFile(path);
    } catch (const AudioFileError& e) {
        throw PhraseError(1, e.what());
    }
}

Alignment alignForCli(const AudioClip& clip, const std::string& path, const std::string& text,
                      const std::string& voice, const std::string& aligner, std::string* used) {
    AlignOptions options;
    options.voice = voice;
    options.aligner = aligner == "pocketsphinx" ? AlignerKind::PocketSphinx
                      : aligner == "dtw"        ? AlignerKind::Dtw
                                                : AlignerKind::Auto;
    try {
        AlignmentStats stats;
        Alignment a = alignRecording(clip, text, options, {}, &stats);
        if (used)
            *used = stats.aligner + (stats.fallback.empty() ? "" : " (" + stats.fallback + ")");
        return a;
    } catch (const std::exception& e) {
        throw PhraseError(
            1, path + ": cannot align the transcript (voice " + voice + "): " + e.what());
    }
}

Phrase prepareRecordingPhrase(const PhraseOptions& o, const std::string& command) {
    const bool haveText = textGiven(o) || !o.file.empty();
    if (textGiven(o) && !o.file.empty())
        throw PhraseError(2, "give the transcript as TEXT or -f FILE, not both");
    Phrase p;
    ChosenLibrary chosen = chooseLibrary(o);
    p.libraryPath = std::move(chosen.path);
    p.library = std::move(chosen.library);
    AudioClip clip = readRecording(o.audio);
    p.audioPath = o.audio;
    SpeechOptions options = speechOptions(o, p.library);
    // Timed by the recording: poses reached while heard, the file's times kept (TRACKS.md).
    options.source = SoundSourceKind::Recording;
    options.restPadding = 0;  // the face's time is the recording's
    std::optional<Speech> speech;
    const std::string voice = alignmentVoice(o.voice, p.library);
    // No transcript, English: the words PocketSphinx recognises are the transcript.
    std::string recognised;
    if (!haveText && voice.rfind("en", 0) == 0 && pocketsphinxAvailable() && o.aligner != "dtw") {
        try {
            recognised = recognizeEnglish(clip);
        } catch (const std::runtime_error& e) {
            throw PhraseError(1, o.audio + ": " + e.what());
        }
        std::fprintf(stderr, "articula %s: %s: no transcript: recognised \"%s\" (PocketSphinx)\n",
                     command.c_str(), o.audio.c_str(), recognised.c_str());
    }
    if (haveText || !recognised.empty()) {
        p.input = haveText ? readInput(o) : InputText{recognised, o.audio + " (recognised)"};
        std::string aligner;
        Alignment alignment = alignForCli(clip, o.audio, p.input.bytes, voice, o.aligner, &aligner);
        std::size_t low = 0;
        for (const AlignedPhoneme& ph : alignment.phonemes) low += ph.lowConfidence ? 1 : 0;
        std::fprintf(stderr,
                     "articula %s: aligned %s to %zu words, %zu phonemes (voice %s, aligner %s); "
                     "%zu phonemes of low confidence\n",
                     command.c_str(), o.audio.c_str(), alignment.words.size(),
                     alignment.phonemes.size(), voice.c_str(), aligner.c_str(), low);
        p.lowConfidence = alignment.lowConfidenceSpans;
        const AlignedRecordingSource source(std::move(alignment), p.input.bytes, o.lead);
        speech.emplace(speak(p.input.bytes, p.library, options, source));
    } else if (!haveText && voice.rfind("en", 0) != 0 && pocketsphinxAvailable() &&
               o.aligner != "dtw" && p.library.espeak && !p.library.espeak->phonemes.empty()) {
        // No transcript, another language: the phone loop's phones through the library's
        // eSpeak phoneme map (pocketsphinx_recognition.hpp).
        Alignment phones;
        try {
            phones = recognizePhones(clip);
        } catch (const std::runtime_error& e) {
            throw PhraseError(1, o.audio + ": " + e.what());
        }
        std::fprintf(stderr,
                     "articula %s: %s: no transcript: %zu phones heard by PocketSphinx's phone "
                     "loop (English acoustic model), shown through the library's eSpeak map\n",
                     command.c_str(), o.audio.c_str(), phones.phonemes.size());
        p.input = {"", o.audio};
        const AlignedRecordingSource source(std::move(phones), "", o.lead);
        speech.emplace(speak("", p.library, options, source));
    } else {
        p.input = {"", o.audio};
        p.rough = true;
        std::fprintf(stderr,
                     "articula %s: %s: no transcript: ROUGH audio-only lip sync (jaw by "
                     "loudness, lips by spectral shape; no phonemes)%s\n",
                     command.c_str(), o.audio.c_str(),
                     pocketsphinxAvailable()
                         ? (voice.rfind("en", 0) == 0 ? "; PocketSphinx heard no words"
                                                      : "; the library has no eSpeak phoneme map")
                         : "; this build has no PocketSphinx");
        const LoudnessSource source(clip);
        speech.emplace(speak("", p.library, options, source));
    }
    printReports(command, p.input, speech->reports);
    p.timeline.emplace(std::move(speech->timeline));
    p.audio = std::move(clip);  // heard as recorded: the timeline is on its clock
    return p;
}

}  // namespace articula::cli
