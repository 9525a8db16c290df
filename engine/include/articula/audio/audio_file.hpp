#pragma once
// Recordings in and out. readAudioFile() reads WAV, FLAC, Ogg/Vorbis (anything libsndfile
// reads), any rate and channel count, mixes the channels to mono (their mean) and resamples
// with libsamplerate (SRC_SINC_MEDIUM_QUALITY) when a target rate is asked.
//
// Refused with an AudioFileError whose message starts with the file's path:
//   - a file that cannot be opened or is no sound libsndfile knows ("unreadable"),
//   - a file with no samples ("empty"),
//   - more than kMaxAudioSeconds of sound or kMaxAudioFrames frames, or more than
//     kMaxAudioChannels channels, or a rate outside [kMinAudioRate, kMaxAudioRate] ("huge" /
//     "bad header"): checked from the header, before any sample is read,
//   - a file whose data ends before its header says ("truncated": fewer frames read than
//     announced, or libsndfile's log saying the header's data length is past the file's end),
//   - samples that are not finite (a float WAV with NaN or Inf).
#include <cstddef>
#include <stdexcept>
#include <string>

#include "articula/audio/audio_clip.hpp"

namespace articula {

inline constexpr double kMaxAudioSeconds = 3600.0;  // one hour: a long take, not an audiobook
inline constexpr int kMaxAudioChannels = 64;
inline constexpr int kMinAudioRate = 1000;
inline constexpr int kMaxAudioRate = 768000;
// An hour at 48 kHz: the clip (one float a frame once mixed to mono) stays within 691 MB, and
// reading needs at most twice that. Memory follows the frames decoded, not the header's
// count, so a short file that claims to be long costs only what it holds.
inline constexpr long long kMaxAudioFrames = 3600LL * 48000;

struct AudioFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// targetRate 0: keep the file's rate. Throws AudioFileError as above.
AudioClip readAudioFile(const std::string& path, int targetRate = 0);

// The clip at another rate (libsamplerate); the same clip when the rate is already `rate`.
// Throws std::invalid_argument for a rate outside [kMinAudioRate, kMaxAudioRate].
AudioClip resampled(const AudioClip& clip, int rate);

// A 16-bit PCM mono WAV, written atomically (atomic_file.hpp). Throws std::runtime_error
// naming the path when it cannot be written.
void writeWavFile(const std::string& path, const AudioClip& clip);

}  // namespace articula
