#pragma once
// The animation rules a cue track (cue_track.hpp) passes before it is written, as Rhubarb
// Lip Sync's do, so what an animator sees at the export's frame rate keeps what matters:
//
//   - no shape shows for less than a frame (1 / fps): a shorter cue is dropped, its time
//     split between its neighbours at its middle;
//   - except a closure (the set's closedShape: Rhubarb A, Oculus PP, i.e. p b m): it lasts at
//     least one frame (and a centisecond, which the writers round to), taken from the cue
//     before it (the lips close ahead of the burst; a neighbour left shorter than a frame
//     goes), or from the one after it when it opens the track; it is never the one dropped;
//   - equal neighbours merge, a gap shows the idle shape;
//   - with snapToFrames (a .dat file, which has frames), every boundary then lands on the
//     nearest frame (frame k starts at k / fps; when fps <= 100, at the first centisecond at
//     or after it, so the writers' rounding and the .dat frame arithmetic, cue_writer.hpp,
//     key every cue at a frame of its own), a cue of no frame goes, a closure of none takes
//     one from its neighbour as above.
//
// The count of cues after the rules is the count a writer writes (writeCues returns it).
#include "articula/speech/cue_track.hpp"

namespace articula {

struct CueRules {
    double fps = 24.0;  // in (0, 1000]: the export's frame rate (24: Moho's, Rhubarb's default)
    bool snapToFrames = false;
};

// `track` (its set must be set) under the rules. Throws std::invalid_argument for a track
// without a set or fps not in (0, 1000].
CueTrack applyCueRules(const CueTrack& track, const CueRules& rules = {});

}  // namespace articula
