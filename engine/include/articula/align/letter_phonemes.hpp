#pragma once
// Which of a word's aligned phonemes each of its letters is, for letter libraries (the
// shipped Russian and Ukrainian ones) whose words have another number of letters than eSpeak
// has phonemes (issue 21): instead of spreading the letters evenly over the word, each
// letter gets the phonemes it is (a closure stays on the time of its m, p or b).
//
// A small alignment of the letter sequence with the mnemonic sequence (dynamic
// programming): a letter is 0 phonemes (ь ъ and the apostrophe are silent: free; another
// letter: costly), 1 phoneme (free when its sound fits the letter: м m, а a/A/V/@, в v/f, ...,
// else a cost), or 2 (я ю е ё є ї as j + vowel, щ as S; + tS;, free when they fit); a
// phoneme no letter writes (eSpeak's inserted ones) joins the letter before it at a cost.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace articula {

struct LetterSpan {
    std::size_t first = 0, end = 0;  // phonemes [first, end) of the word; empty: silent
};

// `letters`: the word's letters, one UTF-8 string each (case is ignored); `mnemonics`: its
// aligned phonemes' eSpeak mnemonics in order. nullopt when the two do not fit well enough
// (more mismatches than a third of the letters): the caller spreads the letters evenly.
std::optional<std::vector<LetterSpan>> lettersToPhonemes(const std::vector<std::string>& letters,
                                                         const std::vector<std::string>& mnemonics);

}  // namespace articula
