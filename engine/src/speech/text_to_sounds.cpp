#include "articula/speech/text_to_sounds.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "articula/io/case_fold.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/io/utf8.hpp"

namespace articula {

namespace {

enum class PauseKind { None, Word, Comma, Sentence };

bool isWhitespace(char32_t c) {
    return (c >= 0x09 && c <= 0x0D) || c == 0x20 || c == 0x85 || c == 0xA0 || c == 0x1680 ||
           (c >= 0x2000 && c <= 0x200A) || c == 0x2028 || c == 0x2029 || c == 0x202F ||
           c == 0x205F || c == 0x3000;
}

PauseKind punctuationPause(char32_t c) {
    switch (c) {
        case ',':
        case ';':
        case ':':
        case 0x2012:
        case 0x2013:
        case 0x2014:
        case 0x2015:  // ‒ – — ―
            return PauseKind::Comma;
        case '.':
        case '!':
        case '?':
        case 0x2026:  // …
            return PauseKind::Sentence;
        default:
            return PauseKind::None;
    }
}

// Typography that is not pronounced (see the header for the list and why).
bool isSilentMark(char32_t c) {
    switch (c) {
        case '"':
        case '\'':
        case '`':
        case '(':
        case ')':
        case '[':
        case ']':
        case '{':
        case '}':
        case '<':
        case '>':
        case '-':
        case '_':
        case '*':
        case '/':
        case '\\':
        case '|':
        case '~':
        case '^':
        case 0xA1:
        case 0xAB:
        case 0xAD:
        case 0xBB:
        case 0xBF:  // ¡ « soft-hyphen » ¿
        case 0x2010:
        case 0x2011:  // ‐ ‑
        case 0x2018:
        case 0x2019:
        case 0x201A:
        case 0x201C:
        case 0x201D:
        case 0x201E:
        case 0x2039:
        case 0x203A:  // ‹ ›
        case 0x200B:
        case 0x200C:
        case 0x200D:
        case 0x2060:
        case 0xFEFF:
            return true;
        default:
            return c >= 0x300 && c <= 0x36F;  // combining diacritical marks
    }
}

// One character of the text after case folding and composition; spans its source bytes.
struct Unit {
    std::size_t offset = 0;
    char32_t value = 0;
    std::uint32_t length = 0;
    bool replaced = false;  // ill-formed bytes (lenient mode)
};

struct FoldedText {
    std::vector<Unit> units;
    std::vector<std::string> reasons;  // why, for each replaced unit in order
};

// Decodes, lower-cases and composes in one pass (no intermediate code point array).
FoldedText foldText(std::string_view text, bool lenient) {
    FoldedText out;
    std::size_t leads = 0;
    for (const unsigned char c : text) leads += (c & 0xC0) != 0x80;
    out.units.reserve(leads);
    std::vector<Unit>& units = out.units;
    std::string reason;
    for (std::size_t pos = 0; pos < text.size();) {
        CodePoint cp;
        const bool ok = decodeUtf8At(text, pos, cp, reason);
        if (!ok && !lenient) throw Utf8Error(pos, reason);
        const Unit u{pos, ok ? toLowerCase(cp.value) : kReplacementCharacter,
                     static_cast<std::uint32_t>(cp.length), !ok};
        pos += cp.length;
        if (!ok) {
            out.reasons.push_back(reason);
            units.push_back(u);
            continue;
        }
        if (!units.empty() && !units.back().replaced) {
            Unit& prev = units.back();
            // Decomposed й (и + combining breve) and ё (е + combining diaeresis).
            const char32_t composed = (prev.value == 0x438 && u.value == 0x306)   ? 0x439
                                      : (prev.value == 0x435 && u.value == 0x308) ? 0x451
                                                                                  : 0;
            if (composed != 0) {
                prev.value = composed;
                prev.length += u.length;
                continue;
            }
            // Any other combining mark (a stress accent) belongs to the character before it.
            if (u.value >= 0x300 && u.value <= 0x36F) {
                prev.length += u.length;
                continue;
            }
        }
        units.push_back(u);
    }
    return out;
}

// The library's keys and aliases, case-folded, in a trie over code points: the longest key
// at a position is found in one walk as long as that key (not one lookup per prefix length).
class KeyMatcher {
  public:
    explicit KeyMatcher(const PoseLibrary& library) {
        for (std::size_t p = 0; p < library.poses.size(); ++p) {
            const std::string& key = library.poses[p].key;
            if (key.empty() || key == kRestPoseKey) continue;
            add(toLowerCase(key), static_cast<int>(p));
        }
        for (const auto& [alias, target] : library.aliases) {
            const int p = library.poseIndex(target);
            if (p < 0)
                throw std::invalid_argument("alias '" + alias + "' -> '" + target +
                                            "': the library has no pose '" + target + "'");
            if (!alias.empty()) add(toLowerCase(alias), p);  // a pose key keeps precedence
        }
    }

