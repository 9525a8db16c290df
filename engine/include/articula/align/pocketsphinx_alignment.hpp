#pragma once
// Phone-level forced alignment with PocketSphinx's trained US English acoustic model
// (Debian's libpocketsphinx-dev 0.8+5prealpha and pocketsphinx-en-us), issue 21:
//
//   1. the transcript's words (runs of letters and apostrophes, lower-cased) are looked up in
//      the model's CMUdict (cmudict-en-us.dict, every pronunciation it lists); a word it
//      lacks is spoken by eSpeak NG (en-us) and its phonemes mapped to ARPAbet;
//   2. a JSGF grammar of those phones, one alternative per pronunciation
//      (`public <s> = ( hh iy ) ( m ay t | m ay ) ...;`) over a dictionary whose words are the
//      model's phones, decoded with the C API (ps_init, ps_set_jsgf_string, ps_process_raw,
//      ps_seg_iter): the recording's phones with 10 ms frames; silences where it finds them
//      (fillers, <sil>) are pauses;
//   3. ARPAbet phones as eSpeak NG English mnemonics (AA -> A:, AH -> V, ER -> 3:, ...), so the
//      libraries' eSpeak phoneme maps (poses/en.json) give their poses;
//   4. no word shorter than `minWordSeconds`: a shorter one takes the time from its longer
//      neighbour (PocketSphinx gives every phone at least 3 frames, 30 ms, already).
// Confidence per phoneme: its acoustic score a frame (ps_seg_prob) against the utterance's
// median phone's, 1 up to the median, 0.5 at 2.5 times it, 0 at 4 times (alignRecording
// flags those under AlignOptions::lowConfidence and makes the take's low-confidence spans).
//
// Built only with ARTICULA_WITH_POCKETSPHINX; otherwise pocketsphinxAvailable() is false and
// alignWithPocketSphinx throws.
#include <string>
#include <string_view>
#include <vector>

#include "articula/align/forced_alignment.hpp"
#include "articula/audio/audio_clip.hpp"

namespace articula {

bool pocketsphinxAvailable();

// The transcript's words neither CMUdict nor eSpeak NG (mapped to ARPAbet) can pronounce
// (lower-cased), in order; empty when all can be.
std::vector<std::string> pocketsphinxUnknownWords(std::string_view transcript);

// Aligns `recording` (any rate, mono) to `transcript` (English). Throws std::invalid_argument
// for an empty recording or transcript, a word the dictionary lacks (naming it), or a
// decoder that finds no path; std::runtime_error when the model cannot be loaded.
Alignment alignWithPocketSphinx(const AudioClip& recording, std::string_view transcript,
                                double minWordSeconds = 0.04);

// ARPAbet (CMUdict, upper case, no stress digit) -> the eSpeak NG English mnemonic; "" for a
// phone it does not know.
std::string espeakMnemonicOfArpabet(std::string_view phone);

}  // namespace articula
