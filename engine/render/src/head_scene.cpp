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

// Vertex k of a 6-floats-a-vertex array in a width x height viewport's pixels (y up); false
// when it is behind the camera (its projection would be meaningless).
bool toPixels(const glm::mat4& m, const std::vector<float>& v, std::size_t k, int width, int height,
              glm::vec2& pixel) {
    const float* p = &v[k * kFloatsPerVertex];
    const glm::vec4 c = m * glm::vec4(p[0], p[1], p[2], 1.0f);
    if (!(c.w > 1e-6f)) return false;
    pixel = {(c.x / c.w * 0.5f + 0.5f) * float(width), (c.y / c.w * 0.5f + 0.5f) * float(height)};
    return true;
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
    const glm::mat4 m =
        camera.projection(height > 0 ? float(width) / float(height) : 1.0f) * camera.view();
    const std::size_t n = vertices_.size() / kFloatsPerVertex;
    // A muscle's bell never quite reaches zero, so every vertex moves a little with every
    // frame: a vertex counts as moved once it is kMovedPixels off on screen or its normal
    // kMovedNormal off (a quarter of a colour level) from where it was last drawn.
    constexpr float kMovedPixels = 0.05f, kMovedNormal = 5e-4f;
    moved_.assign(n, 0);
    inFront_.assign(n, 0);
    now_.resize(n);
    before_.resize(n);
    bool any = false;
    for (std::size_t k = 0; k < n; ++k) {
        inFront_[k] = toPixels(m, vertices_, k, width, height, now_[k]) &&
                      toPixels(m, shown_, k, width, height, before_[k]);
        const float* a = &vertices_[k * kFloatsPerVertex];
        const float* b = &shown_[k * kFloatsPerVertex];
        if (std::equal(a, a + kFloatsPerVertex, b)) continue;
        bool far = !inFront_[k];
        for (int d = 3; d < 6; ++d) far |= std::abs(a[d] - b[d]) > kMovedNormal;
        const glm::vec2 d = now_[k] - before_[k];
        far |= std::abs(d.x) > kMovedPixels || std::abs(d.y) > kMovedPixels;
        if (far) moved_[k] = 1, any = true;
    }
    if (!any) return std::nullopt;
    // Every triangle with a moved corner: its three corners, where they were and where they are.
    float box[4] = {1e30f, 1e30f, -1e30f, -1e30f};
    bool behind = false;
    for (std::size_t t = 0; t + 2 < indices_.size(); t += 3) {
        const std::uint32_t c[3] = {indices_[t], indices_[t + 1], indices_[t + 2]};
        if (!(moved_[c[0]] || moved_[c[1]] || moved_[c[2]])) continue;
        for (const std::uint32_t k : c) {
            behind |= !inFront_[k];
            for (const glm::vec2& p : {now_[k], before_[k]}) {
                box[0] = std::min(box[0], p.x), box[1] = std::min(box[1], p.y);
                box[2] = std::max(box[2], p.x), box[3] = std::max(box[3], p.y);
            }
        }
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
