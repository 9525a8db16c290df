#include "articula/head/pose_library.hpp"

namespace articula {

const Pose* PoseLibrary::findPose(const std::string& key) const {
    const int i = poseIndex(key);
    return i < 0 ? nullptr : &poses[i];
}

Pose* PoseLibrary::findPose(const std::string& key) {
    const int i = poseIndex(key);
    return i < 0 ? nullptr : &poses[i];
}

int PoseLibrary::poseIndex(const std::string& key) const {
    for (std::size_t i = 0; i < poses.size(); ++i)
        if (poses[i].key == key) return static_cast<int>(i);
    return -1;
}

int PoseLibrary::muscleIndex(const std::string& n) const {
    for (std::size_t i = 0; i < muscles.size(); ++i)
        if (muscles[i].name == n) return static_cast<int>(i);
    return -1;
}

}  // namespace articula
