#pragma once
// Text to motion, the one recipe every caller uses (`articula say`, `articula render`, the
// editor's face and its exports, the tests and the benchmarks):
//
//   input --SoundSource (options.source)--> sounds + reports --Timeline--> timeline
//   timeline at t --FrameSampler (frame_sampler.hpp)--> state, amplitudes, landmarks, net
//   frames --writeTrack (track_export.hpp)--> a JSON or CSV parameter track
//
// speak() runs the first line once; SpeechCache runs it again only for what changed (the
// editor calls it every frame while a slider is dragged).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "articula/audio/audio_clip.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/speech/sound_source.hpp"
#include "articula/speech/speech_options.hpp"
#include "articula/speech/text_to_sounds.hpp"
#include "articula/speech/timeline.hpp"

namespace articula {

struct Speech {
    Timeline timeline;
    // What the source could not speak as written, in input order, each with its byte offset
    // into the input and its line:column there (TextReport::line, column; placedMessage).
    std::vector<TextReport> reports;
    // The speech heard, on the timeline's clock, for a source that speaks (espeak; none for
    // the letter rules): silence over the opening padding, the source's audio from the first
    // sound's start, silence to the end, so it lasts duration() (to a sample) and a sound's
    // interval is when it is heard. Write it with writeWav (audio/wav_writer.hpp), mux it
    // into a video.
    std::optional<AudioClip> audio;
};

// A source's audio (t = 0 at the first sound) placed on `timeline`'s clock (see above).
AudioClip timelineAudio(const Timeline& timeline, const AudioClip& sourceAudio);

// Sounds from options.source, laid out by a Timeline with options.timelineOptions(). Throws
// what the source throws (Utf8Error with the byte offset for ill-formed UTF-8 unless
// options.lenient; std::invalid_argument for bad options or a bad library) and what the
// Timeline throws.
Speech speak(std::string_view input, const PoseLibrary& library, const SpeechOptions& options = {});

// The same with a source the caller holds instead of options.source: one with state that
// speech cannot construct from a kind, e.g. an aligned recording (align/aligned_source.hpp).
Speech speak(std::string_view input, const PoseLibrary& library, const SpeechOptions& options,
             const SoundSource& source);

// speak(), remembered. update() compares what each stage reads with the last call:
//   - the input, the options (text side) or the library's part the source reads changed:
//     the source runs again and the timeline is laid out again (Rebuilt::Sounds);
//   - only what the timeline reads changed (the blend, the padding, the poses' min_hold,
//     dominance, keeps_previous): the remembered sounds are laid out again (Rebuilt::Timeline);
//   - else nothing is done (Rebuilt::Nothing). Muscles, their amplitudes in the poses and
//     the head are read by neither stage: the caller re-samples frames (a new PoseField)
//     but keeps the speech.
// When a stage throws, the cache is emptied and the exception passes on.
class SpeechCache {
  public:
    enum class Rebuilt { Nothing, Timeline, Sounds };

    Rebuilt update(std::string_view input, const PoseLibrary& library,
                   const SpeechOptions& options);
    void clear();

    // Null before the first successful update (and after a failed one).
    const Speech* speech() const { return speech_ ? &*speech_ : nullptr; }
    // How many times a sound source ran (an observable for tests).
    std::size_t soundRuns() const { return soundRuns_; }

  private:
    std::optional<Speech> speech_;
    std::vector<Sound> sounds_;  // the source's output, kept for re-laying the timeline
    std::optional<AudioClip> sourceAudio_;
    std::string input_;
    SpeechOptions options_;
    std::string soundKey_, timelineKey_;
    std::size_t soundRuns_ = 0;
};

// The parts of `library` the Timeline reads (pose count and keys' rest index, and per pose
// min_hold, dominance, keeps_previous), equal exactly when timelines cannot differ.
std::string timelineFingerprint(const PoseLibrary& library);

}  // namespace articula
