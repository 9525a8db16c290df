#include "articula/character/speech_animation.hpp"

#include "articula/exchange/gltf_export.hpp"

namespace articula::character {

SpeechAnimation speechAnimation(const PoseLibrary& library, const Timeline& timeline,
                                const std::vector<TargetRecipe>& targets, double fps,
                                const std::string& name) {
    SpeechAnimation out;
    for (const TargetRecipe& t : targets)
        if (!t.speaks.empty()) {
            out.driver = t.set;
            break;
        }
    const PoseWeightTrack track = poseWeightTrack(library, timeline, fps);
    const bool cubic = track.interpolation == "CUBICSPLINE";
    const std::size_t poses = library.poses.size(), n = targets.size(), per = cubic ? 3 : 1;
    // The target each pose's weight goes to (-1: none).
    std::vector<int> targetOfPose(poses, -1);
    if (out.driver)
        for (std::size_t t = 0; t < n; ++t) {
            if (targets[t].set != *out.driver) continue;
            for (const std::string& key : targets[t].speaks) {
                const int p = library.poseIndex(key);
                if (p >= 0) targetOfPose[std::size_t(p)] = int(t);
            }
        }
    WeightAnimation& a = out.animation;
    a.name = name;
    a.interpolation = track.interpolation;
    a.times.assign(track.times.begin(), track.times.end());
    a.weights.assign(track.times.size() * per * n, 0.0f);
    for (std::size_t key = 0; key < track.times.size(); ++key)
        for (std::size_t part = 0; part < per; ++part)
            for (std::size_t p = 0; p < poses; ++p) {
                const int t = targetOfPose[p];
                if (t >= 0)
                    a.weights[(key * per + part) * n + std::size_t(t)] +=
                        track.weights[(key * per + part) * poses + p];
            }
    return out;
}

}  // namespace articula::character
