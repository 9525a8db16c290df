#pragma once
// A take: one recorded line of dialogue as a document (docs/TAKES.md, schema
// docs/take.schema.json): the recording's path, its transcript, the eSpeak voice it is aligned
// with, the alignment, and the animator's manual boundary corrections. Saved as
// `<name>.take.json`; the pose library stays a separate, shareable file.
//
// Corrections are kept apart from the alignment so a re-alignment keeps them: a corrected
// phoneme start is an anchor the aligner must pass through (forced_alignment.hpp), a
// corrected end is set after aligning. Edits go through take_commands.hpp (undoable).
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "articula/align/forced_alignment.hpp"

namespace articula {

inline constexpr int kTakeFormatVersion = 1;

struct BoundaryCorrection {
    enum class Edge { Start, End };
    std::size_t phoneme = 0;  // index into Alignment::phonemes
    Edge edge = Edge::Start;
    double time = 0;  // seconds in the recording
    bool operator==(const BoundaryCorrection&) const = default;
};

struct Take {
    int formatVersion = kTakeFormatVersion;
    std::string recording;  // as written: relative paths are relative to the take file's folder
    std::string transcript;
    std::string voice;                            // eSpeak voice ("en", "ru", "uk", "en-us", ...)
    std::optional<Alignment> alignment;           // absent before the first Align
    std::vector<BoundaryCorrection> corrections;  // at most one per (phoneme, edge)
};

// Every problem of a take file, one per line: "f.take.json: /alignment/phonemes/3/start: must
// be a number, got \"x\"" or "f.take.json:4:7: syntax error: ...".
struct TakeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Reads and validates (types, ranges, phonemes in time order and inside the recording,
// word indices and text offsets inside the transcript, corrections naming phonemes that
// exist). Throws TakeError; a file larger than 64 MiB is refused unread.
Take readTake(const std::string& path);
Take parseTake(std::string_view json, const std::string& name);
// The take as JSON (stable member order, times to the microsecond).
std::string takeToJson(const Take& take);
// Atomic (io/atomic_file.hpp). Throws std::runtime_error "cannot write <path>: ...".
void writeTake(const std::string& path, const Take& take);

// The recording's path for opening it: take.recording as is when absolute, else joined to
// the folder of takePath.
std::string recordingPath(const std::string& takePath, const Take& take);

// The start corrections as aligner anchors (sorted by phoneme; ones that would not increase
// in time are left out).
std::vector<AlignmentAnchor> anchorsOf(const std::vector<BoundaryCorrection>& corrections);
// Sets the corrected edges in `alignment` (clamped between the neighbours' other edges),
// moving a touching neighbour's edge along so no gap or overlap appears.
void applyCorrections(Alignment& alignment, const std::vector<BoundaryCorrection>& corrections);
// Moves one edge (what a drag does): phoneme k's start or end to `time`, clamped to
// [previous phoneme's start, this end] / [this start, next phoneme's end]; a neighbour whose
// edge touched this one moves with it; words' spans follow. Returns the time used.
double moveBoundary(Alignment& alignment, std::size_t phoneme, BoundaryCorrection::Edge edge,
                    double time);
// Moves a word's start (its first phoneme's start) or end (its last phoneme's end) to `time`,
// Papagayo-style: the word's phonemes scale proportionally into its new span, and a
// neighbour word touching the moved edge scales into what is left of its own (its far edge
// stays); across a pause only the pause changes. Clamped to [the neighbour's far edge or the
// previous phoneme's end, the word's other edge] (mirrored for the end). Returns the time
// used; a word without phonemes changes nothing.
double moveWordBoundary(Alignment& alignment, std::size_t word, BoundaryCorrection::Edge edge,
                        double time);
// The first and last index of word `word`'s phonemes, none when it has none.
std::optional<std::pair<std::size_t, std::size_t>> wordPhonemes(const Alignment& alignment,
                                                                std::size_t word);
// Each word's span from its phonemes (0, 0 for a word without phonemes).
void updateWordSpans(Alignment& alignment);

}  // namespace articula
