#pragma once
// Writing cue tracks (cue_track.hpp) in the formats of other lip-sync tools, byte for byte as
// their own writers do (docs/CUES.md has each format with its source):
//   dat           Moho / OpenToonz switch data ("MohoSwitch1", then "FRAME NAME" lines,
//                 frames from 1: a cue starting at t is keyed at frame 1 + floor(fps t),
//                 and the end gets the idle shape), as Rhubarb's -f dat writes it;
//   rhubarb-tsv   "START\tSHAPE" lines, 2 decimals, and a last line at the end with the idle
//                 shape (Rhubarb's -f tsv);
//   rhubarb-json  {"metadata": {soundFile, duration}, "mouthCues": [{start, end, value}]};
//   rhubarb-xml   <rhubarbResult><metadata/><mouthCues><mouthCue start end>SHAPE</...>.
// Rhubarb's times are centiseconds: every boundary is rounded to 0.01 s, and cues that
// become empty are dropped (their neighbours merged when they then show the same shape).
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "articula/speech/cue_track.hpp"

namespace articula {

enum class CueFormat { MohoDat, RhubarbTsv, RhubarbJson, RhubarbXml };

// "dat", "rhubarb-tsv", "rhubarb-json", "rhubarb-xml".
std::string_view cueFormatName(CueFormat format);
std::optional<CueFormat> parseCueFormat(std::string_view name);

struct CueWriteOptions {
    double fps = 24.0;  // dat only: frame k (from 1) starts at time (k - 1) / fps
    // dat only, Rhubarb set only: Preston Blair names (MBP etc E AI O U FV L rest) instead of
    // the letters, as Rhubarb's --datUsePrestonBlair (OpenToonz knows only these).
    bool prestonBlairNames = false;
};

// The Preston Blair name of a Rhubarb shape ("A" -> "MBP"), as Rhubarb maps them.
std::string_view prestonBlairName(std::string_view rhubarbShape);

// Writes `track` (its set must be set: cue files carry shapes, not our keys) and returns
// how many cues the file holds (JSON/XML mouthCues, TSV lines and dat keys before the last
// line that closes the mouth at the end). Throws std::invalid_argument for a track without
// a set or fps not > 0, std::runtime_error when the stream fails.
std::size_t writeCues(const CueTrack& track, CueFormat format, std::ostream& out,
                      const CueWriteOptions& options = {});

}  // namespace articula
