#include "articula/render/phrase_frames.hpp"

#include <memory>

#include "articula/speech/frame_sampler.hpp"

namespace articula::render {

VideoSampler phraseFrames(const Timeline& timeline, const PoseField& field, double fps) {
    SamplerOptions netOnly;
    netOnly.amplitudes = netOnly.landmarks = false;
    netOnly.net = true;
    // Shared: a std::function must be copyable, the sampler's buffers are reused each frame.
    auto sampler = std::make_shared<FrameSampler>(timeline, field, netOnly);
    return [sampler, fps](std::size_t k, VideoFrameContent& out) {
        sampler->sample(frameTime(k, fps));
        out.net.assign(sampler->net().begin(), sampler->net().end());
        const Sound& sound = sampler->timedSound().sound;
        out.captionOffset = sound.offset;
        out.captionLength = sound.length;
    };
}

}  // namespace articula::render
