#include "articula/align/aligned_source.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <vector>

#include "articula/align/bilabial_closures.hpp"
#include "articula/align/letter_phonemes.hpp"

namespace articula {
namespace {

Sound pauseSound(const PoseLibrary& library, double start, double end, std::size_t offset) {
    Sound s;
    s.key = "rest";
    s.kind = Sound::Kind::Pause;
    s.duration = end - start;
    s.offset = offset;
    s.pose = library.poseIndex("rest");
    return s;
}

// An eSpeak mnemonic's nearest letter pose, for libraries without a phoneme map whose
// letters cannot spell the word (English words with the Russian library): the mouth shape
// of a Cyrillic letter, else of a Latin one. The whole mnemonic is tried, then its first
// character (so "a#", "aI", "i:" find their vowel).
int genericPose(const PoseLibrary& library, const std::string& mnemonic) {
    static const std::map<std::string, std::vector<const char*>> shapes = {
        {"a", {"а", "a"}},      {"A", {"а", "a"}},        {"@", {"а", "a"}},
        {"V", {"а", "a"}},      {"3", {"э", "е", "e"}},   {"E", {"э", "е", "e"}},
        {"e", {"е", "э", "e"}}, {"i", {"и", "i"}},        {"I", {"и", "ы", "i"}},
        {"y", {"ы", "и", "y"}}, {"o", {"о", "o"}},        {"O", {"о", "o"}},
        {"0", {"о", "o"}},      {"u", {"у", "u"}},        {"U", {"у", "u"}},
        {"w", {"у", "в", "w"}}, {"m", {"м", "m"}},        {"p", {"п", "p"}},
        {"b", {"б", "b"}},      {"f", {"ф", "f"}},        {"v", {"в", "v"}},
        {"t", {"т", "t"}},      {"d", {"д", "d"}},        {"n", {"н", "n"}},
        {"N", {"н", "n"}},      {"l", {"л", "l"}},        {"r", {"р", "r"}},
        {"s", {"с", "s"}},      {"z", {"з", "z"}},        {"S", {"ш", "s"}},
        {"Z", {"ж", "z"}},      {"T", {"с", "т", "t"}},   {"D", {"з", "д", "d"}},
        {"tS", {"ч", "c"}},     {"dZ", {"дж", "ж", "j"}}, {"ts", {"ц", "c"}},
        {"k", {"к", "k"}},      {"g", {"г", "g"}},        {"x", {"х", "h"}},
        {"h", {"х", "h"}},      {"j", {"й", "j"}},        {"c", {"к", "k"}},
        {"J", {"й", "j"}},      {"R", {"р", "r"}}};
    for (const std::string& key : {mnemonic, mnemonic.substr(0, 1)}) {
        const auto found = shapes.find(key);
        if (found == shapes.end()) continue;
        for (const char* letter : found->second)
            if (int pose = library.poseIndex(letter); pose >= 0) return pose;
    }
    return -1;
}

// The mouth leads the sound: every phoneme starts `lead` seconds early (into the pause or
// the phoneme before it, which keeps at least 10 ms), but never before the release of a
// bilabial closure just before it: a closure never opens before its burst.
Alignment leadShapes(Alignment a, double lead) {
    constexpr double kKeep = 0.01;
    std::vector<double> starts(a.phonemes.size());
    for (std::size_t k = 0; k < a.phonemes.size(); ++k) {
        const AlignedPhoneme& p = a.phonemes[k];
        double s = std::max(0.0, p.start - lead);
        if (k > 0) {
            const AlignedPhoneme& prev = a.phonemes[k - 1];
            if (prev.end < p.start - 1e-9)
                s = std::max(s, prev.end);  // into the pause before it only
            else if (isBilabialClosure(prev.mnemonic))
                s = p.start;  // the closure's release: not before it
            else
                s = std::max(s, starts[k - 1] + kKeep);
        }
        starts[k] = std::min(s, p.start);
    }
    for (std::size_t k = 0; k < a.phonemes.size(); ++k) {
        AlignedPhoneme& p = a.phonemes[k];
        const bool touching = k + 1 < a.phonemes.size() && a.phonemes[k + 1].start <= p.end + 1e-9;
        p.start = starts[k];
        if (touching)
            p.end = starts[k + 1];
        else if (k + 1 < a.phonemes.size())
            p.end = std::min(p.end, starts[k + 1]);
        p.end = std::max(p.end, p.start);
    }
    return a;
}

// An m before a pause (a phrase end) keeps the lips shut into it: its murmur fades into the
// silence (the detector calls the quiet tail silence, PocketSphinx runs the m on through it)
// and the lips part only as the mouth relaxes to rest, so the closure is held
// kHoldSeconds, up to where the next shape starts. A p or b opens on its burst instead.
void holdClosedBeforeRest(Alignment& a) {
    constexpr double kHoldSeconds = 0.25;
    for (std::size_t k = 0; k < a.phonemes.size(); ++k) {
        AlignedPhoneme& p = a.phonemes[k];
        if (p.mnemonic.empty() || p.mnemonic[0] != 'm' || !isBilabialClosure(p.mnemonic)) continue;
        const double next = k + 1 < a.phonemes.size() ? a.phonemes[k + 1].start : a.duration;
        if (next > p.end + 1e-9) p.end = std::min(next, p.end + kHoldSeconds);
    }
}

// The shapes as they show: led, closures held (see above).
Alignment ledAlignment(Alignment a, double lead) {
    if (lead > 0) a = leadShapes(std::move(a), lead);
    holdClosedBeforeRest(a);
    return a;
}

}  // namespace

AlignedRecordingSource::AlignedRecordingSource(Alignment alignment, std::string transcript,
                                               double leadSeconds)
    : alignment_(std::move(alignment)),
      led_(ledAlignment(alignment_, leadSeconds)),
      transcript_(std::move(transcript)),
      leadSeconds_(leadSeconds) {}

SoundSequence AlignedRecordingSource::sounds(std::string_view, const PoseLibrary& library,
                                             const SpeechOptions& options) const {
    SoundSequence out;
    const bool mapped = library.espeak && !library.espeak->phonemes.empty();
    double at = 0.0;
    int previousPose = library.poseIndex("rest");
    std::string previousKey = "rest";
    auto gapTo = [&](double t, std::size_t offset) {
        if (t > at + 1e-9) out.sounds.push_back(pauseSound(library, at, t, offset));
        at = std::max(at, t);
    };
    auto letter = [&](const std::string& key, int pose, double duration, std::size_t offset,
                      std::size_t length, const std::string& text,
                      const std::string& phoneme = {}) {
        Sound s;
        s.phoneme = phoneme;  // the segment's label: "m → м" (the editor's timeline)
        s.key = key;
        s.kind = Sound::Kind::Letter;
        s.pose = pose;
        s.duration = duration;
        s.offset = offset;
        s.length = length;
        s.text = text;
        out.sounds.push_back(std::move(s));
    };
    const auto& words = led_.words;
    if (mapped) {
        for (const AlignedPhoneme& p : led_.phonemes) {
            if (!(p.end > p.start)) continue;
            const AlignedWord* w = p.word >= 0 ? &words[static_cast<std::size_t>(p.word)] : nullptr;
            const std::size_t offset = w ? w->textOffset : 0, length = w ? w->textLength : 0;
            gapTo(p.start, offset);
            const auto found = library.espeak->phonemes.find(p.mnemonic);
            int pose =
                found == library.espeak->phonemes.end() ? -1 : library.poseIndex(found->second);
            std::string key = pose >= 0 ? found->second : previousKey;
            if (pose < 0) {
                pose = previousPose;
                TextReport r;
                r.offset = offset;
                r.length = length;
                r.text = p.mnemonic;
                r.message = "byte " + std::to_string(offset) + ": no pose for eSpeak phoneme '" +
                            p.mnemonic + "'; spoken as the previous pose";
                out.reports.push_back(std::move(r));
            }
            letter(key, pose, p.end - std::max(at, p.start), offset, length, w ? w->text : "",
                   p.mnemonic);
            previousPose = pose;
            previousKey = key;
            at = p.end;
        }
    } else {
        // Letter rules per word, spread over the word's aligned phonemes (its span minus the
        // pauses inside it).
        TextOptions text;
        text.lenient = true;
        for (std::size_t k = 0; k < words.size(); ++k) {
            const AlignedWord& w = words[k];
            std::vector<std::pair<double, double>> pieces;
            for (const AlignedPhoneme& p : led_.phonemes)
                if (p.word == static_cast<int>(k) && p.end > p.start) {
                    if (!pieces.empty() && p.start <= pieces.back().second + 1e-9)
                        pieces.back().second = p.end;
                    else
                        pieces.push_back({p.start, p.end});
                }
            if (pieces.empty()) continue;
            SoundSequence letters = textToSounds(w.text, library, text);
            std::vector<const Sound*> spoken;
            for (const Sound& s : letters.sounds)
                if (s.kind == Sound::Kind::Letter) spoken.push_back(&s);
            if (spoken.empty()) {
                // The library's letters cannot spell this word: each phoneme by its nearest
                // letter shape (genericPose), in its own aligned time.
                for (const AlignedPhoneme& p : led_.phonemes) {
                    if (p.word != static_cast<int>(k) || !(p.end > p.start)) continue;
                    gapTo(p.start, w.textOffset);
                    int pose = genericPose(library, p.mnemonic);
                    if (pose < 0) pose = previousPose;
                    const std::string key =
                        pose >= 0 ? library.poses[static_cast<std::size_t>(pose)].key : "rest";
                    letter(key, pose, p.end - std::max(at, p.start), w.textOffset, w.textLength,
                           w.text, p.mnemonic);
                    previousPose = pose;
                    at = p.end;
                }
                continue;
            }
            for (TextReport r : letters.reports) {
                r.offset += w.textOffset;
                out.reports.push_back(std::move(r));
            }
            // As many letters as phonemes ("мама": m A m a#): each letter in its phoneme's own
            // aligned time, labelled with it, rather than spread evenly over the word.
            std::vector<const AlignedPhoneme*> own;
            for (const AlignedPhoneme& p : led_.phonemes)
                if (p.word == static_cast<int>(k) && p.end > p.start) own.push_back(&p);
            if (own.size() == spoken.size()) {
                for (std::size_t j = 0; j < own.size(); ++j) {
                    const AlignedPhoneme& p = *own[j];
                    const Sound& s = *spoken[j];
                    gapTo(p.start, w.textOffset);
                    letter(s.key, s.pose, p.end - std::max(at, p.start), w.textOffset + s.offset,
                           s.length, s.text, p.mnemonic);
                    at = p.end;
                }
                continue;
            }
            // Other counts: each letter on the phonemes it is (letter_phonemes.hpp: silent ь ъ,
            // я ю е ё є ї щ two sounds), when letters and phonemes fit.
            std::vector<std::string> letterTexts, mnemonics;
            for (const Sound* s : spoken) letterTexts.push_back(s->text);
            for (const AlignedPhoneme* p : own) mnemonics.push_back(p->mnemonic);
            if (const auto spans = lettersToPhonemes(letterTexts, mnemonics)) {
                for (std::size_t j = 0; j < spoken.size(); ++j) {
                    const LetterSpan& span = (*spans)[j];
                    if (span.end <= span.first) continue;  // silent: the shape before it stays
                    const AlignedPhoneme& first = *own[span.first];
                    const AlignedPhoneme& last = *own[span.end - 1];
                    std::string label;
                    for (std::size_t q = span.first; q < span.end; ++q)
                        label += (q > span.first ? " " : "") + own[q]->mnemonic;
                    gapTo(first.start, w.textOffset);
                    const Sound& s = *spoken[j];
                    letter(s.key, s.pose, last.end - std::max(at, first.start),
                           w.textOffset + s.offset, s.length, s.text, label);
                    at = std::max(at, last.end);
                }
                continue;
            }
            double total = 0;
            for (const auto& [a, b] : pieces) total += b - a;
            const double each = spoken.empty() ? total : total / spoken.size();
            std::size_t next = 0;
            for (const auto& [a, b] : pieces) {
                gapTo(std::max(a, at), w.textOffset);
                double t = std::max(a, at);
                while (t < b - 1e-9) {
                    const double end = std::min(b, t + each);
                    if (spoken.empty()) {
                        letter("rest", library.poseIndex("rest"), end - t, w.textOffset,
                               w.textLength, w.text);
                    } else {
                        const Sound& s = *spoken[std::min(next, spoken.size() - 1)];
                        letter(s.key, s.pose, end - t, w.textOffset + s.offset, s.length, s.text);
                        if (end >= t + each - 1e-9) ++next;
                    }
                    t = end;
                }
                at = b;
            }
        }
    }
    gapTo(led_.duration, transcript_.size());
    (void)options;
    return out;
}

std::string AlignedRecordingSource::libraryFingerprint(const PoseLibrary& library) const {
    std::ostringstream f;
    for (const Pose& p : library.poses) f << p.key << '\n';
    if (library.espeak)
        for (const auto& [m, k] : library.espeak->phonemes) f << m << '=' << k << '\n';
    for (const auto& [a, k] : library.aliases) f << a << '>' << k << '\n';
    f << library.defaultDuration;
    return f.str();
}

}  // namespace articula
