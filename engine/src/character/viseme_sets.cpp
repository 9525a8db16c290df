#include "articula/character/viseme_sets.hpp"

#include <algorithm>
#include <array>
#include <set>

namespace articula::character {
namespace {

// The Oculus shapes (head/cue_map.hpp's order) with their Ready Player Me and VRChat names.
struct OculusName {
    const char* shape;
    const char* readyPlayerMe;
    const char* vrchat;
};
constexpr std::array<OculusName, 15> kOculusNames{{
    {"sil", "viseme_sil", "vrc.v_sil"},
    {"PP", "viseme_PP", "vrc.v_pp"},
    {"FF", "viseme_FF", "vrc.v_ff"},
    {"TH", "viseme_TH", "vrc.v_th"},
    {"DD", "viseme_DD", "vrc.v_dd"},
    {"kk", "viseme_kk", "vrc.v_kk"},
    {"CH", "viseme_CH", "vrc.v_ch"},
    {"SS", "viseme_SS", "vrc.v_ss"},
    {"nn", "viseme_nn", "vrc.v_nn"},
    {"RR", "viseme_RR", "vrc.v_rr"},
    {"aa", "viseme_aa", "vrc.v_aa"},
    {"E", "viseme_E", "vrc.v_e"},
    {"ih", "viseme_I", "vrc.v_ih"},
    {"oh", "viseme_O", "vrc.v_oh"},
    {"ou", "viseme_U", "vrc.v_ou"},
}};

std::vector<TargetRecipe> oculusTargets(const PoseLibrary& library, bool vrchat) {
    const MouthMapping* mapping = library.cueMap.find(MouthSet::Oculus);
    if (!mapping)
        throw std::invalid_argument(
            "library \"" + library.name +
            "\" has no Oculus cue map (\"cue_map\": {\"oculus\": ...}); every "
            "shipped library carries one (docs/CUES.md)");
    std::vector<TargetRecipe> out;
    for (const OculusName& n : kOculusNames) {
        auto it = mapping->poseOfShape.find(n.shape);
        if (it == mapping->poseOfShape.end())
            throw std::invalid_argument("library \"" + library.name +
                                        "\"'s Oculus cue map names no pose for " + n.shape +
                                        " (every one of the 15 is needed)");
        const Pose* pose = library.findPose(it->second);
        if (!pose)
            throw std::invalid_argument("library \"" + library.name +
                                        "\"'s Oculus cue map names pose \"" + it->second +
                                        "\" for " + n.shape + ", which the library does not have");
        TargetRecipe r;
        r.name = vrchat ? n.vrchat : n.readyPlayerMe;
        r.pose = *pose;
        r.pose.key = r.name;
        r.madeOf = "library pose \"" + pose->key + "\" (Oculus " + n.shape + ")";
        r.set = vrchat ? VisemeSet::VRChat : VisemeSet::Oculus;
        r.poses = {{pose->key, 1.0}};
        for (const auto& [key, shape] : mapping->shapeOfPose)
            if (shape == n.shape) r.speaks.push_back(key);
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<TargetRecipe> poseTargets(const PoseLibrary& library) {
    std::vector<TargetRecipe> out;
    for (const Pose& pose : library.poses) {
        TargetRecipe r;
        r.name = pose.key;
        r.pose = pose;
        r.madeOf = "library pose \"" + pose.key + "\"";
        r.set = VisemeSet::Poses;
        r.poses = {{pose.key, 1.0}};
        r.speaks = {pose.key};
        out.push_back(std::move(r));
    }
    return out;
}

struct Activation {
    const char* muscle;
    double alpha0, beta0, r0;
};

struct ArkitShape {
    const char* name;
    TargetSide side;
    std::vector<Activation> muscles;
};

// Amplitudes on the scale of the shipped poses (poses/en.json: ɑ opens the jaw with
// beta0 -1.25, w rounds with corners' alpha0 -0.5 and lips' r0 0.44, m presses with lips'
// beta0 +-0.1). The *_L muscles' mirrors (*_R) follow them; `side` keeps one half.
const std::vector<ArkitShape>& arkitShapes() {
    static const std::vector<ArkitShape> shapes = {
        {"jawOpen", TargetSide::Both, {{"jaw_open", 0, -1.25, 0}}},
        {"mouthClose", TargetSide::Both, {{"lower_lip", 0, 0.9, 0}, {"upper_lip", 0, -0.3, 0}}},
        {"mouthFunnel",
         TargetSide::Both,
         {{"jaw_open", 0, -0.35, 0},
          {"lower_lip", 0, -0.1, 0.4},
          {"upper_lip", 0, 0.1, 0.4},
          {"corner_lower_L", -0.3, 0, 0},
          {"corner_upper_L", -0.3, 0, 0}}},
        {"mouthPucker",
         TargetSide::Both,
         {{"lower_lip", 0, 0.04, 0.44},
          {"upper_lip", 0, -0.04, 0.44},
          {"corner_lower_L", -0.5, 0, 0},
          {"corner_upper_L", -0.5, 0, 0}}},
        {"mouthSmile_L",
         TargetSide::Left,
         {{"corner_lower_L", 0.35, 0.3, 0}, {"corner_upper_L", 0.35, 0.35, 0}}},
        {"mouthSmile_R",
         TargetSide::Right,
         {{"corner_lower_L", 0.35, 0.3, 0}, {"corner_upper_L", 0.35, 0.35, 0}}},
        {"mouthLowerDown_L", TargetSide::Left, {{"lower_lip", 0, -0.35, 0}}},
        {"mouthLowerDown_R", TargetSide::Right, {{"lower_lip", 0, -0.35, 0}}},
        {"mouthUpperUp_L", TargetSide::Left, {{"upper_lip", 0, 0.35, 0}}},
        {"mouthUpperUp_R", TargetSide::Right, {{"upper_lip", 0, 0.35, 0}}},
        {"mouthPress_L",
         TargetSide::Left,
         {{"lower_lip", 0, 0.12, 0.05}, {"upper_lip", 0, -0.12, 0.05}}},
        {"mouthPress_R",
         TargetSide::Right,
         {{"lower_lip", 0, 0.12, 0.05}, {"upper_lip", 0, -0.12, 0.05}}},
        {"mouthRollLower", TargetSide::Both, {{"lower_lip_tuck", 0, 0.3, -0.3}}},
        {"mouthRollUpper", TargetSide::Both, {{"upper_lip", 0, -0.15, -0.25}}},
    };
    return shapes;
}

std::vector<TargetRecipe> arkitTargets(const PoseLibrary& library) {
    std::vector<TargetRecipe> out;
    for (const ArkitShape& shape : arkitShapes()) {
        TargetRecipe r;
        r.name = shape.name;
        r.pose.key = shape.name;
        r.side = shape.side;
        r.set = VisemeSet::ArkitMouth;
        r.madeOf = "muscles:";
        for (const Activation& a : shape.muscles) {
            if (library.muscleIndex(a.muscle) < 0)
                throw std::invalid_argument("arkit-mouth needs muscle \"" + std::string(a.muscle) +
                                            "\", which library \"" + library.name +
                                            "\" does not have");
            MuscleActivation activation;
            activation.alpha0 = a.alpha0;
            activation.beta0 = a.beta0;
            activation.r0 = a.r0;
            r.pose.muscles[a.muscle] = activation;
            r.madeOf += std::string(" ") + a.muscle;
        }
        if (shape.side != TargetSide::Both)
            r.madeOf += shape.side == TargetSide::Left ? " (left half)" : " (right half)";
        out.push_back(std::move(r));
    }
    return out;
}

}  // namespace

std::string_view visemeSetName(VisemeSet set) {
    switch (set) {
        case VisemeSet::Oculus:
            return "oculus";
        case VisemeSet::VRChat:
            return "vrchat";
        case VisemeSet::Poses:
            return "poses";
        case VisemeSet::ArkitMouth:
            return "arkit-mouth";
    }
    return "oculus";
}

std::optional<VisemeSet> parseVisemeSet(std::string_view name) {
    for (VisemeSet set :
         {VisemeSet::Oculus, VisemeSet::VRChat, VisemeSet::Poses, VisemeSet::ArkitMouth})
        if (visemeSetName(set) == name) return set;
    return std::nullopt;
}

std::string visemeSetNames() {
    return "oculus, vrchat, poses, arkit-mouth";
}

std::vector<TargetRecipe> visemeTargets(const PoseLibrary& library, VisemeSet set) {
    switch (set) {
        case VisemeSet::Oculus:
            return oculusTargets(library, false);
        case VisemeSet::VRChat:
            return oculusTargets(library, true);
        case VisemeSet::Poses:
            return poseTargets(library);
        case VisemeSet::ArkitMouth:
            return arkitTargets(library);
    }
    return {};
}

std::vector<TargetRecipe> visemeTargets(const PoseLibrary& library,
                                        const std::vector<VisemeSet>& sets) {
    std::vector<TargetRecipe> out;
    std::vector<VisemeSet> seen;
    std::set<std::string> names;
    for (VisemeSet set : sets) {
        if (std::find(seen.begin(), seen.end(), set) != seen.end()) continue;
        seen.push_back(set);
        for (TargetRecipe& r : visemeTargets(library, set)) {
            if (!names.insert(r.name).second)
                throw std::invalid_argument("target \"" + r.name + "\" of set " +
                                            std::string(visemeSetName(set)) +
                                            " is already made by an earlier set");
            out.push_back(std::move(r));
        }
    }
    return out;
}

}  // namespace articula::character
