#pragma once
// A lip-sync cue track: which mouth shape shows from when to when (docs/CUES.md). The
// common form of every cue file format (cue_writer.hpp writes it, cue_reader.hpp reads it)
// and of our timelines as other tools see them (cuesFromTimeline).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "articula/head/cue_map.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/speech/timeline.hpp"

namespace articula {

struct MouthCue {
    double start = 0.0;  // seconds
    double end = 0.0;    // seconds, > start
    std::string value;   // a shape of the track's set, or a pose key (set == nullopt)
    // Where the cue's value is in the file it was read from, for messages and highlights:
    // a byte range, or a JSON pointer for JSON files (then offset/length are 0).
    std::size_t offset = 0;
    std::size_t length = 0;
    std::string pointer;
};

struct CueTrack {
    // The mouth set the values are in; nullopt: they are our pose keys (the plain TSV).
    std::optional<MouthSet> set;
    std::vector<MouthCue> cues;  // in time order, not overlapping (gaps allowed)
    double duration = 0.0;       // seconds, >= the last cue's end
    std::string soundFile;       // the recording the cues belong to, when the file says
    // Spans (seconds, in order) where the alignment the cues come from is of low confidence
    // (forced_alignment.hpp): what an animator checks first. Rhubarb JSON writes them as
    // metadata.lowConfidence when there are any; the other formats cannot carry them.
    struct Span {
        double start = 0.0, end = 0.0;
    };
    std::vector<Span> lowConfidence;
};

// The timeline's sounds as cues in `set`: each sound from its start to its end shows the
// shape of the pose it reaches (TimedSound::target, so ь shows the shape before it, and
// pauses and padding the rest pose's), through library.cueMap; neighbours with the same
// shape are one cue. Throws std::invalid_argument when the library has no mapping to `set`
// or a pose the timeline shows has no shape in it ("rest" defaults to the idle shape).
CueTrack cuesFromTimeline(const Timeline& timeline, const PoseLibrary& library, MouthSet set);

}  // namespace articula
