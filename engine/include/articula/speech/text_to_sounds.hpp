#pragma once
// Text to sounds (MODEL.md §5-6): which pose each piece of a UTF-8 text is spoken with, how
// long, and where it came from in the source (so a UI can highlight what is being said).
//
// The rules, in the order they are tried at each position of the text (docs/TRACKS.md):
//  1. Whitespace (space, tab, line breaks, NBSP and the other Unicode spaces) -> word pause.
//  2. The library's keys and aliases, case-folded (case_fold.hpp), longest match first, so a
//     two-letter key ("дж") wins over its first letter. A pose key wins over an alias that
//     folds to the same text. The rest key ("rest") is never matched from text.
//  3. ", ; : — – ‒ ―" and a hyphen-minus with whitespace (or the text's edge) on both sides
//     -> comma pause; ". ! ? …" -> sentence pause.
//  4. Marks that are not pronounced make no sound and no report: quotes " ' ` « » „ “ ” ‘ ’
//     ‚ ‹ ›, brackets ( ) [ ] { } < >, a hyphen-minus inside a word (кто-то), ‐ ‑ _ * / \ | ~
//     ^ ¡ ¿, the soft hyphen, zero-width characters, a byte-order mark, and combining marks
//     U+0300..U+036F (e.g. the stress accent in "мáма"). A combining mark is part of the
//     character before it (its bytes are in that sound's text), except that и + U+0306 and
//     е + U+0308 (decomposed й and ё, either case) are composed, and spoken as й and ё.
//  5. A number the library has no keys for (ASCII digits, with "." or "," between digits:
//     "2026", "2,5") is one report of its own (TextReport::Kind::Number) saying it is not
//     spoken: letters have no number words, so write it out in words or speak with the
//     eSpeak source, which reads numbers in the voice's language. Its digits are skipped or
//     spoken as library.fallbackPose, as library.unknown says.
//  6. Anything else (symbols such as % or @, letters the library lacks) is reported with its
//     byte offset, the character and the word it is in ("byte 0: no pose for 'h' (U+0068)
//     in 'hello'; skipped"), and either skipped or spoken as library.fallbackPose, as
//     library.unknown says. Never silently.
// Pauses next to each other (only whitespace, pause punctuation, silent marks or skipped
// characters between them) collapse into one pause as long as the longest of them; it
// spans the source from its first to its last character. A pause of length 0 is dropped.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "articula/audio/audio_clip.hpp"
#include "articula/head/pose_library.hpp"

namespace articula {

struct Sound {
    enum class Kind {
        Letter,  // a pose of the library (matched, aliased, or the unknown fallback)
        Pause,   // whitespace / punctuation: the rest pose
        Rest     // the timeline's padding at the start and the end (timeline.hpp)
    };
    std::string key;         // the pose key spoken (after aliases); "rest" for pauses/rest
    std::string text;        // the source text covered; ill-formed bytes (lenient) as U+FFFD
    std::size_t offset = 0;  // first byte in the source
    std::size_t length = 0;  // bytes in the source (0 for the timeline's padding)
    Kind kind = Kind::Letter;
    double duration = 0.0;  // seconds, already divided by the rate; > 0
    int pose = -1;          // index in library.poses; pauses/rest: the rest pose's index,
                            // or -1 when the library has no "rest" pose (all muscles at 0)
    std::string phoneme;    // the eSpeak mnemonic it was spoken from ("m;"), "" for letters
    // A closure that must be seen (a bilabial from eSpeak: p b m): under ReachRule::Centre
    // its pose is held for its whole interval (timeline.hpp). The letter rules leave it off.
    bool closure = false;
};

struct TextOptions {
    bool lenient = false;  // ill-formed UTF-8: replace and report instead of throwing
    double rate = 1.0;     // speech rate multiplier, > 0: every duration is divided by it
    // Pause lengths in seconds (>= 0) instead of library.pauses; 0 removes that pause.
    std::optional<double> wordPause;
    std::optional<double> commaPause;
    std::optional<double> sentencePause;
};

struct TextReport {
    enum class Kind {
        UnknownCharacter,  // no pose, not a separator or a silent mark
        InvalidUtf8,       // lenient mode: ill-formed bytes replaced by U+FFFD
        UnmappedPhoneme,   // an eSpeak phoneme the library's map has no pose for
        Number             // digits the letter rules cannot speak (rule 5 above)
    };
    Kind kind = Kind::UnknownCharacter;
    std::size_t offset = 0;         // first byte in the source
    std::size_t length = 0;         // bytes
    std::string text;               // the character (U+FFFD for ill-formed bytes), the number
    bool spokenAsFallback = false;  // false: skipped
    // "byte 12: no pose for 'ж' (U+0436) in 'жук'; skipped" or
    // "byte 12: invalid UTF-8: unexpected continuation byte 0x80; spoken as fallback 'а'"
    // (always starting "byte N: ", so a caller may put file:line:column before it).
    std::string message;
    // 1-based line and column (in code points) of `offset` in the input: filled by speak()
    // and SpeechCache (pipeline.hpp); 0 where a source made the report and nobody placed it.
    std::size_t line = 0;
    std::size_t column = 0;
};

// "2:5: byte 9: no pose for ..." once line and column are filled, else the message.
std::string placedMessage(const TextReport& report);

struct SoundSequence {
    std::vector<Sound> sounds;        // Letter and Pause sounds in source order
    std::vector<TextReport> reports;  // in source order
    // A source that speaks (espeak): its audio, whose t = 0 is the first sound's start and
    // whose length is the sounds' total duration. None for the letter rules.
    std::optional<AudioClip> audio;
};

// Throws Utf8Error (utf8.hpp) for ill-formed UTF-8 unless options.lenient, and
// std::invalid_argument for a rate <= 0 or non-finite, a negative pause, a library whose
// defaultDuration or a pose duration is not > 0, an alias naming no pose, or an unknown
// policy of Fallback whose fallbackPose is not a pose. Linear in the text's length.
SoundSequence textToSounds(std::string_view text, const PoseLibrary& library,
                           const TextOptions& options = {});

}  // namespace articula
