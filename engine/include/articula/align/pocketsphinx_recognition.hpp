#pragma once
// Lip sync without a transcript, English (issue 21): PocketSphinx with its US English
// language model (en-us.lm.bin) and dictionary recognises the recording's words; the
// caller then aligns them like a transcript (pocketsphinx_alignment.hpp), so the mouth
// moves where, and only where, there is speech.
#include <string>

#include "articula/audio/audio_clip.hpp"

namespace articula {

// The words heard, lower case, separated by single spaces ("" for a recording with none).
// Throws std::runtime_error for a build without PocketSphinx or a model that cannot load.
std::string recognizeEnglish(const AudioClip& recording);

}  // namespace articula
