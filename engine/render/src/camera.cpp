#include "articula/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace articula::render {

std::optional<ViewPreset> parseViewPreset(const std::string& name) {
    if (name == "front") return ViewPreset::Front;
    if (name == "three-quarter") return ViewPreset::ThreeQuarter;
    if (name == "side") return ViewPreset::Side;
    return std::nullopt;
}

Camera Camera::preset(ViewPreset view) {
    Camera c;
    switch (view) {
        case ViewPreset::Front:
            break;
        case ViewPreset::ThreeQuarter:
            c.yaw = 0.65f;  // towards the head's left (+x), the viewer's right
            c.pitch = 0.12f;
            break;
        case ViewPreset::Side:
            c.yaw = 1.5707963f;
            break;
    }
    return c;
}

glm::vec3 Camera::eye() const {
    const float cp = std::cos(pitch);
    return target + distance * glm::vec3(cp * std::sin(yaw), std::sin(pitch), cp * std::cos(yaw));
}

glm::mat4 Camera::view() const {
    return glm::lookAt(eye(), target, glm::vec3(0, 1, 0));
}

glm::mat4 Camera::projection(float aspect) const {
    return glm::perspective(fovY, aspect, nearPlane(), farPlane());
}

float Camera::worldDepthOfNdcOffset(float ndcOffset, float viewDepth) const {
    // z_ndc = (f + n) / (f - n) - 2 f n / ((f - n) d), so dz_ndc / dd = 2 f n / ((f - n) d^2).
    const float n = nearPlane(), f = farPlane();
    return ndcOffset * (f - n) * viewDepth * viewDepth / (2.0f * f * n);
}

glm::dvec3 Camera::forward() const {
    return glm::normalize(glm::dvec3(target) - glm::dvec3(eye()));
}

glm::dvec3 Camera::right() const {
    // The view matrix's first row: lookAt's own right axis.
    const glm::dmat4 v(view());
    return glm::normalize(glm::dvec3(v[0][0], v[1][0], v[2][0]));
}

glm::dvec3 Camera::up() const {
    const glm::dmat4 v(view());
    return glm::normalize(glm::dvec3(v[0][1], v[1][1], v[2][1]));
}

double Camera::viewDepth(const glm::dvec3& p) const {
    return -(glm::dmat4(view()) * glm::dvec4(p, 1.0)).z;
}

namespace {

// Projection times view, in double (the GL matrices are float; picking wants the same maps).
glm::dmat4 viewProjection(const Camera& c, const ViewportRect& viewport) {
    return glm::dmat4(c.projection(float(viewport.aspect()))) * glm::dmat4(c.view());
}

}  // namespace

Projection Camera::project(const glm::dvec3& p, const ViewportRect& viewport) const {
    const glm::dvec4 clip = viewProjection(*this, viewport) * glm::dvec4(p, 1.0);
    Projection out;
    out.inFront = clip.w > 0.0;
    if (!out.inFront) return out;
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    out.pixel = {viewport.x + (ndc.x + 1.0) * 0.5 * viewport.width,
                 viewport.y + (1.0 - ndc.y) * 0.5 * viewport.height};
    out.depth = ndc.z;
    return out;
}

glm::dvec3 Camera::unproject(glm::dvec2 pixel, double depth, const ViewportRect& viewport) const {
    const double x = 2.0 * (pixel.x - viewport.x) / viewport.width - 1.0;
    const double y = 1.0 - 2.0 * (pixel.y - viewport.y) / viewport.height;
    const glm::dvec4 world =
        glm::inverse(viewProjection(*this, viewport)) * glm::dvec4(x, y, depth, 1.0);
    return glm::dvec3(world) / world.w;
}

Ray Camera::viewRay(glm::dvec2 pixel, const ViewportRect& viewport) const {
    const glm::dvec3 a = unproject(pixel, -1.0, viewport), b = unproject(pixel, 1.0, viewport);
    return {a, b - a};
}

glm::dvec3 Camera::pixelOffsetAt(glm::dvec2 pixelDelta, double depth, double viewportHeight) const {
    // The view plane at that depth is 2 depth tan(fovY / 2) high.
    const double k = 2.0 * depth * std::tan(double(fovY) * 0.5) / viewportHeight;
    return right() * (pixelDelta.x * k) - up() * (pixelDelta.y * k);
}

void Camera::orbit(float dYaw, float dPitch) {
    yaw += dYaw;
    pitch = std::clamp(pitch + dPitch, -1.5f, 1.5f);
}

void Camera::zoom(float factor) {
    distance = std::clamp(distance * factor, 1.0f, 20.0f);
}

void Camera::pan(float dx, float dy) {
    const glm::vec3 forward = glm::normalize(target - eye());
    const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, forward);
    target += distance * (dx * right + dy * up);
}

void Camera::panPixels(glm::dvec2 pixelDelta, double viewportHeight) {
    // The view plane at the target is 2 tan(fovY / 2) distances high.
    const float k = 2.0f * std::tan(fovY * 0.5f) / float(viewportHeight);
    pan(-float(pixelDelta.x) * k, float(pixelDelta.y) * k);
}

}  // namespace articula::render
