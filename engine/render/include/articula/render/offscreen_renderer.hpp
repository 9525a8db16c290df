#pragma once
// Headless images of a head: an EGL context, a framebuffer and a HeadScene in one object,
// for the CLI (stills, contact sheets, video frames) and tests. No X server needed.
#include <memory>

#include "articula/render/framebuffer.hpp"
#include "articula/render/head_scene.hpp"
#include "articula/render/offscreen_context.hpp"

namespace articula::render {

class OffscreenRenderer {
  public:
    // Throws std::runtime_error when no GL context can be made, std::invalid_argument for
    // a bad size.
    OffscreenRenderer(const HeadModel& head, int width, int height, int su = kDefaultSamplesU,
                      int sv = kDefaultSamplesV, int multisamples = 4);
    // draw() then read().
    Image render(std::span<const glm::dvec3> net, const Camera& camera,
                 const DrawOptions& options = {});
    void draw(std::span<const glm::dvec3> net, const Camera& camera,
              const DrawOptions& options = {});
    Image read();
    HeadScene& scene() { return *scene_; }
    Framebuffer& framebuffer() { return *framebuffer_; }
    int width() const { return framebuffer_->width(); }
    int height() const { return framebuffer_->height(); }

  private:
    std::unique_ptr<OffscreenContext> context_;
    std::unique_ptr<Framebuffer> framebuffer_;
    std::unique_ptr<HeadScene> scene_;
};

}  // namespace articula::render
