#include "articula/align/pocketsphinx_recognition.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "articula/audio/audio_file.hpp"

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

#else

std::string recognizeEnglish(const AudioClip&) {
    throw std::runtime_error("this build has no PocketSphinx");
}

#endif

}  // namespace articula
