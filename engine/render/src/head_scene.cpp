#include "articula/render/head_scene.hpp"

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
    renderer_->setTopology(indices, su, sv);
    vertices_.assign(std::size_t(kFloatsPerVertex) * tessellator_.vertexCount(), 0.0f);
    if (!net_.empty()) setNet(std::vector<glm::dvec3>(net_));
}

void HeadScene::setNet(std::span<const glm::dvec3> net) {
    net_.assign(net.begin(), net.end());
    tessellator_.evaluate(net_, vertices_);
    renderer_->setVertices(vertices_);
    renderer_->setControlNet(net_, head_.spec.nu, head_.spec.nv);
}

void HeadScene::draw(const Camera& camera, int width, int height, DrawOptions options) {
    options.cullBackFaces = !interiorVisibleFrom(head_.spec, net_, glm::dvec3(camera.eye()));
    renderer_->draw(camera, width, height, options);
}

}  // namespace articula::render
