#pragma once
// Where the lips really close, read off the recording (issue 21, "closures from the
// acoustics"): for each aligned bilabial (p b m), the closure is found in the signal near the
// aligned phone, not taken from the aligner's boundaries alone.
//
// The signal: the energy of the first difference of the 16 kHz samples (a high-pass: a
// stop's voice bar and a nasal's low murmur hardly count, a vowel's formants and a burst do),
// 10 ms windows every 2.5 ms, in dB. Around an aligned bilabial, the deepest dip of that
// energy within `searchSeconds` of the phone is its closure: a stop's gap (silent before p,
// the voice bar only before b) or the nasal murmur of m. The closure runs from where the
// energy falls below halfway (in dB) between the dip and the level before it, to where it
// rises above halfway between the dip and the level after it: the release, the burst of p b,
// the opening after m.
//
// The phoneme then spans [closure start, release] (the lips shut exactly there); its
// neighbours that touched it follow, each keeping at least `minPhonemeSeconds`. An edge is
// measured half a window outward of the crossing frame's centre (a centred 10 ms window
// rises before the burst it contains): the lips never open before the burst. A side whose
// dip is shallower than `minDepthDb` keeps the aligner's edge (after a nasal or another
// closure the shutting is not heard, the opening is); shallow on both sides, no closure.
#include <cstddef>
#include <string_view>
#include <vector>

#include "articula/align/forced_alignment.hpp"
#include "articula/audio/audio_clip.hpp"

namespace articula {

// ClosureOptions: forced_alignment.hpp (part of AlignOptions).

// Whether an eSpeak mnemonic is a bilabial closure: p b m (and their variants p; b; m; m-
// ..., not "pf" style clusters).
bool isBilabialClosure(std::string_view mnemonic);

// Moves every bilabial phoneme of `alignment` onto its closure in `recording` (any rate,
// mono); the words' spans follow their phonemes. A phoneme an anchor starts, or whose
// successor an anchor starts, is left alone (the animator's boundary wins). Returns how many
// closures were found in the signal (the others kept the aligner's times).
std::size_t placeBilabialClosures(Alignment& alignment, const AudioClip& recording,
                                  const ClosureOptions& options = {},
                                  const std::vector<AlignmentAnchor>& anchors = {});

}  // namespace articula
