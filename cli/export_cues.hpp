#pragma once
// `articula export --format dat|rhubarb-tsv|rhubarb-json|rhubarb-xml`: the phrase (a text,
// or a cue file with --cues) as a lip-sync cue file for Moho, OpenToonz, Papagayo and
// Rhubarb users' tools (docs/CUES.md). The export command dispatches here for these formats.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "phrase.hpp"

namespace articula::cli {

struct CueExportOptions {
    std::string mouthSet = "rhubarb";  // rhubarb | oculus
    double datFps = 24.0;
    // The frame rate of the animation rules (cue_rules.hpp: closures last a frame, nothing
    // shorter shows): export's --fps when given, else datFps.
    std::optional<double> fps;
    bool prestonBlair = false;
    std::string soundFile;  // Rhubarb JSON/XML metadata
};

// The formats exportCues writes, for the command's --format check.
const std::vector<std::string>& cueExportFormats();
bool isCueExportFormat(const std::string& format);

// Adds --mouth-set, --dat-fps, --preston-blair, --sound-file.
void addCueExportOptions(CLI::App& sub, CueExportOptions& options);

// Writes the phrase's cues to `output` ("-": stdout), atomically. The exit code: 0, 1 bad
// input (text, library, cue file, a pose without a shape), 2 bad usage, 3 cannot write.
int exportCues(const std::string& format, const PhraseOptions& phrase,
               const CueExportOptions& options, const std::string& output);

}  // namespace articula::cli
