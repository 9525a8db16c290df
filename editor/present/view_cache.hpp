#pragma once
// The viewport's last image, kept in an offscreen framebuffer: while nothing the head's image
// depends on changes (net, sampling, heat map, markers, camera, size, options), a frame only
// copies it into the window instead of drawing the head again — on llvmpipe that is ~0.5 ms
// instead of ~10-15 ms, so the UI stays quick while the face stands still.
// Needs the window's GL context current; owns its GL objects.
#include <memory>

#include "articula/render/framebuffer.hpp"

namespace articula::editor {

class ViewCache {
  public:
    // Holds a width x height image from now on; returns true when it had to be (re)made (its
    // content is then undefined). What the image shows is the caller's to remember (the
    // Editor keys it by everything it depends on: derived.hpp). Throws std::runtime_error when the
    // framebuffer cannot be made complete.
    bool resize(int width, int height);
    // Binds the cache as the draw target (viewport = its size).
    void bind() { image_->bind(); }
    // Copies the image to the window's framebuffer with its lower-left corner at (x, y).
    void blitToWindow(int x, int y) { image_->blitToWindow(x, y); }

  private:
    std::unique_ptr<render::Framebuffer> image_;  // single-sampled: the window is too
};

}  // namespace articula::editor
