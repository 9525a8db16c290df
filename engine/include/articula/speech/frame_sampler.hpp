#pragma once
// The face at a moment of a timeline, computed only as far as asked: per time, the active
// sound, the blended pose state (timeline.hpp), the muscle amplitudes, the mouth landmarks
// (mouth_metrics.hpp) and the deformed control net. writeTrack (track_export.hpp), `articula
// render` and the benchmarks sample frames through it; buffers are reused, so a frame costs no
// allocation once the first one has sized them.
//
// The landmarks come from the probes by default (PoseMouthMeter: the ~48 control points
// under the six mouth probes); LandmarkPath::FullNet measures them on the whole deformed net
// (MouthMeter), the way every frame was computed before, kept for comparison (bench/) and
// as the reference of the tests. The net itself is computed only when options.net is set.
#include <cstddef>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

#include "articula/head/mouth_metrics.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/speech/timeline.hpp"

namespace articula {

enum class LandmarkPath { Probes, FullNet };

struct SamplerOptions {
    bool amplitudes = true;  // the muscle amplitudes of the state
    bool landmarks = true;   // the mouth measurements
    LandmarkPath landmarkPath = LandmarkPath::Probes;
    bool net = false;  // the deformed control net, nu*nv points, i + nu*j
};

class FrameSampler {
  public:
    // Keeps references to `timeline` and `field`: both must outlive the sampler. Throws
    // std::invalid_argument when landmarks are asked for and the head lacks a mouth landmark.
    FrameSampler(const Timeline& timeline, const PoseField& field,
                 const SamplerOptions& options = {});

    // Computes the frame at t (clamped to the timeline, as Timeline::stateAt does).
    void sample(double t);

    double time() const { return t_; }
    std::size_t sound() const { return sound_; }  // index into timeline().sounds()
    const TimedSound& timedSound() const { return timeline_.sounds()[sound_]; }
    std::span<const PoseWeight> state() const { return state_; }
    // Empty unless options.amplitudes; one per library muscle.
    std::span<const MuscleActivation> amplitudes() const { return amplitudes_; }
    // Zeros unless options.landmarks.
    const MouthMetrics& mouth() const { return mouth_; }
    // Empty unless options.net.
    std::span<const glm::dvec3> net() const { return net_; }

    const Timeline& timeline() const { return timeline_; }
    const PoseField& field() const { return field_; }
    const SamplerOptions& options() const { return options_; }

  private:
    const Timeline& timeline_;
    const PoseField& field_;
    SamplerOptions options_;
    std::optional<PoseMouthMeter> probes_;  // LandmarkPath::Probes
    std::optional<MouthMeter> meter_;       // LandmarkPath::FullNet
    double t_ = 0.0;
    std::size_t sound_ = 0;
    std::vector<PoseWeight> state_;
    std::vector<MuscleActivation> amplitudes_;
    MouthMetrics mouth_;
    std::vector<glm::dvec3> net_;
    std::vector<glm::dvec3> scratchNet_;  // FullNet landmarks without options.net
};

}  // namespace articula
