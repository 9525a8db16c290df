#pragma once
// An orbit camera around the head: yaw/pitch about a target, at a distance.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

namespace articula::render {

enum class ViewPreset { Front, ThreeQuarter, Side };

// "front", "three-quarter", "side" (case-sensitive); nullopt otherwise.
std::optional<ViewPreset> parseViewPreset(const std::string& name);

struct Camera {
    glm::vec3 target{0.0f, -0.05f, 0.0f};
    float yaw = 0.0f;       // radians about +y; 0 looks at the face (camera on +z)
    float pitch = 0.0f;     // radians, positive looks down from above
    float distance = 4.2f;  // from the target
    float fovY = 0.55f;     // radians

    static Camera preset(ViewPreset view);
    glm::vec3 eye() const;
    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;  // perspective from nearPlane() to farPlane()
    float nearPlane() const { return 0.05f * distance; }
    float farPlane() const { return 10.0f * distance; }
    // The world distance along the view axis that moves a point at viewDepth (its distance
    // in front of the eye along the view axis) by ndcOffset in normalized depth: what a
    // depth bias of ndcOffset amounts to there (it grows with the square of the depth).
    float worldDepthOfNdcOffset(float ndcOffset, float viewDepth) const;

    void orbit(float dYaw, float dPitch);  // pitch clamped to +-1.5
    void zoom(float factor);               // distance *= factor, clamped to [1, 20]
    void pan(float dx, float dy);          // in view-plane units of the distance
};

}  // namespace articula::render
