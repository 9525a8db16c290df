#include "articula/speech/espeak_phonemes.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "articula/io/utf8.hpp"
#include "articula/voice/espeak_synth.hpp"
#include "fingerprint.hpp"

namespace articula {
namespace {

constexpr std::string_view kModifiers = ";:#-_^!=~";

bool isPause(std::string_view mnemonic) {
    return !mnemonic.empty() && mnemonic.front() == '_';
}

// eSpeak sends the palatalisation of some consonants as an event of its own (";" after
// "r"): a modifier of the phoneme before it, not a sound.
bool isModifierOnly(std::string_view mnemonic) {
    return !mnemonic.empty() && !isPause(mnemonic) &&
           mnemonic.find_first_not_of(kModifiers) == std::string_view::npos;
}

// eSpeak marks a foreign word's switch of voice ("(en)" before "Windows" in Russian text,
// "(ru)" after it) as a phoneme event of its own: no sound, so no shape.
bool isLanguageSwitch(std::string_view mnemonic) {
    return mnemonic.size() >= 3 && mnemonic.front() == '(' && mnemonic.back() == ')';
}

std::string_view withoutModifiers(std::string_view mnemonic) {
    while (mnemonic.size() > 1 && kModifiers.find(mnemonic.back()) != std::string_view::npos)
        mnemonic.remove_suffix(1);
    return mnemonic;
}

// Lenient input: each ill-formed sequence becomes spaces of its length (eSpeak then reads a
// word break there, and every other byte keeps its offset), each reported.
std::string speakableText(std::string_view input, bool lenient, std::vector<TextReport>& reports) {
    if (!lenient) {
        decodeUtf8(input);  // throws Utf8Error with the byte
        return std::string(input);
    }
    const DecodedText decoded = decodeUtf8(input, Utf8Mode::Lenient);
    std::string text(input);
    for (const Utf8Replacement& r : decoded.replacements) {
        text.replace(r.offset, r.length, r.length, ' ');
        TextReport report;
        report.kind = TextReport::Kind::InvalidUtf8;
        report.offset = r.offset;
        report.length = r.length;
        appendUtf8(report.text, kReplacementCharacter);
        report.message = "byte " + std::to_string(r.offset) + ": invalid UTF-8: " + r.reason +
                         "; spoken as a word break";
        reports.push_back(std::move(report));
    }
    return text;
}

}  // namespace

std::string mappedPoseKey(const EspeakSettings& espeak, std::string_view mnemonic) {
    for (std::string_view m = mnemonic;;) {
        if (const auto it = espeak.phonemes.find(std::string(m)); it != espeak.phonemes.end())
            return it->second;
        if (m.size() <= 1 || kModifiers.find(m.back()) == std::string_view::npos) return "";
        m.remove_suffix(1);
    }
}

bool isBilabial(std::string_view mnemonic) {
    const std::string_view base = withoutModifiers(mnemonic);
    return base == "p" || base == "b" || base == "m";
}

SoundSequence EspeakPhonemes::sounds(std::string_view input, const PoseLibrary& library,
                                     const SpeechOptions& options) const {
    if (!library.espeak)
        throw std::invalid_argument(
            "the library has no \"espeak\" settings (a voice and a phoneme map), so it cannot "
            "speak eSpeak NG's phonemes: use the letters source or add them (poses/FORMAT.md)");
    if (options.wordPause || options.commaPause || options.sentencePause)
        throw std::invalid_argument(
            "pause lengths cannot be set for eSpeak NG's phonemes: eSpeak times its own pauses");
    const EspeakSettings& espeak = *library.espeak;

    SoundSequence out;
    const std::string text = speakableText(input, options.lenient, out.reports);
    SynthesisOptions synthesis;
    synthesis.voice = espeak.voice;
    synthesis.rate = options.rate;
    Synthesis speech = synthesize(text, synthesis);

    const int restPose = library.poseIndex(kRestPoseKey);
    const int fallback =
        library.unknown == UnknownPolicy::Fallback ? library.poseIndex(library.fallbackPose) : -1;
    if (library.unknown == UnknownPolicy::Fallback && fallback < 0)
        throw std::invalid_argument("the fallback pose '" + library.fallbackPose +
                                    "' is not a pose of the library");

    const auto addPause = [&](double duration, std::size_t offset) {
        if (!out.sounds.empty() && out.sounds.back().kind == Sound::Kind::Pause) {
            out.sounds.back().duration += duration;
            return;
        }
        Sound s;
        s.key = kRestPoseKey;
        s.offset = offset;
        s.kind = Sound::Kind::Pause;
        s.duration = duration;
        s.pose = restPose;
        out.sounds.push_back(std::move(s));
    };

    if (!speech.phonemes.empty() && speech.phonemes.front().start > 0)
        addPause(speech.phonemes.front().start, 0);  // eSpeak's lead-in
    else if (speech.phonemes.empty() && speech.audio.duration() > 0)
        addPause(speech.audio.duration(), 0);
    for (const PhonemeEvent& p : speech.phonemes) {
        const double duration = p.end - p.start;
        if (isPause(p.mnemonic)) {
            if (duration > 0) addPause(duration, p.textOffset);
            continue;
        }
        if (isLanguageSwitch(p.mnemonic) && !espeak.phonemes.count(p.mnemonic)) {
            if (out.sounds.empty()) {
                if (duration > 0) addPause(duration, p.textOffset);
            } else
                out.sounds.back().duration += std::max(duration, 0.0);
            continue;
        }
        if (isModifierOnly(p.mnemonic) && !espeak.phonemes.count(p.mnemonic) &&
            !out.sounds.empty()) {
            out.sounds.back().duration += std::max(duration, 0.0);
            continue;
        }
        const WordEvent* word =
            p.word >= 0 ? &speech.words[static_cast<std::size_t>(p.word)] : nullptr;
        const std::size_t offset = word ? word->textOffset : p.textOffset;
        const std::size_t length = word ? word->textLength : 0;
        const std::string key = mappedPoseKey(espeak, p.mnemonic);
        int pose = key.empty() ? -1 : library.poseIndex(key);
        if (pose < 0) {
            TextReport r;
            r.kind = TextReport::Kind::UnmappedPhoneme;
            r.offset = offset;
            r.length = length;
            r.text = p.mnemonic;
            r.spokenAsFallback = fallback >= 0;
            r.message =
                "byte " + std::to_string(offset) + ": no pose for eSpeak phoneme '" + p.mnemonic +
                "'" + (key.empty() ? "" : " (the map names '" + key + "', no pose)") +
                (word ? " in '" + text.substr(offset, length) + "'" : "") +
                (fallback >= 0 ? "; spoken as the fallback pose '" + library.fallbackPose + "'"
                               : "; skipped (the shape before it is held)");
            out.reports.push_back(std::move(r));
            if (fallback < 0) {
                if (duration <= 0) continue;
                if (out.sounds.empty())
                    addPause(duration, offset);
                else
                    out.sounds.back().duration += duration;
                continue;
            }
            pose = fallback;
        }
        if (duration <= 0) continue;
        Sound s;
        s.key = library.poses[static_cast<std::size_t>(pose)].key;
        s.text = text.substr(offset, length);
        s.offset = offset;
        s.length = length;
        s.kind = Sound::Kind::Letter;
        s.duration = duration;
        s.pose = pose;
        s.phoneme = p.mnemonic;
        s.closure = isBilabial(p.mnemonic);
        out.sounds.push_back(std::move(s));
    }
    out.audio = std::move(speech.audio);
    return out;
}

std::string EspeakPhonemes::libraryFingerprint(const PoseLibrary& library) const {
    Fingerprint f;
    f.number(library.espeak ? 1 : 0);
    if (library.espeak) {
        f.text(library.espeak->voice).number(static_cast<double>(library.espeak->phonemes.size()));
        for (const auto& [mnemonic, key] : library.espeak->phonemes) f.text(mnemonic).text(key);
    }
    f.number(library.unknown == UnknownPolicy::Fallback ? 1 : 0)
        .text(library.fallbackPose)
        .number(static_cast<double>(library.poses.size()));
    for (const Pose& pose : library.poses) f.text(pose.key);
    return f.take();
}

}  // namespace articula
