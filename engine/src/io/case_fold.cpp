#include "articula/io/case_fold.hpp"

#include "articula/io/utf8.hpp"

namespace articula {

namespace {

// Blocks where an upper-case letter at an even code point is followed by its small letter.
bool evenUpperPair(char32_t c, char32_t first, char32_t last) {
    return c >= first && c <= last && (c - first) % 2 == 0;
}

}  // namespace

char32_t toLowerCase(char32_t c) {
    if (c < 0x80) return (c >= 'A' && c <= 'Z') ? c + 0x20 : c;
    // Latin-1 Supplement.
    if (c >= 0xC0 && c <= 0xDE && c != 0xD7) return c + 0x20;
    // Latin Extended-A: pairs start on even code points, except U+0139..U+0148 and
    // U+0179..U+017E which start on odd ones; U+0130 (I with dot) lower-cases to plain i.
    if (c == 0x130) return 'i';
    if (c == 0x178) return 0xFF;
    if ((c >= 0x139 && c <= 0x148) || (c >= 0x179 && c <= 0x17E)) return (c % 2 == 1) ? c + 1 : c;
    if (c >= 0x100 && c <= 0x17F && c != 0x138 && c != 0x149 && c != 0x17F)
        return (c % 2 == 0) ? c + 1 : c;
    // Greek.
    if (c == 0x386) return 0x3AC;
    if (c >= 0x388 && c <= 0x38A) return c + 0x25;
    if (c == 0x38C) return 0x3CC;
    if (c == 0x38E || c == 0x38F) return c + 0x3F;
    if (c >= 0x391 && c <= 0x3AB && c != 0x3A2) return c + 0x20;
    // Cyrillic.
    if (c >= 0x410 && c <= 0x42F) return c + 0x20;
    if (c >= 0x400 && c <= 0x40F) return c + 0x50;
    if (evenUpperPair(c, 0x460, 0x481) || evenUpperPair(c, 0x48A, 0x4BF) ||
        evenUpperPair(c, 0x4D0, 0x52F))
        return c + 1;
    if (c == 0x4C0) return 0x4CF;
    if (c >= 0x4C1 && c <= 0x4CE && c % 2 == 1) return c + 1;
    return c;
}

std::string toLowerCase(std::string_view utf8) {
    std::string out;
    out.reserve(utf8.size());
    std::string reason;
    for (std::size_t pos = 0; pos < utf8.size();) {
        CodePoint cp;
        if (decodeUtf8At(utf8, pos, cp, reason))
            appendUtf8(out, toLowerCase(cp.value));
        else
            out.append(utf8.substr(pos, cp.length));
        pos += cp.length;
    }
    return out;
}

}  // namespace articula
