#include "present/mesh_damage.hpp"

#include <algorithm>
#include <cmath>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

namespace articula::editor {
namespace {

bool toPixels(const glm::mat4& m, const glm::vec3& p, int width, int height, glm::vec2& pixel) {
    const glm::vec4 c = m * glm::vec4(p, 1.0f);
    if (!(c.w > 1e-6f)) return false;
    pixel = {(c.x / c.w * 0.5f + 0.5f) * float(width), (c.y / c.w * 0.5f + 0.5f) * float(height)};
    return true;
}

}  // namespace

void MeshDamage::markShown(std::span<const std::vector<glm::vec3>> positions) {
    shown_.assign(positions.begin(), positions.end());
}

std::optional<render::PixelBox> MeshDamage::changedSinceShown(
    const render::Camera& camera, int width, int height,
    std::span<const std::vector<glm::vec3>> positions,
    std::span<const std::span<const std::uint32_t>> triangles) {
    const render::PixelBox all{0, 0, width, height};
    bool same = shown_.size() == positions.size() && triangles.size() == positions.size();
    for (std::size_t p = 0; same && p < positions.size(); ++p)
        same = shown_[p].size() == positions[p].size();
    if (!same) {
        markShown(positions);
        return all;
    }
    const glm::mat4 m =
        camera.projection(height > 0 ? float(width) / float(height) : 1.0f) * camera.view();
    constexpr float kMovedPixels = 0.05f;
    moved_.resize(positions.size());
    bool any = false, behind = false;
    for (std::size_t p = 0; p < positions.size(); ++p) {
        const auto& now = positions[p];
        const auto& was = shown_[p];
        auto& moved = moved_[p];
        moved.assign(now.size(), 0);
        for (std::size_t k = 0; k < now.size(); ++k) {
            if (now[k] == was[k]) continue;
            glm::vec2 a, b;
            const bool front =
                toPixels(m, now[k], width, height, a) && toPixels(m, was[k], width, height, b);
            if (front && std::abs(a.x - b.x) <= kMovedPixels && std::abs(a.y - b.y) <= kMovedPixels)
                continue;
            moved[k] = 1, any = true;
            behind |= !front;
        }
    }
    if (!any) return std::nullopt;
    if (behind) {
        markShown(positions);
        return all;
    }
    // The triangles around a moved vertex shade differently too (their normals follow it):
    // their corners join the moved ones' box.
    for (std::size_t p = 0; p < positions.size(); ++p) {
        auto& moved = moved_[p];
        const auto& tri = triangles[p];
        for (std::size_t t = 0; t + 2 < tri.size(); t += 3)
            if (moved[tri[t]] == 1 || moved[tri[t + 1]] == 1 || moved[tri[t + 2]] == 1)
                for (int c = 0; c < 3; ++c)
                    if (!moved[tri[t + c]]) moved[tri[t + c]] = 2;
    }
    float box[4] = {1e30f, 1e30f, -1e30f, -1e30f};
    for (std::size_t p = 0; p < positions.size(); ++p) {
        const auto& moved = moved_[p];
        const auto& tri = triangles[p];
        for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
            if (!(moved[tri[t]] || moved[tri[t + 1]] || moved[tri[t + 2]])) continue;
            for (int c = 0; c < 3; ++c) {
                const std::uint32_t k = tri[t + c];
                for (const glm::vec3& q : {positions[p][k], shown_[p][k]}) {
                    glm::vec2 px;
                    if (!toPixels(m, q, width, height, px)) {
                        markShown(positions);
                        return all;
                    }
                    box[0] = std::min(box[0], px.x), box[1] = std::min(box[1], px.y);
                    box[2] = std::max(box[2], px.x), box[3] = std::max(box[3], px.y);
                }
            }
        }
        // What is drawn again is drawn where it is now; the rest stays as it was drawn.
        for (std::size_t k = 0; k < moved.size(); ++k)
            if (moved[k] == 1) shown_[p][k] = positions[p][k];
    }
    const render::PixelBox changed{
        std::max(0, int(std::floor(box[0])) - 2), std::max(0, int(std::floor(box[1])) - 2),
        std::min(width, int(std::ceil(box[2])) + 2), std::min(height, int(std::ceil(box[3])) + 2)};
    if (changed.empty()) return std::nullopt;  // off screen
    return changed;
}

}  // namespace articula::editor
