#include "articula/align/pocketsphinx_recognition.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "articula/align/pocketsphinx_alignment.hpp"
#include "articula/audio/audio_file.hpp"
#include "articula/audio/spectral_features.hpp"
#include "articula/audio/voice_activity.hpp"

#if ARTICULA_HAVE_POCKETSPHINX
#include <pocketsphinx.h>

#include "pocketsphinx_decode.hpp"
#endif

namespace articula {

#if ARTICULA_HAVE_POCKETSPHINX

std::string recognizeEnglish(const AudioClip& recording) {
    if (recording.samples.empty()) return "";
    const std::string model = std::string(ARTICULA_POCKETSPHINX_MODELDIR) + "/en-us";
    const std::string hmm = model + "/en-us", lm = model + "/en-us.lm.bin",
                      dict = model + "/cmudict-en-us.dict";
    static std::mutex decoderMutex;  // sphinxbase's logging and globals are not thread-safe
    std::lock_guard lock(decoderMutex);
    cmd_ln_t* config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-lm", lm.c_str(),
                                   "-dict", dict.c_str(), "-logfn", "/dev/null", nullptr);
    ps_decoder_t* decoder = config ? ps_init(config) : nullptr;
    if (!decoder) {
        if (config) cmd_ln_free_r(config);
        throw std::runtime_error("PocketSphinx cannot load its model " + model);
    }
    const std::unique_ptr<ps_decoder_t, int (*)(ps_decoder_t*)> owned(decoder, ps_free);
    cmd_ln_free_r(config);
    decodeUtterance(decoder, recording);
    // Words in order without fillers (<s>, </s>, <sil>, [NOISE]) or alternates' "(2)".
    std::string words;
    for (ps_seg_t* seg = ps_seg_iter(decoder); seg; seg = ps_seg_next(seg)) {
        std::string w = ps_seg_word(seg) ? ps_seg_word(seg) : "";
        if (w.empty() || w[0] == '<' || w[0] == '[') continue;
        if (const auto paren = w.find('('); paren != std::string::npos) w.resize(paren);
        words += (words.empty() ? "" : " ") + w;
    }
    return words;
}

Alignment recognizePhones(const AudioClip& recording, double minPauseSeconds) {
    Alignment a;
    a.duration = recording.duration();
    a.aligner = "pocketsphinx phone loop";
    if (recording.samples.empty()) return a;
    const std::string model = std::string(ARTICULA_POCKETSPHINX_MODELDIR) + "/en-us";
    const std::string hmm = model + "/en-us", lm = model + "/en-us-phone.lm.bin";
    static std::mutex decoderMutex;
    std::lock_guard lock(decoderMutex);
    cmd_ln_t* config =
        cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-allphone", lm.c_str(), "-lw",
                    "2.0", "-beam", "1e-10", "-pbeam", "1e-10", "-logfn", "/dev/null", nullptr);
    ps_decoder_t* decoder = config ? ps_init(config) : nullptr;
    if (!decoder) {
        if (config) cmd_ln_free_r(config);
        throw std::runtime_error("PocketSphinx cannot load its model " + model);
    }
    const std::unique_ptr<ps_decoder_t, int (*)(ps_decoder_t*)> owned(decoder, ps_free);
    cmd_ln_free_r(config);
    {
        // Live cepstral mean normalisation (full_utt false), as pocketsphinx_continuous does:
        // the batch mean over a whole clip with its silences made the loop hear silence in
        // speech (14 phones of 34 on an eSpeak Russian line, 30 with it).
        const AudioClip clip = resampled(recording, 16000);
        std::vector<int16> pcm(clip.samples.size());
        for (std::size_t k = 0; k < pcm.size(); ++k)
            pcm[k] =
                static_cast<int16>(std::lround(std::clamp(clip.samples[k], -1.0f, 1.0f) * 32767));
        ps_start_utt(decoder);
        ps_process_raw(decoder, pcm.data(), pcm.size(), FALSE, FALSE);
        ps_end_utt(decoder);
    }
    std::vector<double> scores;
    for (ps_seg_t* seg = ps_seg_iter(decoder); seg; seg = ps_seg_next(seg)) {
        int sf = 0, ef = 0;
        ps_seg_frames(seg, &sf, &ef);
        int32 ascr = 0, lscr = 0, lback = 0;
        ps_seg_prob(seg, &ascr, &lscr, &lback);
        const std::string phone = ps_seg_word(seg) ? ps_seg_word(seg) : "";
        const double s = sf * 0.01, e = std::min(a.duration, (ef + 1) * 0.01);
        const std::string mnemonic = espeakMnemonicOfArpabet(phone);
        if (mnemonic.empty() || !(e > s)) continue;  // SIL, fillers (+NSN+, ...)
        AlignedPhoneme p;
        p.mnemonic = mnemonic;
        p.start = s;
        p.end = e;
        p.word = -1;
        a.phonemes.push_back(std::move(p));
        scores.push_back(static_cast<double>(ascr) / std::max(1, ef - sf + 1));
    }
    // 5prealpha's allphone search frees an utterance's segment list only when the next one
    // starts, never in ps_free (LeakSanitizer, fuzz_pocketsphinx): an empty utterance frees it.
    ps_start_utt(decoder);
    ps_end_utt(decoder);
    if (!scores.empty()) {
        std::vector<double> sorted = scores;
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                         sorted.end());
        const double median = std::min(-1e-6, sorted[sorted.size() / 2]);
        for (std::size_t k = 0; k < scores.size(); ++k)
            a.phonemes[k].confidence = std::clamp((4.0 - scores[k] / median) / 3.0, 0.0, 1.0);
    }
    // A short SIL between phones (a stop's closure the loop calls silence) is speech: the
    // phone before it holds; then the recording's silences rest: a phone inside one goes,
    // one across its edge is cut at it.
    for (std::size_t k = 1; k < a.phonemes.size(); ++k)
        if (a.phonemes[k].start - a.phonemes[k - 1].end < minPauseSeconds)
            a.phonemes[k - 1].end = a.phonemes[k].start;
    const VoiceActivity activity =
        detectVoiceActivity(spectralFeatures(resampled(recording, 16000)));
    std::vector<AlignedPhoneme> kept;
    for (AlignedPhoneme p : a.phonemes) {
        for (const TimeSpan& sil : activity.silences) {
            if (sil.end - sil.start < minPauseSeconds) continue;
            if (p.start >= sil.start && p.end <= sil.end)
                p.end = p.start;
            else if (p.start < sil.start && p.end > sil.start && p.end <= sil.end)
                p.end = sil.start;
            else if (p.start >= sil.start && p.start < sil.end && p.end > sil.end)
                p.start = sil.end;
        }
        if (p.end - p.start >= 0.02) kept.push_back(std::move(p));
    }
    a.phonemes = std::move(kept);
    for (const TimeSpan& sil : activity.silences)
        if (sil.end - sil.start >= minPauseSeconds) a.pauses.push_back(sil);
    return a;
}

#else

std::string recognizeEnglish(const AudioClip&) {
    throw std::runtime_error("this build has no PocketSphinx");
}

Alignment recognizePhones(const AudioClip&, double) {
    throw std::runtime_error("this build has no PocketSphinx");
}

#endif

}  // namespace articula
