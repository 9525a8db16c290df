#pragma once
// UTF-8 decoding with byte offsets, for text the user types or loads (text_to_sounds.hpp).
//
// Well-formed means Unicode's Table 3-7: no overlong forms (C0 80, E0 80 80, F0 80 80 80),
// no UTF-16 surrogates (ED A0 80 .. ED BF BF), nothing above U+10FFFF (F4 90 .., F5..FF).
// Strict decoding throws Utf8Error naming the first bad byte's offset, e.g.
//   "invalid UTF-8 at byte 17: unexpected continuation byte 0x80".
// Lenient decoding replaces each maximal ill-formed subsequence (Unicode's "maximal subpart"
// practice, as the WHATWG decoder does) with one U+FFFD and records every replacement.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace articula {

inline constexpr char32_t kReplacementCharacter = 0xFFFD;

struct CodePoint {
    char32_t value = 0;
    std::size_t offset = 0;  // first byte in the source
    std::size_t length = 0;  // bytes in the source (1..4); for a replacement, the bad bytes
};

// One ill-formed subsequence that lenient decoding replaced by U+FFFD.
struct Utf8Replacement {
    std::size_t offset = 0;       // first bad byte
    std::size_t length = 0;       // bad bytes replaced (>= 1)
    std::string reason;           // e.g. "unexpected continuation byte 0x80"
    std::string message() const;  // "invalid UTF-8 at byte 17: <reason>"
};

class Utf8Error : public std::invalid_argument {
  public:
    Utf8Error(std::size_t offset, const std::string& reason);
    std::size_t offset() const { return offset_; }
    const std::string& reason() const { return reason_; }

  private:
    std::size_t offset_;
    std::string reason_;
};

enum class Utf8Mode { Strict, Lenient };

struct DecodedText {
    std::vector<CodePoint> codePoints;          // in source order, covering every byte
    std::vector<Utf8Replacement> replacements;  // lenient mode only, in source order
};

// Decodes the whole of `bytes`. Strict: throws Utf8Error at the first ill-formed byte.
// Lenient: never throws; replaced sequences appear as U+FFFD code points whose offset/length
// span the bad bytes. A leading byte-order mark is kept as U+FEFF (callers decide).
DecodedText decodeUtf8(std::string_view bytes, Utf8Mode mode = Utf8Mode::Strict);

// Decodes one code point at bytes[pos] (pos < bytes.size()). On success returns true and
// fills `out`. On an ill-formed sequence returns false, sets `out` to U+FFFD spanning the
// maximal ill-formed subpart (>= 1 byte) and `reason` to what is wrong.
bool decodeUtf8At(std::string_view bytes, std::size_t pos, CodePoint& out, std::string& reason);

// Appends the UTF-8 encoding of c (a scalar value; anything else appends U+FFFD).
void appendUtf8(std::string& out, char32_t c);

// "U+0451" (at least four hex digits).
std::string codePointName(char32_t c);

// 1-based line and column (column counted in code points) of a byte offset; lines end at
// "\n" ("\r\n" counts as one break, the "\r" belongs to the line before it).
struct LineColumn {
    std::size_t line = 1;
    std::size_t column = 1;
};

// Maps byte offsets of one text to line:column in O(log lines + line length).
// The text must outlive the index. Ill-formed bytes count as one column each.
class LineIndex {
  public:
    explicit LineIndex(std::string_view text);
    LineColumn at(std::size_t offset) const;  // offset in [0, text.size()]

  private:
    std::string_view text_;
    std::vector<std::size_t> lineStarts_;
};

}  // namespace articula
