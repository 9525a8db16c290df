#include "articula/io/utf8.hpp"

#include <algorithm>
#include <cstdio>

namespace articula {

namespace {

std::string hexByte(unsigned char b) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "0x%02X", b);
    return buf;
}

bool isContinuation(unsigned char b) {
    return (b & 0xC0) == 0x80;
}

}  // namespace

std::string Utf8Replacement::message() const {
    return "invalid UTF-8 at byte " + std::to_string(offset) + ": " + reason;
}

Utf8Error::Utf8Error(std::size_t offset, const std::string& reason)
    : std::invalid_argument("invalid UTF-8 at byte " + std::to_string(offset) + ": " + reason),
      offset_(offset),
      reason_(reason) {}

bool decodeUtf8At(std::string_view bytes, std::size_t pos, CodePoint& out, std::string& reason) {
    const auto byteAt = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
    const unsigned char b0 = byteAt(pos);
    out = {kReplacementCharacter, pos, 1};
    if (b0 < 0x80) {
        out.value = b0;
        return true;
    }
    if (isContinuation(b0)) {
        reason = "unexpected continuation byte " + hexByte(b0);
        return false;
    }
    if (b0 == 0xC0 || b0 == 0xC1) {
        reason = "overlong encoding (lead byte " + hexByte(b0) + " only encodes U+0000..U+007F)";
        return false;
    }
    if (b0 >= 0xF8) {
        reason = "byte " + hexByte(b0) + " never occurs in UTF-8";
        return false;
    }
    if (b0 >= 0xF5) {
        reason = "lead byte " + hexByte(b0) + " would encode a code point above U+10FFFF";
        return false;
    }
    const std::size_t need = b0 < 0xE0 ? 2 : b0 < 0xF0 ? 3 : 4;
    // The second byte's range is narrower after some lead bytes (Unicode Table 3-7); that is
    // where overlongs, surrogates and values above U+10FFFF are caught.
    unsigned char lo = 0x80, hi = 0xBF;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
    char32_t value = b0 & (need == 2 ? 0x1F : need == 3 ? 0x0F : 0x07);
    for (std::size_t k = 1; k < need; ++k) {
        const std::size_t at = pos + k;
        if (at >= bytes.size()) {
            reason = "the " + std::to_string(need) + "-byte sequence starting with " + hexByte(b0) +
                     " is cut short by the end of the text";
            out.length = k;
            return false;
        }
        const unsigned char b = byteAt(at);
        if (k == 1 && isContinuation(b) && (b < lo || b > hi)) {
            const std::string pair = hexByte(b0) + " " + hexByte(b);
            if (b0 == 0xED)
                reason = "encodes a UTF-16 surrogate (" + pair + ")";
            else if (b0 == 0xF4)
                reason = "encodes a code point above U+10FFFF (" + pair + ")";
            else
                reason = "overlong encoding (" + pair + ")";
            out.length = 1;
            return false;
        }
        if (!isContinuation(b)) {
            reason = "the " + std::to_string(need) + "-byte sequence starting with " + hexByte(b0) +
                     " expects a continuation byte at byte " + std::to_string(at) + ", got " +
                     hexByte(b);
            out.length = k;
            return false;
        }
        value = (value << 6) | (b & 0x3F);
    }
    out.value = value;
    out.length = need;
    return true;
}

DecodedText decodeUtf8(std::string_view bytes, Utf8Mode mode) {
    DecodedText result;
    result.codePoints.reserve(bytes.size());
    std::string reason;
    for (std::size_t pos = 0; pos < bytes.size();) {
        CodePoint cp;
        if (!decodeUtf8At(bytes, pos, cp, reason)) {
            if (mode == Utf8Mode::Strict) throw Utf8Error(pos, reason);
            result.replacements.push_back({pos, cp.length, reason});
        }
        result.codePoints.push_back(cp);
        pos += cp.length;
    }
    result.codePoints.shrink_to_fit();
    return result;
}

void appendUtf8(std::string& out, char32_t c) {
    if (c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) c = kReplacementCharacter;
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (c >> 18));
        out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
}

std::string codePointName(char32_t c) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "U+%04X", static_cast<unsigned>(c));
    return buf;
}

LineIndex::LineIndex(std::string_view text) : text_(text) {
    lineStarts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
        if (text[i] == '\n') lineStarts_.push_back(i + 1);
}

LineColumn LineIndex::at(std::size_t offset) const {
    offset = std::min(offset, text_.size());
    const auto it = std::upper_bound(lineStarts_.begin(), lineStarts_.end(), offset);
    const std::size_t line = static_cast<std::size_t>(it - lineStarts_.begin());
    std::size_t column = 1;
    std::string reason;
    for (std::size_t pos = lineStarts_[line - 1]; pos < offset;) {
        CodePoint cp;
        decodeUtf8At(text_, pos, cp, reason);
        pos += cp.length;
        ++column;
    }
    return {line, column};
}

}  // namespace articula
