#include "articula/speech/pipeline.hpp"

namespace articula {

Speech speak(std::string_view input, const PoseLibrary& library, const SpeechOptions& options) {
    SoundSequence sequence = soundSource(options.source).sounds(input, library, options);
    return Speech{Timeline(library, std::move(sequence.sounds), options.timelineOptions()),
                  std::move(sequence.reports)};
}

SpeechCache::Rebuilt SpeechCache::update(std::string_view input, const PoseLibrary& library,
                                         const SpeechOptions& options) {
    const SoundSource& source = soundSource(options.source);
    std::string soundKey = source.libraryFingerprint(library);
    std::string timelineKey = timelineFingerprint(library);
    const bool sameText = speech_ && input == input_ && options.source == options_.source &&
                          options.lenient == options_.lenient && options.rate == options_.rate &&
                          options.wordPause == options_.wordPause &&
                          options.commaPause == options_.commaPause &&
                          options.sentencePause == options_.sentencePause && soundKey == soundKey_;
    const bool sameTimeline = sameText && options.blend == options_.blend &&
                              options.restPadding == options_.restPadding &&
                              options.dominanceShape == options_.dominanceShape &&
                              timelineKey == timelineKey_;
    if (sameTimeline) return Rebuilt::Nothing;
    try {
        std::vector<TextReport> reports;
        if (!sameText) {
            speech_.reset();
            ++soundRuns_;
            SoundSequence sequence = source.sounds(input, library, options);
            sounds_ = std::move(sequence.sounds);
            reports = std::move(sequence.reports);
        } else {
            reports = std::move(speech_->reports);
        }
        speech_.emplace(
            Speech{Timeline(library, sounds_, options.timelineOptions()), std::move(reports)});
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
    input_.clear();
    soundKey_.clear();
    timelineKey_.clear();
}

}  // namespace articula
