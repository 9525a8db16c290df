#include "articula/head/cue_map.hpp"

#include <algorithm>

namespace articula {

std::string_view mouthSetName(MouthSet set) {
    return set == MouthSet::Oculus ? "oculus" : "rhubarb";
}

std::optional<MouthSet> parseMouthSet(std::string_view name) {
    if (name == "rhubarb") return MouthSet::Rhubarb;
    if (name == "oculus") return MouthSet::Oculus;
    return std::nullopt;
}

const std::vector<std::string>& mouthShapes(MouthSet set) {
    static const std::vector<std::string> rhubarb{"A", "B", "C", "D", "E", "F", "G", "H", "X"};
    static const std::vector<std::string> oculus{"sil", "PP", "FF", "TH", "DD", "kk", "CH", "SS",
                                                 "nn",  "RR", "aa", "E",  "ih", "oh", "ou"};
    return set == MouthSet::Oculus ? oculus : rhubarb;
}

bool isMouthShape(MouthSet set, std::string_view shape) {
    const auto& shapes = mouthShapes(set);
    return std::find(shapes.begin(), shapes.end(), shape) != shapes.end();
}

std::string_view idleShape(MouthSet set) {
    return set == MouthSet::Oculus ? "sil" : "X";
}

std::string_view closedShape(MouthSet set) {
    return set == MouthSet::Oculus ? "PP" : "A";
}

const MouthMapping* CueMap::find(MouthSet set) const {
    const auto it = sets.find(set);
    return it == sets.end() ? nullptr : &it->second;
}

void renamePoseInCueMap(CueMap& map, const std::string& from, const std::string& to) {
    for (auto& [set, mapping] : map.sets) {
        if (auto node = mapping.shapeOfPose.extract(from)) {
            node.key() = to;
            mapping.shapeOfPose.insert(std::move(node));
        }
        for (auto& [shape, key] : mapping.poseOfShape)
            if (key == from) key = to;
    }
}

void forgetPoseInCueMap(CueMap& map, const std::string& key) {
    for (auto& [set, mapping] : map.sets) {
        mapping.shapeOfPose.erase(key);
        for (auto& [shape, pose] : mapping.poseOfShape)
            if (pose == key) pose = "rest";
    }
}

}  // namespace articula
