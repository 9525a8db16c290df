#include "articula/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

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

}  // namespace articula::render
