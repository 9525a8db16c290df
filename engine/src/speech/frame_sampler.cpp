#include "articula/speech/frame_sampler.hpp"

namespace articula {

FrameSampler::FrameSampler(const Timeline& timeline, const PoseField& field,
                           const SamplerOptions& options)
    : timeline_(timeline), field_(field), options_(options) {
    if (options_.landmarks) {
        if (options_.landmarkPath == LandmarkPath::Probes)
            probes_.emplace(field_);
        else
            meter_.emplace(field_.library().head);
    }
}

void FrameSampler::sample(double t) {
    t_ = t;
    sound_ = timeline_.soundAt(t);
    timeline_.stateAt(t, state_);
    if (options_.amplitudes) field_.amplitudes(state_, amplitudes_);
    if (options_.net) field_.net(state_, net_);
    if (probes_) {
        mouth_ = probes_->measure(state_);
    } else if (meter_) {
        if (!options_.net) {
            field_.net(state_, scratchNet_);
            mouth_ = meter_->measure(scratchNet_);
        } else {
            mouth_ = meter_->measure(net_);
        }
    }
}

}  // namespace articula
