#if ARTICULA_HAVE_POCKETSPHINX
#include "pocketsphinx_decode.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "articula/audio/audio_file.hpp"

namespace articula {

void decodeUtterance(ps_decoder_t* decoder, const AudioClip& recording) {
    const AudioClip clip = recording.sampleRate == 16000 ? recording : resampled(recording, 16000);
    std::vector<int16> pcm(clip.samples.size());
    for (std::size_t k = 0; k < pcm.size(); ++k)
        pcm[k] = static_cast<int16>(std::lround(std::clamp(clip.samples[k], -1.0f, 1.0f) * 32767));
    ps_start_utt(decoder);
    ps_process_raw(decoder, pcm.data(), pcm.size(), FALSE, TRUE);
    ps_end_utt(decoder);
}

}  // namespace articula
#endif
