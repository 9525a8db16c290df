#pragma once
// Lip sync without a transcript, English (issue 21): PocketSphinx with its US English
// language model (en-us.lm.bin) and dictionary recognises the recording's words; the
// caller then aligns them like a transcript (pocketsphinx_alignment.hpp), so the mouth
// moves where, and only where, there is speech.
#include <string>

#include "articula/align/forced_alignment.hpp"
#include "articula/audio/audio_clip.hpp"

namespace articula {

// The words heard, lower case, separated by single spaces ("" for a recording with none).
// Throws std::runtime_error for a build without PocketSphinx or a model that cannot load.
std::string recognizeEnglish(const AudioClip& recording);

// Lip sync without a transcript in any other language: PocketSphinx's phone loop (its
// allphone search with the English acoustic model and phone language model,
// en-us-phone.lm.bin) hears the recording's phones; each becomes its eSpeak NG mnemonic
// (espeakMnemonicOfArpabet: eSpeak's ASCII phonetic alphabet, the key of every library's
// `espeak.phonemes` map, so ru/uk libraries map them to their own poses). The recording's
// silences of at least `minPauseSeconds` (voice activity, as the aligners use) hold no
// phone, so the mouth moves when, and only when, there is speech. No words (word -1);
// confidence as alignWithPocketSphinx's. Throws std::runtime_error for a build without
// PocketSphinx or a model that cannot load.
Alignment recognizePhones(const AudioClip& recording, double minPauseSeconds = 0.1);

}  // namespace articula