    // The pose whose key is the longest prefix of units[i..]; {pose, units used} or {-1, 0}.
    std::pair<int, std::size_t> match(const std::vector<Unit>& units, std::size_t i) const {
        std::pair<int, std::size_t> best{-1, 0};
        std::uint32_t node = 0;
        for (std::size_t k = i; k < units.size() && !units[k].replaced; ++k) {
            const auto it = edges_.find(edge(node, units[k].value));
            if (it == edges_.end()) break;
            node = it->second;
            if (pose_[node] >= 0) best = {pose_[node], k - i + 1};
        }
        return best;
    }

  private:
    static std::uint64_t edge(std::uint32_t node, char32_t c) {
        return (std::uint64_t(node) << 32) | std::uint64_t(c);
    }

    void add(const std::string& folded, int pose) {
        std::string reason;
        std::uint32_t node = 0;
        for (std::size_t pos = 0; pos < folded.size();) {
            CodePoint cp;
            // Ill-formed bytes never equal the text's (replaced units do not match).
            if (!decodeUtf8At(folded, pos, cp, reason)) return;
            pos += cp.length;
            const auto [it, added] =
                edges_.try_emplace(edge(node, cp.value), std::uint32_t(pose_.size()));
            if (added) pose_.push_back(-1);
            node = it->second;
        }
        if (pose_[node] < 0) pose_[node] = pose;  // the first (a pose key) keeps precedence
    }

