#pragma once
// Retiming a sound on the timeline by dragging its end: the library edit that makes the
// dragged sound last as long as the drag says. A letter's duration is its pose's (so every
// occurrence of that letter changes, as it would when the animator edits the pose), a
// pause's is the library's pause of its kind; the rest padding is not part of the library.
#include <cstddef>
#include <memory>
#include <string>

#include "articula/editing/command.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/library/library_rules.hpp"
#include "articula/speech/timeline.hpp"

namespace articula {

// Shortest duration a drag can give a sound (seconds, before the rate).
inline constexpr double kMinRetimedDuration = 0.02;
// Longest: the library's limit for times (library_rules.hpp).
inline constexpr double kMaxRetimedDuration = rules::kMaxSeconds;

struct Retime {
    std::unique_ptr<Command> command;  // null when the sound cannot be retimed (see whyNot)
    std::string whyNot;                // a full sentence for the UI
    std::string target;                // the pose key, or "word pause" / "comma pause" /
                                       // "sentence pause"
    double seconds = 0.0;              // the new library duration (before the rate)
};

enum class PauseKind { Word, Comma, Sentence };

// The pause a pause sound's source text makes: Sentence when it holds . ! ? or …, else Comma
// when it holds , ; : — – ‒ ― or a hyphen-minus, else Word (the longest of the pauses that
// text_to_sounds collapsed into it, with the library's usual ordering word < comma < sentence).
PauseKind pauseKindOf(const std::string& pauseText);

// The edit that makes timeline sound `index` end at `newEnd` (seconds on the timeline, which
// was built with speech rate `rate` > 0): duration = (newEnd - start) * rate, clamped to
// [kMinRetimedDuration, kMaxRetimedDuration]. Letters: makeSetPoseDuration on the sound's
// pose; pauses: makeSetLibraryMetadata with that pause changed. Refuses (null command) the
// rest padding and an index outside the timeline. A pose's minHold still applies on top
// (timeline.hpp), so the sound never gets shorter than it.
Retime retimeSound(const PoseLibrary& library, const Timeline& timeline, std::size_t index,
                   double newEnd, double rate = 1.0);

}  // namespace articula
