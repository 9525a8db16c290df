#pragma once
// Sampling a timeline into a parameter track: per frame the active sound, the muscle
// amplitudes, the mouth measurements and (when the header asks) the deformed control net,
// all from a FrameSampler (frame_sampler.hpp). Shared by `articula say`, the editor's Export,
// the tests and the benchmarks, so a track means the same thing wherever it is written.
#include <string>

#include "articula/head/muscle_field.hpp"
#include "articula/speech/frame_sampler.hpp"
#include "articula/speech/timeline.hpp"
#include "articula/speech/track_writer.hpp"

namespace articula {

// The header for a timeline of `library` at fps: its name (or `fallbackName` when it has
// none), duration, blend and muscle names in library order.
TrackHeader makeTrackHeader(const PoseLibrary& library, const Timeline& timeline, double fps,
                            const std::string& fallbackName, bool withNet = false);

struct TrackOptions {
    // false: the landmarks are written as 0 (and nothing is evaluated for them).
    bool landmarks = true;
    // Probes (the default) or the whole net; the numbers agree to ~1e-12 (frame_sampler.hpp).
    LandmarkPath landmarkPath = LandmarkPath::Probes;
};

// Writes begin, every frame at t = k/fps (timeline.hpp's frameCount), end. The net is
// evaluated only when header.net. Streams: memory does not grow with the number of frames.
// Returns the number of frames.
std::size_t writeTrack(const Timeline& timeline, const PoseField& field, const TrackHeader& header,
                       TrackWriter& writer, const TrackOptions& options = {});

}  // namespace articula