    std::vector<int> pose_{-1};  // per node; node 0 is the root (the empty key)
    std::unordered_map<std::uint64_t, std::uint32_t> edges_;
};

double checkedPause(std::optional<double> override, double fromLibrary, const char* name) {
    const double value = override.value_or(fromLibrary);
    if (!std::isfinite(value) || value < 0)
        throw std::invalid_argument(std::string(name) + " pause must be >= 0 seconds, got " +
                                    std::to_string(value));
    return value;
}

bool isDigit(char32_t c) {
    return c >= '0' && c <= '9';
}

// The number starting at units[i] (a digit): digits, and "." or "," between two digits.
std::size_t numberEnd(const std::vector<Unit>& units, std::size_t i) {
    std::size_t end = i;
    while (end < units.size() && !units[end].replaced) {
        const char32_t c = units[end].value;
        const bool separator = (c == '.' || c == ',') && end + 1 < units.size() && end > i &&
                               isDigit(units[end + 1].value) && !units[end + 1].replaced;
        if (!isDigit(c) && !separator) break;
        ++end;
    }
    return end;
}

// Source bytes of units [first, last) shown in a message: printable, at most 32 characters.
std::string excerpt(std::string_view text, const std::vector<Unit>& units, std::size_t first,
                    std::size_t last) {
    constexpr std::size_t kMax = 32;
    const bool cut = last - first > kMax;
    if (cut) last = first + kMax;
    std::string out;
    for (std::size_t k = first; k < last; ++k) {
        if (units[k].replaced)
            appendUtf8(out, kReplacementCharacter);
        else
            out.append(text.substr(units[k].offset, units[k].length));
    }
    out = printable(out);
    if (cut) out += "\u2026";
    return out;
}

std::string quoted(const Unit& u) {
    std::string c;
    appendUtf8(c, u.value);
    // A control, a C1 control or a bidi override is named only (it would act on a terminal).
    if (printable(c) != c) return codePointName(u.value);
    return "'" + c + "' (" + codePointName(u.value) + ")";
}

}  // namespace

SoundSequence textToSounds(std::string_view text, const PoseLibrary& library,
                           const TextOptions& options) {
    if (!std::isfinite(options.rate) || options.rate <= 0)
        throw std::invalid_argument("rate must be > 0, got " + std::to_string(options.rate));
    if (!std::isfinite(library.defaultDuration) || library.defaultDuration <= 0)
        throw std::invalid_argument("the library's default duration must be > 0 seconds, got " +
                                    std::to_string(library.defaultDuration));
    for (const Pose& pose : library.poses)
        if (pose.duration && (!std::isfinite(*pose.duration) || *pose.duration <= 0))
            throw std::invalid_argument("pose '" + pose.key + "': duration must be > 0 seconds");
    int fallback = -1;
    if (library.unknown == UnknownPolicy::Fallback) {
        fallback = library.poseIndex(library.fallbackPose);
        if (fallback < 0)
            throw std::invalid_argument("unknown letters fall back to pose '" +
                                        library.fallbackPose + "', which the library lacks");
    }
    const double pauseLength[] = {
        0.0,
        checkedPause(options.wordPause, library.pauses.word, "word") / options.rate,
        checkedPause(options.commaPause, library.pauses.comma, "comma") / options.rate,
        checkedPause(options.sentencePause, library.pauses.sentence, "sentence") / options.rate,
    };
    const int restPose = library.poseIndex(kRestPoseKey);
    KeyMatcher matcher(library);

    const FoldedText folded = foldText(text, options.lenient);
    const std::vector<Unit>& units = folded.units;

    SoundSequence out;
    out.sounds.reserve(units.size());  // at most one sound a character
    // Units each sound covers, [first, last), to fill Sound::text at the end.
    std::vector<std::pair<std::size_t, std::size_t>> spans;
    spans.reserve(units.size());

    const auto letterDuration = [&](int pose) {
        return library.poses[pose].duration.value_or(library.defaultDuration) / options.rate;
    };
    const auto addLetter = [&](int pose, std::size_t first, std::size_t last) {
        Sound s;
        s.key = library.poses[pose].key;
        s.kind = Sound::Kind::Letter;
        s.duration = letterDuration(pose);
        s.pose = pose;
        out.sounds.push_back(std::move(s));
        spans.emplace_back(first, last);
    };
    const auto addPause = [&](PauseKind kind, std::size_t unit) {
        const double length = pauseLength[static_cast<int>(kind)];
        if (length <= 0) return;
        if (!out.sounds.empty() && out.sounds.back().kind == Sound::Kind::Pause) {
            Sound& prev = out.sounds.back();
            prev.duration = std::max(prev.duration, length);
            spans.back().second = unit + 1;
            return;
        }
        Sound s;
        s.key = kRestPoseKey;
        s.kind = Sound::Kind::Pause;
        s.duration = length;
        s.pose = restPose;
        out.sounds.push_back(std::move(s));
        spans.emplace_back(unit, unit + 1);
    };
    // The word around a unit (the non-whitespace run it is in), found once per word.
    std::size_t wordStart = 0, wordEnd = 0;
    const auto inWord = [&](std::size_t i) {
        if (i >= wordEnd) {
            wordEnd = i;
            while (wordEnd < units.size() &&
                   (units[wordEnd].replaced || !isWhitespace(units[wordEnd].value)))
                ++wordEnd;
        }
        return excerpt(text, units, wordStart, wordEnd);
    };
    const auto fallbackOrSkip = [&]() {
        return fallback >= 0
                   ? "; spoken as the fallback pose '" + printable(library.fallbackPose) + "'"
                   : std::string("; skipped");
    };
    const auto unknown = [&](std::size_t i, TextReport::Kind kind, const std::string& what) {
        const Unit& u = units[i];
        TextReport r;
        r.kind = kind;
        r.offset = u.offset;
        r.length = u.length;
        appendUtf8(r.text, u.value);
        r.spokenAsFallback = fallback >= 0;
        const std::string word = inWord(i);
        r.message = "byte " + std::to_string(u.offset) + ": " + what +
                    (wordEnd - wordStart > 1 ? " in '" + word + "'" : "") + fallbackOrSkip();
        out.reports.push_back(std::move(r));
        if (fallback >= 0) addLetter(fallback, i, i + 1);
    };
    // A number: one report for all its digits (the header's rule 5).
    const auto number = [&](std::size_t i, std::size_t end) {
        TextReport r;
        r.kind = TextReport::Kind::Number;
        r.offset = units[i].offset;
        r.length = units[end - 1].offset + units[end - 1].length - r.offset;
        r.text.assign(text.substr(r.offset, r.length));
        r.spokenAsFallback = fallback >= 0;
        const std::string word = inWord(i);
        const std::string shown = excerpt(text, units, i, end);
        r.message = "byte " + std::to_string(r.offset) + ": the number '" + shown + "'" +
                    (word != shown ? " in '" + word + "'" : "") +
                    " is not spoken: letters have no number words (write it in words, or speak "
                    "with the eSpeak source, which reads numbers)" +
                    (fallback >= 0 ? "; its digits are spoken as the fallback pose '" +
                                         printable(library.fallbackPose) + "'"
                                   : std::string("; skipped"));
        out.reports.push_back(std::move(r));
        if (fallback >= 0)
            for (std::size_t k = i; k < end; ++k)
                if (isDigit(units[k].value)) addLetter(fallback, k, k + 1);
    };
    const auto spaceAt = [&](std::size_t i) {
        return i >= units.size() || isWhitespace(units[i].value);
    };

    std::size_t replaced = 0;
    for (std::size_t i = 0; i < units.size();) {
        const Unit& u = units[i];
        if (u.replaced) {
            unknown(i, TextReport::Kind::InvalidUtf8,
                    "invalid UTF-8: " + folded.reasons[replaced++]);
            ++i;
            continue;
        }
        if (isWhitespace(u.value)) {
            addPause(PauseKind::Word, i++);
            wordStart = i;
            continue;
        }
        if (const auto [pose, used] = matcher.match(units, i); used > 0) {
            addLetter(pose, i, i + used);
            i += used;
            continue;
        }
        if (isDigit(u.value)) {
            const std::size_t end = numberEnd(units, i);
            number(i, end);
            i = end;
            continue;
        }
        PauseKind pause = punctuationPause(u.value);
        if (u.value == '-' && (i == 0 || spaceAt(i - 1)) && spaceAt(i + 1))
            pause = PauseKind::Comma;  // a spaced hyphen stands for a dash
        if (pause != PauseKind::None) {
            addPause(pause, i++);
            continue;
        }
        if (!isSilentMark(u.value))
            unknown(i, TextReport::Kind::UnknownCharacter, "no pose for " + quoted(u));
        ++i;
    }

    for (std::size_t s = 0; s < out.sounds.size(); ++s) {
        Sound& sound = out.sounds[s];
        const auto [first, last] = spans[s];
        sound.offset = units[first].offset;
        sound.length = units[last - 1].offset + units[last - 1].length - sound.offset;
        if (folded.reasons.empty()) {
            sound.text.assign(text.substr(sound.offset, sound.length));
        } else {
            for (std::size_t k = first; k < last; ++k) {
                if (units[k].replaced)
                    appendUtf8(sound.text, kReplacementCharacter);
                else
                    sound.text.append(text.substr(units[k].offset, units[k].length));
            }
        }
    }
    if (out.sounds.capacity() > out.sounds.size() + out.sounds.size() / 4)
        out.sounds.shrink_to_fit();
    return out;
}

std::string placedMessage(const TextReport& report) {
    if (report.line == 0) return report.message;
    return std::to_string(report.line) + ":" + std::to_string(report.column) + ": " +
           report.message;
}

}  // namespace articula
