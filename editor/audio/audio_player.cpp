#include "audio/audio_player.hpp"

#include <AL/al.h>
#include <AL/alc.h>
#include <AL/alext.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace articula::editor {
namespace {

constexpr int kBuffers = 8;             // queued ahead: 8 x 0.1 s
constexpr double kBufferSeconds = 0.1;  // a frame may take this long 8 times over

ALCdevice* device(void* p) {
    return static_cast<ALCdevice*>(p);
}
ALCcontext* context(void* p) {
    return static_cast<ALCcontext*>(p);
}

// libasound and OpenAL Soft print their probing failures on stderr (a machine without sound
// prints a dozen "ALSA lib ... cannot find card" lines); the editor says it once, itself.
ALCdevice* openDefaultDeviceQuietly() {
    std::fflush(stderr);
    const int saved = dup(STDERR_FILENO);
    const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved >= 0 && null >= 0) dup2(null, STDERR_FILENO);
    ALCdevice* d = alcOpenDevice(nullptr);
    std::fflush(stderr);
    if (saved >= 0) {
        dup2(saved, STDERR_FILENO);
        close(saved);
    }
    if (null >= 0) close(null);
    return d;
}

LPALGETSOURCEDVSOFT getSourcedv = nullptr;

}  // namespace

AudioPlayer::AudioPlayer() {
    ALCdevice* d = openDefaultDeviceQuietly();
    if (!d) {
        description_ = "no audio device: playback is silent, on the frame clock";
        return;
    }
    ALCcontext* c = alcCreateContext(d, nullptr);
    if (!c || !alcMakeContextCurrent(c)) {
        if (c) alcDestroyContext(c);
        alcCloseDevice(d);
        description_ = "the audio device has no OpenAL context: playback is silent";
        return;
    }
    device_ = d;
    context_ = c;
    alGenSources(1, &source_);
    buffers_.resize(kBuffers);
    alGenBuffers(kBuffers, buffers_.data());
    freeBuffers_ = buffers_;
    if (alGetError() != AL_NO_ERROR) {
        description_ = "OpenAL could not make a source: playback is silent";
        alcMakeContextCurrent(nullptr);
        alcDestroyContext(c);
        alcCloseDevice(d);
        device_ = context_ = nullptr;
        return;
    }
    alSourcei(source_, AL_SOURCE_RELATIVE, AL_TRUE);  // no 3-D placement: plain mono out
    if (alIsExtensionPresent("AL_SOFT_source_latency")) {
        getSourcedv = reinterpret_cast<LPALGETSOURCEDVSOFT>(alGetProcAddress("alGetSourcedvSOFT"));
        latencyExtension_ = getSourcedv != nullptr;
    }
    const char* name = alcGetString(d, ALC_DEVICE_SPECIFIER);
    description_ = std::string("OpenAL Soft: ") + (name ? name : "default device");
}

AudioPlayer::~AudioPlayer() {
    if (!context_) return;
    stop();
    alDeleteSources(1, &source_);
    alDeleteBuffers(ALsizei(buffers_.size()), buffers_.data());
    alcMakeContextCurrent(nullptr);
    alcDestroyContext(context(context_));
    alcCloseDevice(device(device_));
}

void AudioPlayer::play(std::shared_ptr<const AudioClip> clip, double seconds, double speed,
                       std::optional<double> length) {
    stop();
    if (!context_ || !clip || clip->samples.empty() || clip->sampleRate <= 0) return;
    clip_ = std::move(clip);
    const std::size_t start = clip_->sampleAt(std::max(0.0, seconds));
    stopAt_ = clip_->samples.size();
    if (length)
        stopAt_ = std::min(stopAt_,
                           start + std::size_t(std::max(0.0, *length) * double(clip_->sampleRate)));
    headSample_ = queuedEnd_ = start;
    queueMore();
    if (queuedSizes_.empty()) {
        clip_.reset();
        return;
    }
    setSpeed(speed);
    alSourcePlay(source_);
}

void AudioPlayer::stop() {
    if (!context_) return;
    alSourceStop(source_);
    alSourcei(source_, AL_BUFFER, 0);  // unqueues every buffer
    freeBuffers_ = buffers_;
    queuedSizes_.clear();
    clip_.reset();
}

void AudioPlayer::setSpeed(double speed) {
    const double pitch = std::clamp(speed, 0.01, 10.0);
    if (pitch == speed_ && clip_) return;
    speed_ = pitch;
    if (context_) alSourcef(source_, AL_PITCH, float(speed_));
}

void AudioPlayer::queueMore() {
    const std::size_t chunk =
        std::max<std::size_t>(1, std::size_t(kBufferSeconds * clip_->sampleRate));
    while (!freeBuffers_.empty() && queuedEnd_ < stopAt_) {
        const std::size_t n = std::min(chunk, stopAt_ - queuedEnd_);
        scratch_.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            const float v = std::clamp(clip_->samples[queuedEnd_ + k], -1.0f, 1.0f);
            scratch_[k] = std::int16_t(std::lround(v * 32767.0f));
        }
        const ALuint b = freeBuffers_.back();
        freeBuffers_.pop_back();
        alBufferData(b, AL_FORMAT_MONO16, scratch_.data(), ALsizei(n * sizeof(std::int16_t)),
                     clip_->sampleRate);
        alSourceQueueBuffers(source_, 1, &b);
        queuedSizes_.push_back(n);
        queuedEnd_ += n;
    }
}

void AudioPlayer::update() {
    if (!clip_) return;
    ALint processed = 0;
    alGetSourcei(source_, AL_BUFFERS_PROCESSED, &processed);
    for (; processed > 0 && !queuedSizes_.empty(); --processed) {
        ALuint b = 0;
        alSourceUnqueueBuffers(source_, 1, &b);
        headSample_ += queuedSizes_.front();
        queuedSizes_.erase(queuedSizes_.begin());
        freeBuffers_.push_back(b);
    }
    queueMore();
    ALint state = 0;
    alGetSourcei(source_, AL_SOURCE_STATE, &state);
    if (state == AL_PLAYING) return;
    if (queuedSizes_.empty())
        stop();  // played to the end
    else
        alSourcePlay(source_);  // ran dry: on from where it stopped
}

std::optional<double> AudioPlayer::heard() const {
    if (!clip_) return std::nullopt;
    const double rate = double(clip_->sampleRate);
    double offset = 0.0;  // seconds into the queue's first buffer
    if (latencyExtension_) {
        ALdouble values[2] = {0.0, 0.0};  // offset, output latency (seconds)
        getSourcedv(source_, AL_SEC_OFFSET_LATENCY_SOFT, values);
        offset = values[0] - values[1] * speed_;
    } else {
        ALint samples = 0;
        alGetSourcei(source_, AL_SAMPLE_OFFSET, &samples);
        offset = double(samples) / rate;
    }
    return std::max(0.0, double(headSample_) / rate + offset);
}

}  // namespace articula::editor
