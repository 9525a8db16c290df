#pragma once
// Forced alignment of a recording to its transcript, in any language eSpeak NG speaks:
//
//   1. the transcript is synthesised (voice/espeak_synth.hpp): a reference whose phoneme
//      boundaries are known (with the voice and its female variant +f4; the reference with
//      the lower mean warp cost is kept);
//   2. both signals at 16 kHz -> MFCCs c1..c12 every 10 ms (audio/spectral_features.hpp),
//      over mel energies floored at each band's 10th percentile (noise and digital silence
//      alike), mean-normalised per signal, their deltas (+-2 frames), plus one loudness feature
//      (the frame's energy against the signal's own speech threshold, clamped to +-1, weighted by
//      `loudnessWeight`) so silence matches silence;
//   3. the whole of both signals is matched (the loudness feature pairs the recording's
//      lead-in and tail with the reference's edges); anchors (the animator's fixed
//      boundaries) cut both into segments matched separately; inside each segment a
//      multi-resolution DTW (warp_path.hpp) finds the warp;
//   4. each reference boundary is carried through the warp: a reference frame maps to the
//      recording frames the path pairs it with, a boundary inside the frame to the same
//      fraction of them;
//   5. the recording's silences (voice activity) longer than `minPauseSeconds`, and its
//      lead-in and tail, become pauses: phonemes are clipped out of them, so the mouth rests
//      where the actor paused even if the text has no comma there. A mid-sentence silence
//      stays speech only as a stop's closure: a stop or affricate sounds where it ends and
//      the warp speaks through it (it neither stands still on the reference, under 0.3
//      reference frames a recording frame, nor pairs it with the reference's own pauses);
//   6. per phoneme a confidence in [0, 1] from the mean DTW cost along its part of the path
//      against the take's median cost (1 = as good as typical, falling to 0 at 2.5 times
//      it) and its stretch (a phoneme warped to under 1/4 or over 4 times its synthesised
//      length is halved); below `lowConfidence` it is flagged, and flagged neighbours
//      make the low-confidence spans a UI highlights.
//
// The API the editor builds on: alignRecording() for a first alignment, the same with anchors
// to re-align around manual fixes (take_commands.hpp does both as undoable commands).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "articula/align/warp_path.hpp"
#include "articula/audio/audio_clip.hpp"
#include "articula/audio/voice_activity.hpp"
#include "articula/voice/espeak_synth.hpp"

namespace articula {

struct AlignedPhoneme {
    std::string mnemonic;        // eSpeak's phoneme name
    double start = 0, end = 0;   // seconds in the recording; end >= start
    int word = -1;               // index into Alignment::words
    double confidence = 1.0;     // [0, 1]
    bool lowConfidence = false;  // confidence < AlignOptions::lowConfidence
};

struct AlignedWord {
    std::string text;            // the transcript's bytes
    std::size_t textOffset = 0;  // byte offset into the transcript
    std::size_t textLength = 0;
    double start = 0, end = 0;  // seconds: its first phoneme's start to its last one's end
    double confidence = 1.0;    // the lowest of its phonemes'
};

struct Alignment {
    double duration = 0;                   // seconds: the recording's length
    std::vector<AlignedPhoneme> phonemes;  // in time order, not overlapping (gaps are pauses)
    std::vector<AlignedWord> words;        // in transcript order
    std::vector<TimeSpan> pauses;          // the recording's silences (lead-in and tail too)
    std::vector<TimeSpan> lowConfidenceSpans;
    std::string aligner;  // which aligner made it: "pocketsphinx", "dtw" ("" unknown)
};

// A boundary the animator fixed: phoneme `phoneme` (index into Alignment::phonemes, i.e.
// the reference's non-pause phonemes in order) starts at `time` seconds in the recording.
struct AlignmentAnchor {
    std::size_t phoneme = 0;
    double time = 0;
    bool operator==(const AlignmentAnchor&) const = default;
};

// Finding the bilabial closures in the signal (bilabial_closures.hpp).
struct ClosureOptions {
    double searchSeconds = 0.04;  // the dip is looked for this far outside the aligned phone
    double reachSeconds = 0.12;   // the closure's edges, this far outside it at most
    double minDepthDb = 6.0;
    double minPhonemeSeconds = 0.02;
    double maxClosureSeconds = 0.25;
};

// Which aligner alignRecording uses (pocketsphinx_alignment.hpp for PocketSphinx).
enum class AlignerKind {
    Auto,          // PocketSphinx for English (a voice "en...") when built with it and every
                   // word is in its dictionary, without anchors; eSpeak NG + DTW otherwise
    PocketSphinx,  // always (throws for a build without it or an unknown word)
    Dtw            // eSpeak NG + DTW
};

struct AlignOptions {
    AlignerKind aligner = AlignerKind::Auto;
    std::string voice = "en";  // eSpeak voice for the reference (the transcript's language)
    double minPauseSeconds = 0.1;
    // No phoneme, no word shorter (minimum_durations.hpp; not applied around anchors).
    // 30 ms: three 10 ms frames, PocketSphinx's own floor (15 ms before; with DTW on the
    // LibriVox clips 30 ms moved the p95 of the phone starts from 125 to 115 ms).
    double minPhonemeSeconds = 0.03;
    double minWordSeconds = 0.04;
    double lowConfidence = 0.5;
    double loudnessWeight = 3.0;
    double deltaWeight = 1.0;  // the cepstra's deltas (slopes over +-2 frames)
    double floorQuantile = 0.1;
    // alignRecording with a voice without a variant also tries voice+"+f4" and keeps the
    // reference with the lower mean warp cost.
    bool tryFemaleVariant = true;  // the mel bands' noise floor (spectral_features.hpp)
    WarpOptions warp;
    // p b m placed on their closures in the recording (bilabial_closures.hpp).
    bool closuresFromSignal = true;
    ClosureOptions closures;
    VoiceActivityOptions activity;
};

// Statistics of one run (for benchmarks and the CLI's summary).
struct AlignmentStats {
    std::size_t recordingFrames = 0, referenceFrames = 0, cellsVisited = 0;
    double meanPathCost = 0;  // the mean local cost along the warp (lower: a closer match)
    std::string voice;        // alignRecording: the reference voice it kept
    std::string aligner;      // alignRecording: "pocketsphinx" or "dtw"
    std::string fallback;     // why Auto did not use PocketSphinx for English ("" otherwise)
};

// Synthesises `transcript` with options.voice (and its +f4 variant, tryFemaleVariant) and
// aligns `recording` to it, keeping the closer reference. Throws
// std::invalid_argument for an empty recording, a transcript with nothing to say, anchors
// out of order or out of range (phoneme index past the end, times not increasing or outside
// the recording), and what synthesize() throws.
Alignment alignRecording(const AudioClip& recording, std::string_view transcript,
                         const AlignOptions& options,
                         const std::vector<AlignmentAnchor>& anchors = {},
                         AlignmentStats* stats = nullptr);

// The same against a given reference (its audio and phoneme/word events), e.g. one
// synthesised before; `transcript` is what its word offsets point into.
Alignment alignToReference(const AudioClip& recording, const Synthesis& reference,
                           std::string_view transcript, const AlignOptions& options,
                           const std::vector<AlignmentAnchor>& anchors = {},
                           AlignmentStats* stats = nullptr);

// Whether an eSpeak mnemonic is no phoneme to align: a pause ("_", "_:", "_!", ...) or a
// language switch ("(en)", "(ru)": eSpeak reading a foreign word with another voice).
bool isPausePhoneme(std::string_view mnemonic);

}  // namespace articula
