#pragma once
// What both PocketSphinx paths (the aligner and the recogniser) do with a recording: 16 kHz
// 16-bit PCM, the model's input, decoded as one utterance by the search already set.
// Private to align/; only built with PocketSphinx.
#include <pocketsphinx.h>

#include "articula/audio/audio_clip.hpp"

namespace articula {

void decodeUtterance(ps_decoder_t* decoder, const AudioClip& recording);

}  // namespace articula
