#include "articula/render/offscreen_renderer.hpp"

#include "articula/render/gl.hpp"

namespace articula::render {

OffscreenRenderer::OffscreenRenderer(const HeadModel& head, int width, int height, int su, int sv,
                                     int multisamples)
    : context_(OffscreenContext::create()),
      framebuffer_(std::make_unique<Framebuffer>(width, height, multisamples)),
      scene_(std::make_unique<HeadScene>(head, su, sv)) {}

Image OffscreenRenderer::render(std::span<const glm::dvec3> net, const Camera& camera,
                                const DrawOptions& options) {
    draw(net, camera, options);
    return read();
}

void OffscreenRenderer::draw(std::span<const glm::dvec3> net, const Camera& camera,
                             const DrawOptions& options) {
    context_->makeCurrent();
    scene_->setNet(net);
    framebuffer_->bind();
    scene_->draw(camera, framebuffer_->width(), framebuffer_->height(), options);
}

Image OffscreenRenderer::read() {
    context_->makeCurrent();
    return framebuffer_->read();
}

}  // namespace articula::render
