#pragma once
// An offscreen render target with colour and depth: multisampled (resolved on read-back) or,
// with samples = 0, a plain one (the editor's cached viewport image).
#include <cstdint>
#include <vector>

#include "articula/render/image.hpp"

namespace articula::render {

class Framebuffer {
  public:
    // Needs a current GL 3.3 context. Throws std::invalid_argument for a size outside
    // 1..8192 and std::runtime_error if the framebuffer is incomplete (nothing is leaked).
    Framebuffer(int width, int height, int samples = 4);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    void bind();   // as the draw target, with the viewport set to its size
    Image read();  // resolves and reads back (rows top to bottom)
    // Copies the image into the window's framebuffer (0) with its lower-left corner at (x, y),
    // resolving if multisampled; leaves framebuffer 0 bound.
    void blitToWindow(int x, int y);
    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_; }

  private:
    void release();
    unsigned drawFbo() const { return samples_ > 0 ? msFbo_ : fbo_; }
    int width_, height_, samples_;
    unsigned msFbo_ = 0, msColour_ = 0, msDepth_ = 0;  // only when multisampled
    unsigned fbo_ = 0, colour_ = 0, depth_ = 0;        // depth only when not
    std::vector<std::uint8_t> rgba_;                   // read-back scratch
};

}  // namespace articula::render
