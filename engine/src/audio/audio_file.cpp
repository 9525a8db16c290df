#include "articula/audio/audio_file.hpp"

#include <samplerate.h>
#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string_view>

#include "articula/io/atomic_file.hpp"
#include "audio_file_riff.hpp"

namespace articula {
namespace {

struct SndfileCloser {
    void operator()(SNDFILE* file) const { sf_close(file); }
};

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw AudioFileError(path + ": " + why);
}

std::string logOf(SNDFILE* file) {
    char log[8192] = {};
    sf_command(file, SFC_GET_LOG_INFO, log, sizeof log);
    return log;
}

// libsndfile's log says "data : 172646 (should be 29956)" when a WAV's data chunk runs past
// the end of the file. A length of 0 or >= 2^31 is a streaming writer's placeholder (ffmpeg
// to a pipe), not a cut-off file.
bool headerPromisesMore(const std::string& log) {
    for (std::size_t at = log.find("data :"); at != std::string::npos;
         at = log.find("data :", at + 1)) {
        const std::size_t eol = log.find('\n', at);
        const std::string line = log.substr(at, eol == std::string::npos ? eol : eol - at);
        const std::size_t should = line.find("(should be");
        if (should == std::string::npos) continue;
        const unsigned long long said = std::strtoull(line.c_str() + 6, nullptr, 10);
        if (said > 0 && said < 0x7fffffffull) return true;
    }
    return log.find("Truncated") != std::string::npos;
}

void appendLe(std::string& out, std::uint32_t value, int bytes) {
    for (int k = 0; k < bytes; ++k) out.push_back(static_cast<char>((value >> (8 * k)) & 0xff));
}

}  // namespace

AudioClip readAudioFile(const std::string& path, int targetRate) {
    {
        std::ifstream in(path, std::ios::binary);
        if (const std::string problem = detail::riffLayoutProblem(in); !problem.empty())
            fail(path, "bad header: " + problem);
    }
    SF_INFO info{};
    std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &info));
    if (!file) fail(path, std::string("unreadable: ") + sf_strerror(nullptr));
    if (info.channels < 1 || info.channels > kMaxAudioChannels)
        fail(path, "bad header: " + std::to_string(info.channels) + " channels (at most " +
                       std::to_string(kMaxAudioChannels) + ")");
    if (info.samplerate < kMinAudioRate || info.samplerate > kMaxAudioRate)
        fail(path, "bad header: sample rate " + std::to_string(info.samplerate) + " Hz (allowed " +
                       std::to_string(kMinAudioRate) + ".." + std::to_string(kMaxAudioRate) + ")");
    if (info.frames <= 0) fail(path, "empty: the file has no samples");
    const double seconds = static_cast<double>(info.frames) / info.samplerate;
    if (seconds > kMaxAudioSeconds)
        fail(path, "huge: " + std::to_string(static_cast<long long>(seconds)) +
                       " s of sound, more than the limit of " +
                       std::to_string(static_cast<int>(kMaxAudioSeconds)) + " s");
    if (info.frames > kMaxAudioFrames)
        fail(path, "huge: " + std::to_string(info.frames) + " frames, more than the limit of " +
                       std::to_string(kMaxAudioFrames) + " (an hour at 48 kHz)");
    // libsndfile clips a data length that runs past the end of the file and only says so in
    // its log: a cut-off download would otherwise pass as a shorter recording.
    if (headerPromisesMore(logOf(file.get())))
        fail(path, "truncated: the data ends before the length its header gives");

    AudioClip clip;
    clip.sampleRate = info.samplerate;
    // The samples grow as they are decoded: a header's frame count is a claim (a 300-byte
    // FLAC may announce an hour), so memory follows what the file really holds.
    const std::size_t frames = static_cast<std::size_t>(info.frames);
    const std::size_t channels = static_cast<std::size_t>(info.channels);
    clip.samples.reserve(std::min<std::size_t>(frames, std::size_t{1} << 16));
    std::vector<float> block(4096 * channels);
    std::size_t done = 0;
    while (done < frames) {
        const sf_count_t want = static_cast<sf_count_t>(std::min<std::size_t>(4096, frames - done));
        const sf_count_t got = sf_readf_float(file.get(), block.data(), want);
        if (got <= 0) break;
        for (sf_count_t f = 0; f < got; ++f) {
            float sum = 0.0f;
            for (std::size_t c = 0; c < channels; ++c) sum += block[f * channels + c];
            const float mono = sum / static_cast<float>(channels);
            if (!std::isfinite(mono))
                fail(path, "bad sample at " + std::to_string(done + f) + ": not a finite number");
            clip.samples.push_back(mono);
        }
        done += static_cast<std::size_t>(got);
    }
    if (done < frames)
        fail(path, "truncated: read " + std::to_string(done) + " of the " + std::to_string(frames) +
                       " frames the header gives" +
                       (sf_error(file.get()) ? std::string(" (") + sf_strerror(file.get()) + ")"
                                             : std::string()));
    if (targetRate > 0 && targetRate != clip.sampleRate) {
        try {
            return resampled(clip, targetRate);
        } catch (const std::exception& e) {
            fail(path, e.what());
        }
    }
    return clip;
}

