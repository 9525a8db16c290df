#include "articula/speech/pipeline.hpp"

#include <algorithm>
#include <cmath>

#include "articula/io/utf8.hpp"

namespace articula {

namespace {

// Each report's line:column in the input (one index for all of them).
void placeReports(std::string_view input, std::vector<TextReport>& reports) {
    if (reports.empty()) return;
    const LineIndex lines(input);
    for (TextReport& r : reports) {
        const LineColumn at = lines.at(r.offset);
        r.line = at.line;
        r.column = at.column;
    }
}

}  // namespace

AudioClip timelineAudio(const Timeline& timeline, const AudioClip& sourceAudio) {
    AudioClip out;
    out.sampleRate = sourceAudio.sampleRate;
    if (sourceAudio.sampleRate <= 0) return out;
    const auto samplesAt = [&](double t) {
        return static_cast<std::size_t>(std::llround(t * sourceAudio.sampleRate));
    };
    const bool padded = timeline.options().restPadding > 0 && timeline.sounds().size() > 1;
    const std::size_t lead = padded ? samplesAt(timeline.sounds().front().end) : 0;
    const std::size_t total = std::max(samplesAt(timeline.duration()), lead);
    out.samples.assign(total, 0.0f);
    const std::size_t copied = std::min(sourceAudio.samples.size(), total - lead);
    std::copy_n(sourceAudio.samples.begin(), copied, out.samples.begin() + lead);
    return out;
}

Speech speak(std::string_view input, const PoseLibrary& library, const SpeechOptions& options) {
    return speak(input, library, options, soundSource(options.source));
}

Speech speak(std::string_view input, const PoseLibrary& library, const SpeechOptions& options,
             const SoundSource& source) {
    SoundSequence sequence = source.sounds(input, library, options);
    placeReports(input, sequence.reports);
    Speech speech{Timeline(library, std::move(sequence.sounds), options.timelineOptions()),
                  std::move(sequence.reports), std::nullopt};
    if (sequence.audio) speech.audio = timelineAudio(speech.timeline, *sequence.audio);
    return speech;
}

SpeechCache::Rebuilt SpeechCache::update(std::string_view input, const PoseLibrary& library,
                                         const SpeechOptions& options) {
    const SoundSource& source = soundSource(options.source);
    std::string soundKey = source.libraryFingerprint(library);
    std::string timelineKey = timelineFingerprint(library);
    // Every option but the timeline's counts as the source's: a new option is then
    // conservatively one that re-runs the source.
    SpeechOptions textSide = options;
    textSide.blend = options_.blend;
    textSide.restPadding = options_.restPadding;
    textSide.dominanceShape = options_.dominanceShape;
    const bool sameText =
        speech_ && input == input_ && textSide == options_ && soundKey == soundKey_;
    const bool sameTimeline = sameText && options == options_ && timelineKey == timelineKey_;
    if (sameTimeline) return Rebuilt::Nothing;
    try {
        std::vector<TextReport> reports;
        if (!sameText) {
            speech_.reset();
            ++soundRuns_;
            SoundSequence sequence = source.sounds(input, library, options);
            sounds_ = std::move(sequence.sounds);
            reports = std::move(sequence.reports);
            placeReports(input, reports);
            sourceAudio_ = std::move(sequence.audio);
        } else {
            reports = std::move(speech_->reports);
        }
        speech_.emplace(Speech{Timeline(library, sounds_, options.timelineOptions()),
                               std::move(reports), std::nullopt});
        if (sourceAudio_) speech_->audio = timelineAudio(speech_->timeline, *sourceAudio_);
    } catch (...) {
        clear();
        throw;
    }
    input_.assign(input);
    options_ = options;
    soundKey_ = std::move(soundKey);
    timelineKey_ = std::move(timelineKey);
    return sameText ? Rebuilt::Timeline : Rebuilt::Sounds;
}

void SpeechCache::clear() {
    speech_.reset();
    sounds_.clear();
    sourceAudio_.reset();
    input_.clear();
    soundKey_.clear();
    timelineKey_.clear();
}

}  // namespace articula
