#pragma once
// An aligned recording as a sound source (speech/sound_source.hpp), so the one pipeline
// (speak(input, library, options, source), pipeline.hpp) turns it into a timeline whose time
// is the recording's time. Callers pass SpeechOptions::restPadding = 0 (the lead-in is
// already a pause from t = 0; padding would shift the face against the sound).
//
// Sounds, in time order, covering [0, alignment.duration] without gaps:
//   - every gap between phonemes (the recording's pauses, lead-in, tail) -> a Pause sound;
//   - every phoneme with a length -> a Letter sound of that length, its pose:
//       * the library's eSpeak phoneme map (library.espeak->phonemes, poses/FORMAT.md) when
//         it has one: mnemonic -> pose key; a mnemonic it lacks is reported and spoken as
//         the previous pose (or rest), never silently dropped;
//       * otherwise the library's letter rules on the phoneme's word: a word with as many
//         letters as phonemes ("мама": m A m a#) speaks each letter in its phoneme's aligned
//         time (labelled with the phoneme); other words' letters spread evenly over the word's
//         aligned span (a rougher fallback for letter-only libraries such as the shipped
//         Russian one);
//       * and for a word those letters cannot spell (English with the Russian library),
//         each phoneme in its own aligned time with the pose of its nearest letter shape
//         (m -> м/m, o -> о/o, S -> ш, ...; Cyrillic first, then Latin keys).
// Offsets point into the transcript (a phoneme: its word's bytes), so highlights work.
// `input` of sounds() is ignored: the source speaks its alignment and its own transcript.
#include <string>

#include "articula/align/forced_alignment.hpp"
#include "articula/speech/sound_source.hpp"

namespace articula {

// The lead the CLI and the editor use: 40 ms, about a frame at 24 fps (60 ms put most
// closures more than 60 ms ahead of PocketSphinx's phone on the LibriVox clips).
constexpr double kDefaultLeadSeconds = 0.04;

class AlignedRecordingSource final : public SoundSource {
  public:
    // leadSeconds >= 0: the mouth leads the sound (animators' lead): every phoneme's shape
    // starts that much before it is heard (into the pause or the phoneme before it, which
    // keeps 10 ms), except that the sound after a bilabial closure (p b m) never starts
    // before the closure's release: the closure starts early and opens on its burst.
    AlignedRecordingSource(Alignment alignment, std::string transcript, double leadSeconds = 0);

    SoundSequence sounds(std::string_view input, const PoseLibrary& library,
                         const SpeechOptions& options) const override;
    std::string libraryFingerprint(const PoseLibrary& library) const override;

    const Alignment& alignment() const { return alignment_; }  // as heard, without the lead
    double leadSeconds() const { return leadSeconds_; }

  private:
    Alignment alignment_;
    Alignment led_;  // the sounds' times
    std::string transcript_;
    double leadSeconds_ = 0;
};

}  // namespace articula
