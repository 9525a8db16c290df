#pragma once
// Reading lip-sync cue files (docs/CUES.md) into a cue track (cue_track.hpp). The format is
// told by the content, so any file name works:
//   "MohoSwitch1" first line    Moho / Papagayo / Rhubarb switch data (.dat), frames from 1
//   "lipsync version 1"         a Papagayo project (.pgo): its first voice's phonemes
//   "{"                         Rhubarb JSON (metadata, mouthCues [{start, end, value}])
//   "<"                         Rhubarb XML (rhubarbResult / mouthCues / mouthCue)
//   lines of 2 fields           Rhubarb TSV: START SHAPE, the last line the end
//   lines of 3 fields           ours: START END KEY, our pose keys (or aliases) directly
// Shape names say their set: Rhubarb letters (A-H, X), Preston Blair names (MBP etc E AI O U
// WQ FV L rest, as Papagayo and Rhubarb's --datUsePrestonBlair write them; read as the
// letters) or the Oculus visemes (sil PP FF ... ou). "E" is in all three; a file whose
// other names are Preston Blair's or Oculus' reads it as theirs.
//
// A malformed file throws CueError naming the place: line:column, or a JSON pointer.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "articula/speech/cue_track.hpp"

namespace articula {

class CueError : public std::runtime_error {
  public:
    // At a line:column (1-based, code points) of the file.
    CueError(std::size_t line, std::size_t column, const std::string& message);
    // At a JSON pointer ("" for the whole document).
    CueError(std::string pointer, const std::string& message);
    // "12:5: message" or "/mouthCues/3/end: message" (the file name goes in front).
    const std::string& located() const { return located_; }
    const std::string& message() const { return message_; }
    bool hasLine() const { return line_ > 0; }

  private:
    std::size_t line_ = 0;
    std::string message_, located_;
};

// Formats with a line:column message prefix "FILE:12:5: " and pointer ones "FILE: /p: ".
std::string cueErrorMessage(const std::string& file, const CueError& error);

// Files larger than this are refused before they are parsed (hours of cues are ~1 MB).
inline constexpr std::size_t kMaxCueFileBytes = 64u << 20;
// Cue times past this are refused, located at their cue (48 hours: the longest track the
// CLI makes, cli/phrase.cpp), so the timeline's sums stay finite.
inline constexpr double kMaxCueSeconds = 48 * 3600.0;

// `datFps`: frames per second of a .dat file (which does not say; Papagayo's .pgo does).
CueTrack readCueFile(std::string_view bytes, double datFps = 24.0);

// Rhubarb letter shapes from a track in Preston Blair names; others unchanged.
std::string_view rhubarbShapeOfPrestonBlair(std::string_view name);

// The error for a cue at `cue` of the file `bytes` (its line:column, or its JSON pointer).
CueError cueErrorAt(std::string_view bytes, const MouthCue& cue, const std::string& message);

}  // namespace articula
