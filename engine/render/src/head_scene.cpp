#include "articula/render/head_scene.hpp"

#include <algorithm>
#include <cmath>

#include "articula/head/head_material.hpp"
#include "articula/surface/interior_visibility.hpp"

namespace articula::render {

HeadScene::HeadScene(const HeadModel& head, int su, int sv)
    : head_(head), tessellator_(head.spec, su, sv), renderer_(std::make_unique<HeadRenderer>()) {
    // The colours once, finer than any sampling the scene will draw with.
    const Tessellator texels(head_.spec, kAlbedoTexelsU, kAlbedoTexelsV);
    renderer_->setAlbedo(headAlbedo(head_, texels), kAlbedoTexelsU, kAlbedoTexelsV);
    setSampling(su, sv);
    setNet(toCartesian(head.rest));
}

void HeadScene::setSampling(int su, int sv) {
    tessellator_ = Tessellator(head_.spec, su, sv);
    const auto indices = tessellator_.triangleIndices();
    indices_.assign(indices.begin(), indices.end());
    renderer_->setTopology(indices_, su, sv);
    shown_.clear();  // another sampling: nothing to compare with
    vertices_.assign(std::size_t(kFloatsPerVertex) * tessellator_.vertexCount(), 0.0f);
    if (!net_.empty()) setNet(std::vector<glm::dvec3>(net_));
}

void HeadScene::setNet(std::span<const glm::dvec3> net) {
    net_.assign(net.begin(), net.end());
    tessellator_.evaluate(net_, vertices_);
    renderer_->setVertices(vertices_);
    renderer_->setControlNet(net_, head_.spec.nu, head_.spec.nv);
}

namespace {

// Vertex k of a 6-floats-a-vertex array in clip space.
glm::vec4 toClip(const glm::mat4& m, const std::vector<float>& v, std::uint32_t k) {
    const float* p = &v[std::size_t(k) * kFloatsPerVertex];
    return m * glm::vec4(p[0], p[1], p[2], 1.0f);
}

// Grows `box` (pixels, y up) by a triangle's corners in clip space; false when a corner is
// behind the camera (its projection would be meaningless).
bool addTriangle(const glm::vec4 (&c)[3], int width, int height, float (&box)[4]) {
    for (const glm::vec4& p : c) {
        if (!(p.w > 1e-6f)) return false;
        const float x = (p.x / p.w * 0.5f + 0.5f) * float(width);
        const float y = (p.y / p.w * 0.5f + 0.5f) * float(height);
        box[0] = std::min(box[0], x), box[1] = std::min(box[1], y);
        box[2] = std::max(box[2], x), box[3] = std::max(box[3], y);
    }
    return true;
}

glm::mat4 viewProjection(const Camera& camera, int width, int height) {
    return camera.projection(height > 0 ? float(width) / float(height) : 1.0f) * camera.view();
}

}  // namespace

void HeadScene::draw(const Camera& camera, int width, int height, DrawOptions options) {
    options.cullBackFaces = !interiorVisibleFrom(head_.spec, net_, glm::dvec3(camera.eye()));
    renderer_->draw(camera, width, height, options);
}

std::optional<PixelBox> HeadScene::changedSinceShown(const Camera& camera, int width, int height) {
    const PixelBox all{0, 0, width, height};
    if (shown_.size() != vertices_.size()) {
        markShown();
        return all;
    }
    const glm::mat4 m = viewProjection(camera, width, height);
    const std::size_t n = vertices_.size() / kFloatsPerVertex;
    // A muscle's bell never quite reaches zero, so every vertex moves a little with every
    // frame: a vertex counts as moved once it is kMovedPixels off on screen or its normal
    // kMovedNormal off (a quarter of a colour level) from where it was last drawn.
    constexpr float kMovedPixels = 0.05f, kMovedNormal = 5e-4f;
    moved_.assign(n, 0);
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
        const float* a = &vertices_[k * kFloatsPerVertex];
        const float* b = &shown_[k * kFloatsPerVertex];
        if (std::equal(a, a + kFloatsPerVertex, b)) continue;
        bool far = false;
        for (int d = 3; d < 6; ++d) far |= std::abs(a[d] - b[d]) > kMovedNormal;
        const glm::vec4 p = toClip(m, vertices_, std::uint32_t(k));
        const glm::vec4 q = toClip(m, shown_, std::uint32_t(k));
        if (!(p.w > 1e-6f && q.w > 1e-6f)) {
            far = true;
        } else {
            const float dx = (p.x / p.w - q.x / q.w) * 0.5f * float(width);
            const float dy = (p.y / p.w - q.y / q.w) * 0.5f * float(height);
            far |= std::abs(dx) > kMovedPixels || std::abs(dy) > kMovedPixels;
        }
        if (far) moved_[k] = 1, any = true;
    }
    if (!any) return std::nullopt;
    float box[4] = {1e30f, 1e30f, -1e30f, -1e30f};
    bool behind = false;
    for (std::size_t t = 0; t + 2 < indices_.size() && !behind; t += 3) {
        const std::uint32_t i = indices_[t], j = indices_[t + 1], k = indices_[t + 2];
        if (!(moved_[i] || moved_[j] || moved_[k])) continue;
        const glm::vec4 now[3] = {toClip(m, vertices_, i), toClip(m, vertices_, j),
                                  toClip(m, vertices_, k)};
        const glm::vec4 before[3] = {toClip(m, shown_, i), toClip(m, shown_, j),
                                     toClip(m, shown_, k)};
        behind = !addTriangle(now, width, height, box) || !addTriangle(before, width, height, box);
    }
    // What is drawn again is drawn where it is now; the rest stays as it was drawn.
    for (std::size_t k = 0; k < n; ++k)
        if (moved_[k])
            std::copy_n(&vertices_[k * kFloatsPerVertex], kFloatsPerVertex,
                        &shown_[k * kFloatsPerVertex]);
    if (behind) return all;
    const PixelBox changed{
        std::max(0, int(std::floor(box[0])) - 2), std::max(0, int(std::floor(box[1])) - 2),
        std::min(width, int(std::ceil(box[2])) + 2), std::min(height, int(std::ceil(box[3])) + 2)};
    if (changed.empty()) return std::nullopt;  // off screen
    return changed;
}

void HeadScene::markShown() {
    shown_ = vertices_;
}

}  // namespace articula::render
