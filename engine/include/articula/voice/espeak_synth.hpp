#pragma once
// Speech from text with eSpeak NG (libespeak-ng): the audio, and when each phoneme and word
// is heard in it. The one engine interface to the synthesiser: the speech module's espeak
// sound source (speech/espeak_phonemes.cpp) and the aligner build on it.
//
// eSpeak NG is optional at configure time (ARTICULA_WITH_ESPEAK). Without it this module is
// a stub: espeakAvailable() is false and synthesize() throws std::runtime_error "articula was
// built without eSpeak NG".
//
// eSpeak keeps global state (the voice, the parameters, one callback), so every call is
// serialised by one mutex inside; the library is initialised once, on the first call, in
// synchronous mode with phoneme events. Calls from several threads are safe (and run one
// after the other). Each call sets the voice, rate and pitch it asks for, but eSpeak NG 1.51
// keeps a trace of a female variant voice (en+f3): the next call with the base voice may
// time some phonemes up to ~12 ms differently from a fresh process.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "articula/audio/audio_clip.hpp"

namespace articula {

struct PhonemeEvent {
    std::string mnemonic;        // eSpeak's phoneme name ("m", "a#", "t;", "_:" for a pause)
    double start = 0, end = 0;   // seconds in the audio; end = the next event's start
    std::size_t textOffset = 0;  // byte offset into the input of the word it belongs to; a
                                 // pause: the byte just after the word before it (0 if none)
    int word = -1;               // index into Synthesis::words; -1 for a pause ("_:", "_")
                                 // and anything before the first word
};

struct WordEvent {
    double start = 0, end = 0;  // seconds: its first phoneme's start to its last one's end
    std::size_t textOffset = 0, textLength = 0;  // bytes in the input
};

struct SynthesisOptions {
    std::string voice;  // an eSpeak voice name, with a variant where wanted: "ru", "en+f3"
    double rate = 1.0;  // 1 = eSpeak's default speed (175 words a minute); eSpeak allows
                        // 80..450 wpm, so rate is in [80/175, 450/175]
    int pitch = -1;     // 0..100 (eSpeak's espeakPITCH), -1 = the voice's default (50)
};

struct Synthesis {
    AudioClip audio;  // mono float at eSpeak's rate (22050 Hz)
    // In time order and contiguous (each ends where the next starts), from eSpeak's lead-in
    // (the first starts at 0.01..0.05 s) to the end of the audio; closes with "_:" "_".
    std::vector<PhonemeEvent> phonemes;
    std::vector<WordEvent> words;  // in time order
};

// Throws std::invalid_argument for ill-formed UTF-8 ("invalid UTF-8 at byte N: ..."), a NUL
// byte in the text, an empty voice name, a rate outside eSpeak's range or a pitch outside
// -1..100; std::runtime_error for an unknown voice ("eSpeak NG has no voice 'xx'"), a
// failing synthesiser, or a build without eSpeak NG. Text with nothing to say gives an empty
// (or silent) clip and no phonemes.
Synthesis synthesize(std::string_view utf8Text, const SynthesisOptions& options);

// Whether this build has eSpeak NG (a build-time fact; the data is found at run time).
bool espeakAvailable();

// The message synthesize() throws when !espeakAvailable() (tests skip with it).
inline constexpr const char* kNoEspeakMessage = "articula was built without eSpeak NG";

}  // namespace articula
