#pragma once
// The morph-target name sets `articula export --visemes SET` writes (docs/CHARACTER.md, "Files
// in and out"): for each target its final name and what it is made of, as a Pose of the
// library's muscles that the character's deformer turns into per-vertex deltas.
//
// - oculus:  viseme_sil viseme_PP viseme_FF viseme_TH viseme_DD viseme_kk viseme_CH viseme_SS
//            viseme_nn viseme_RR viseme_aa viseme_E viseme_I viseme_O viseme_U (the names Ready
//            Player Me made common; TalkingHead reads them), each the library pose its cue map
//            names for that Oculus shape (poseOfShape; every shipped library carries the map).
// - vrchat:  the same 15 poses as vrc.v_sil vrc.v_pp vrc.v_ff vrc.v_th vrc.v_dd vrc.v_kk
//            vrc.v_ch vrc.v_ss vrc.v_nn vrc.v_rr vrc.v_aa vrc.v_e vrc.v_ih vrc.v_oh vrc.v_ou,
//            all present and distinct (VRChat's lip sync silently stops otherwise).
// - poses:   one target per library pose, named by its key (UTF-8 as in the library).
// - arkit-mouth: jawOpen mouthClose mouthFunnel mouthPucker mouthSmile_L mouthSmile_R
//            mouthLowerDown_L mouthLowerDown_R mouthUpperUp_L mouthUpperUp_R mouthPress_L
//            mouthPress_R mouthRollLower mouthRollUpper: combinations of the shipped
//            libraries' eight mouth muscles (jaw_open, lower_lip, lower_lip_tuck, upper_lip,
//            corner_{lower,upper}_{L,R}); the _L / _R ones move one side only (`side`).
//            mouthClose is, as in ARKit, meant on top of jawOpen: the lips closed over the
//            open jaw.
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "articula/head/pose_library.hpp"

namespace articula::character {

enum class VisemeSet { Oculus, VRChat, Poses, ArkitMouth };

// "oculus", "vrchat", "poses", "arkit-mouth".
std::string_view visemeSetName(VisemeSet set);
std::optional<VisemeSet> parseVisemeSet(std::string_view name);
// "oculus, vrchat, poses, arkit-mouth", for messages.
std::string visemeSetNames();

// Which half of the face a target moves. Left is the character's own left (the library's
// *_L muscles, the file's +x for a +z-forward head): the deformer multiplies the deltas by a
// smooth ramp across the face's midline, 1 on that side, 0 on the other.
enum class TargetSide { Both, Left, Right };

struct TargetRecipe {
    std::string name;  // the morph target's name in the file
    Pose pose;         // the muscles it shows (pose.key == name)
    // The library poses it is (key, weight), for the deformer (TargetSpec::poses): one for
    // oculus, vrchat and poses; empty for arkit-mouth, whose `pose.muscles` are the target.
    std::vector<std::pair<std::string, double>> poses;
    TargetSide side = TargetSide::Both;
    std::string madeOf;  // for people: "library pose \"m\" (Oculus PP)", "muscles: ..."
    VisemeSet set = VisemeSet::Oculus;
    // The library poses whose weight in a speech animation goes to this target (oculus and
    // vrchat: every pose the cue map shows as this shape; poses: the pose itself; arkit-mouth:
    // none, it is not animated by speech).
    std::vector<std::string> speaks;
};

// The targets of `set` for `library`, in the set's documented order. Throws
// std::invalid_argument when the library lacks what the set needs: an Oculus cue map
// (oculus, vrchat) or a pose it names; for arkit-mouth, one of the eight muscles.
std::vector<TargetRecipe> visemeTargets(const PoseLibrary& library, VisemeSet set);

// Several sets, in the order given; a set given twice counts once. Throws
// std::invalid_argument as above, or when two targets would have the same name.
std::vector<TargetRecipe> visemeTargets(const PoseLibrary& library,
                                        const std::vector<VisemeSet>& sets);

}  // namespace articula::character
