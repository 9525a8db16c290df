#pragma once
// The speech pipeline's timeline (speech/: text, eSpeak, a recording or a cue file) as an
// animation of the character's new morph targets: exchange/gltf_export's keyed pose weights
// (poseWeightTrack: the same key times and interpolation the built-in head's glTF gets),
// each pose's weight given to the target that speaks it.
//
// One set drives the animation: the first of `targets` (in order) that speaks at all —
// oculus, vrchat or poses; arkit-mouth never does. The other sets' targets keep weight 0 in
// it, so the mouth is not moved twice. A pose the driving set does not list (a pose with no
// Oculus shape in the cue map) moves nothing.
#include <optional>
#include <string>
#include <vector>

#include "articula/character/character_export.hpp"
#include "articula/character/viseme_sets.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/speech/timeline.hpp"

namespace articula::character {

struct SpeechAnimation {
    WeightAnimation animation;        // weights per key for every target of `targets`, in order
    std::optional<VisemeSet> driver;  // the set that moves; none when no target speaks
};

// Throws std::invalid_argument for fps outside [1, 1000], std::length_error past the
// exporter's weight limit.
SpeechAnimation speechAnimation(const PoseLibrary& library, const Timeline& timeline,
                                const std::vector<TargetRecipe>& targets, double fps,
                                const std::string& name);

}  // namespace articula::character
