#pragma once
// Lower-casing of code points by an explicit table, so the result does not depend on the
// process locale (towlower under a "C" locale leaves Cyrillic alone, and glibc's tables
// differ between versions). Covered, upper -> lower:
//   Basic Latin       A-Z -> a-z
//   Latin-1           U+00C0..U+00DE (not U+00D7 x) -> +0x20
//   Latin Extended-A  U+0100..U+017F case pairs (incl. U+0178 -> U+00FF, U+0130 -> i)
//   Greek             U+0386..U+03AB -> their small letters
//   Cyrillic          U+0410..U+042F -> U+0430..U+044F (А-Я, Russian),
//                     U+0400..U+040F -> U+0450..U+045F (Ѐ Ё Ђ Ѓ Є Ѕ І Ї Ј Љ Њ Ћ Ќ Ѝ Ў Џ),
//                     U+0460..U+0481, U+048A..U+04BF, U+04D0..U+052F even/odd pairs,
//                     U+04C0 -> U+04CF, U+04C1..U+04CE odd/even pairs
// Everything else is returned unchanged. Ё folds to ё, never to е: a library that wants ё
// spoken as another pose says so with an alias.
#include <string>
#include <string_view>

namespace articula {

char32_t toLowerCase(char32_t c);

// Lower-cases every code point of a well-formed UTF-8 string (ill-formed bytes are copied).
std::string toLowerCase(std::string_view utf8);

}  // namespace articula
