#include "articula/library/pose_coverage.hpp"

#include <set>

#include "articula/io/case_fold.hpp"
#include "articula/io/utf8.hpp"

namespace articula {
namespace {

bool isSpace(char32_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == 0xA0 || c == 0xFEFF ||
           (c >= 0x2000 && c <= 0x200B) || c == 0x3000;
}

}  // namespace

PoseCoverage poseCoverage(const PoseLibrary& library) {
    PoseCoverage out;
    const DecodedText decoded = decodeUtf8(library.alphabet, Utf8Mode::Lenient);
    std::set<std::string> seen;
    for (const CodePoint& cp : decoded.codePoints) {
        if (cp.value == kReplacementCharacter || isSpace(cp.value)) continue;
        std::string letter;
        appendUtf8(letter, toLowerCase(cp.value));
        if (!seen.insert(letter).second) continue;
        LetterCoverage c;
        c.letter = letter;
        for (const Pose& p : library.poses)
            if (p.key != kRestPoseKey && toLowerCase(p.key) == letter) {
                c.source = LetterCoverage::Source::Pose;
                c.poseKey = p.key;
                break;
            }
        if (c.source == LetterCoverage::Source::Missing)
            for (const auto& [from, to] : library.aliases)
                if (toLowerCase(from) == letter && library.findPose(to)) {
                    c.source = LetterCoverage::Source::Alias;
                    c.poseKey = to;
                    break;
                }
        if (c.source != LetterCoverage::Source::Missing) ++out.covered;
        out.letters.push_back(std::move(c));
    }
    return out;
}

}  // namespace articula
