#pragma once
// The text-to-motion flags shared by `say` (tracks) and `render` (video): the text (TEXT,
// -f FILE or - for stdin), the library, blend mode, rate, pauses, padding. They map onto the
// engine's SpeechOptions (speech_options.hpp), and the engine's speak() (pipeline.hpp) makes
// the timeline; this file reads the inputs and prints every report as file:line:column.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "articula/align/aligned_source.hpp"
#include "articula/audio/audio_clip.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/speech/speech_options.hpp"
#include "articula/speech/timeline.hpp"

namespace articula::cli {

struct PhraseOptions {
    std::string text;
    CLI::Option* textOption = nullptr;  // counted: the text was given (possibly empty)
    CLI::Option* textFlag = nullptr;    // --text, the same as TEXT
    std::string file;
    std::string library;  // empty: the shipped Russian library
    std::string blend = "linear";
    double rate = 1.0;
    bool lenient = false;
    std::optional<double> pauseWord, pauseComma, pauseSentence;
    double padding = 0.2;
    std::string phonemizer;  // "letters", "espeak"; empty: the library's sound_source
    // A cue file instead of a text (docs/CUES.md): its times and shapes drive the face.
    std::string cues;
    std::string cueMap;  // a cue map file replacing the library's "cue_map"
    double cueFps = 24.0;
    CLI::Option *blendOption = nullptr, *paddingOption = nullptr, *rateOption = nullptr;
    // A recording to lip-sync to (recording_phrase.cpp): the text is its transcript, aligned
    // with eSpeak voice `voice` (empty: the library's espeak voice, else its language); no
    // text: the rough audio-only fallback. With --cues the recording is only heard (muxed).
    std::string audio;
    std::string voice;  // --voice or its alias --language
    // --force: use --library even when its language is not the voice's.
    bool force = false;
    // --lead: seconds the mouth leads the recording's sounds (aligned_source.hpp).
    double lead = kDefaultLeadSeconds;
    std::string aligner;  // --aligner pocketsphinx|dtw; empty: by the language
};

// Adds TEXT, -f/--file, --library, --blend, --rate, --lenient, --pause-*, --padding,
// --phonemizer, --cues, --cue-map, --cue-fps, --audio, --voice. With --cues the blend
// defaults to hold and the padding to 0 (the cue file's times are the recording's).
void addPhraseOptions(CLI::App& sub, PhraseOptions& options, const std::string& textHelp);

// A failure with the exit code the command should return (1 bad input, 2 bad usage).
struct PhraseError : std::runtime_error {
    PhraseError(int code, const std::string& message) : std::runtime_error(message), code(code) {}
    int code;
};

struct InputText {
    std::string bytes;
    std::string name;  // how reports name it: the file, "<stdin>" or "<text>"
};

struct Phrase {
    InputText input;
    std::string libraryPath;
    PoseLibrary library;
    std::optional<Timeline> timeline;
    std::optional<AudioClip> audio;  // what is heard (espeak, a recording), on the timeline's clock
    SoundSourceKind source = SoundSourceKind::LetterRules;
    std::string audioPath;  // the recording the timeline is synced to ("" for text alone)
    bool rough = false;     // the audio-only fallback made the timeline
    // The alignment's low-confidence spans (seconds), for the outputs that carry them.
    std::vector<TimeSpan> lowConfidence;
};

// The text of TEXT, -f FILE or stdin (at most 1 MiB). Throws PhraseError.
InputText readInput(const PhraseOptions& options);
// Prints the reports as "articula COMMAND: name:line:column: message" (the first 50).
void printReports(const std::string& command, const InputText& input,
                  const std::vector<TextReport>& reports);
// preparePhrase() for --audio (recording_phrase.cpp): reads the recording, aligns the text
// to it (or, with no text, the rough fallback) and makes the timeline in its time.
Phrase prepareRecordingPhrase(const PhraseOptions& options, const std::string& command);

// Adds --voice (alias --language) and --force to `sub` (say, render, export, align).
void addVoiceOptions(CLI::App& sub, PhraseOptions& options, const std::string& voiceHelp);

struct ChosenLibrary {
    std::string path;
    PoseLibrary library;
};
// The library of a run: --library; else the shipped library of --voice's language
// (voice_library.hpp: en, ru, uk); else the shipped Russian one. A library whose language
// is not --voice's is refused naming both (PhraseError 1) unless --force. The library's
// load errors are PhraseError 1 too.
ChosenLibrary chooseLibrary(const PhraseOptions& options);

// The flags as the engine's options (blend and phonemizer already checked by the flags'
// validators); with no --phonemizer the library's sound_source decides.
SpeechOptions speechOptions(const PhraseOptions& options, const PoseLibrary& library);

// True when TEXT or --text was given (possibly empty).
bool textGiven(const PhraseOptions& options);
// True when TEXT, -f, --cues or --audio was given.
bool hasPhrase(const PhraseOptions& options);
// What names the phrase (a glTF animation, Blender's action): the text; the cue file's or the
// recording's file stem when there is no text (their bytes are not a name).
std::string phraseName(const PhraseOptions& options, const Phrase& phrase);
// Reads the text and the library, prints reports to stderr prefixed by `command`, builds
// the timeline. Throws PhraseError.
Phrase preparePhrase(const PhraseOptions& options, const std::string& command);

}  // namespace articula::cli