AudioClip resampled(const AudioClip& clip, int rate) {
    if (rate < kMinAudioRate || rate > kMaxAudioRate)
        throw std::invalid_argument("resampling to " + std::to_string(rate) +
                                    " Hz: the rate must be in " + std::to_string(kMinAudioRate) +
                                    ".." + std::to_string(kMaxAudioRate));
    if (clip.sampleRate == rate || clip.samples.empty()) {
        AudioClip same = clip;
        same.sampleRate = rate;
        return same;
    }
    const double ratio = static_cast<double>(rate) / clip.sampleRate;
    AudioClip out;
    out.sampleRate = rate;
    out.samples.resize(static_cast<std::size_t>(std::ceil(clip.samples.size() * ratio)) + 16);
    SRC_DATA data{};
    data.data_in = clip.samples.data();
    data.input_frames = static_cast<long>(clip.samples.size());
    data.data_out = out.samples.data();
    data.output_frames = static_cast<long>(out.samples.size());
    data.src_ratio = ratio;
    const int error = src_simple(&data, SRC_SINC_MEDIUM_QUALITY, 1);
    if (error != 0)
        throw std::runtime_error(std::string("resampling failed: ") + src_strerror(error));
    out.samples.resize(static_cast<std::size_t>(data.output_frames_gen));
    return out;
}

void writeWavFile(const std::string& path, const AudioClip& clip) {
    if (clip.sampleRate <= 0) throw std::runtime_error("cannot write " + path + ": no sample rate");
    const std::uint64_t dataBytes = clip.samples.size() * 2;
    if (dataBytes > 0xffffffffull - 36)
        throw std::runtime_error("cannot write " + path + ": too long for a WAV file");
    std::string bytes;
    bytes.reserve(44 + dataBytes);
    bytes += "RIFF";
    appendLe(bytes, static_cast<std::uint32_t>(36 + dataBytes), 4);
    bytes += "WAVEfmt ";
    appendLe(bytes, 16, 4);
    appendLe(bytes, 1, 2);  // PCM
    appendLe(bytes, 1, 2);  // mono
    appendLe(bytes, static_cast<std::uint32_t>(clip.sampleRate), 4);
    appendLe(bytes, static_cast<std::uint32_t>(clip.sampleRate) * 2, 4);
    appendLe(bytes, 2, 2);
    appendLe(bytes, 16, 2);
    bytes += "data";
    appendLe(bytes, static_cast<std::uint32_t>(dataBytes), 4);
    for (float s : clip.samples) {
        const float clamped = std::isfinite(s) ? std::clamp(s, -1.0f, 1.0f) : 0.0f;
        const auto value = static_cast<std::int16_t>(std::lround(clamped * 32767.0f));
        appendLe(bytes, static_cast<std::uint16_t>(value), 2);
    }
    writeFileAtomically(path, bytes);
}

}  // namespace articula
