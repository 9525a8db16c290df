#pragma once
// The espeak sound source (SoundSourceKind::Espeak): the text synthesised by eSpeak NG
// (voice/espeak_synth.hpp) with the library's espeak.voice at options.rate, each phoneme
// event one sound whose duration is the phoneme's time in the audio (docs/TRACKS.md, "eSpeak
// NG phonemes"). The sounds tile the audio exactly, from its first sample (eSpeak's lead-in
// is a pause) to its last, and the audio comes with them (SoundSequence::audio).
//
// A phoneme's pose, from the library's espeak.phonemes map:
//  1. the mnemonic as eSpeak names it ("t;", "a#", "3:");
//  2. else the mnemonic less its trailing modifiers, one at a time, each tried in turn:
//     ; (palatalised) : (long) # (reduced) - (short) _ ^ ! = ~ ("t;" -> "t", "@-" -> "@");
//  3. else it is unmapped: reported (TextReport::UnmappedPhoneme, at its word's byte offset)
//     and spoken as the library's fallback pose when unknown is "fallback", or skipped: the
//     sound before it lasts that much longer (the face holds its shape), so times still agree.
// Pauses (mnemonics starting with "_": "_:" "_") are Pause sounds (rest), adjacent ones
// merged; phonemes of zero length are dropped. An event that is only modifiers (";": eSpeak
// sends the palatalisation of "r" as its own event) and is not in the map lengthens the
// sound before it: it is part of that phoneme, not a sound. So does a language switch not in
// the map ("(en)" and "(ru)" around an English word in Russian text). Each phoneme's sound covers
// its word's bytes (offset, length, text: for highlights and reports) and carries the mnemonic
// (Sound::phoneme); the bilabials p b m (any modifiers) are closures (Sound::closure).
//
// Throws std::invalid_argument for a library without "espeak" settings, for pause lengths
// given in the options (eSpeak makes its own), a rate outside eSpeak's range, and Utf8Error
// for ill-formed UTF-8 (lenient: each ill-formed sequence is spoken as spaces of its length
// and reported, so offsets stay those of the input); std::runtime_error for an unknown voice
// or a build without eSpeak NG.
#include <string>
#include <string_view>

#include "articula/speech/sound_source.hpp"

namespace articula {

class EspeakPhonemes final : public SoundSource {
  public:
    SoundSequence sounds(std::string_view input, const PoseLibrary& library,
                         const SpeechOptions& options) const override;
    // The voice, the map, the pose keys in order, the unknown policy and the fallback.
    std::string libraryFingerprint(const PoseLibrary& library) const override;
};

// The pose key the map gives `mnemonic` by rules 1-2 above, or "" when it is unmapped.
std::string mappedPoseKey(const EspeakSettings& espeak, std::string_view mnemonic);

// Whether a mnemonic is a bilabial closure (p, b, m with any modifiers).
bool isBilabial(std::string_view mnemonic);

}  // namespace articula
