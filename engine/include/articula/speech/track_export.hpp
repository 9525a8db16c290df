#pragma once
// Sampling a timeline into a parameter track: per frame the active sound, the muscle
// amplitudes, the mouth measurements and (when the header asks) the deformed control net.
// Shared by `articula say`, the editor's Export and the benchmarks, so a track means the
// same thing wherever it is written.
#include <string>

#include "articula/head/mouth_metrics.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/speech/timeline.hpp"
#include "articula/speech/track_writer.hpp"

namespace articula {

// The header for a timeline of `library` at fps: its name (or `fallbackName` when it has
// none), duration, blend and muscle names in library order.
TrackHeader makeTrackHeader(const PoseLibrary& library, const Timeline& timeline, double fps,
                            const std::string& fallbackName, bool withNet = false);

// Writes begin, every frame at t = k/fps (timeline.hpp's frameCount), end. `meter` may be
// null: the landmarks are then 0 and the net is not evaluated unless header.net. Streams:
// memory does not grow with the number of frames. Returns the number of frames.
std::size_t writeTrack(const Timeline& timeline, const PoseField& field, const MouthMeter* meter,
                       const TrackHeader& header, TrackWriter& writer);

}  // namespace articula
