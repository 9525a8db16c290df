#pragma once
// An orbit camera around the head: yaw/pitch about a target, at a distance; and the maths
// between the world and a viewport's pixels (projection, unprojection, the ray under the
// mouse, a pixel drag as a world offset) that picking and dragging use.
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

#include "articula/surface/surface_pick.hpp"

namespace articula::render {

// A rectangle of window pixels the camera draws into: (x, y) its top-left corner, y down (as
// ImGui and xdotool count).
struct ViewportRect {
    double x = 0.0, y = 0.0, width = 1.0, height = 1.0;
    double aspect() const { return width / height; }
};

// A world point as the camera sees it in a viewport.
struct Projection {
    glm::dvec2 pixel{0.0};  // where it lands (meaningful only when inFront)
    double depth = 0.0;     // normalized depth: -1 on the near plane, 1 on the far plane
    bool inFront = false;   // in front of the eye (not whether anything hides it)
};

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

    // The view's axes in the world: forward (eye to target), right and up (a right-handed,
    // orthonormal frame; up has no component along forward).
    glm::dvec3 forward() const;
    glm::dvec3 right() const;
    glm::dvec3 up() const;
    // The distance of p in front of the eye along the view axis.
    double viewDepth(const glm::dvec3& p) const;

    Projection project(const glm::dvec3& p, const ViewportRect& viewport) const;
    // The world point at `pixel` with normalized depth `depth` (the inverse of project).
    glm::dvec3 unproject(glm::dvec2 pixel, double depth, const ViewportRect& viewport) const;
    // The ray under `pixel`: from its point on the near plane towards its point on the far
    // plane (the direction is that difference, not unit length).
    Ray viewRay(glm::dvec2 pixel, const ViewportRect& viewport) const;
    // The world offset, in the view plane, that moves a point at viewDepth by pixelDelta
    // (y down) in a viewport viewportHeight pixels high.
    glm::dvec3 pixelOffsetAt(glm::dvec2 pixelDelta, double viewDepth, double viewportHeight) const;

    void orbit(float dYaw, float dPitch);  // pitch clamped to +-1.5
    void zoom(float factor);               // distance *= factor, clamped to [1, 20]
    void pan(float dx, float dy);          // in view-plane units of the distance
    // Pans so that what lies at the target's depth follows a mouse drag of pixelDelta (y down)
    // in a viewport viewportHeight pixels high.
    void panPixels(glm::dvec2 pixelDelta, double viewportHeight);
};

}  // namespace articula::render
