#pragma once
// An offscreen render target: 4x multisampled colour + depth, resolved on read-back.
#include "articula/render/image.hpp"

namespace articula::render {

class Framebuffer {
  public:
    // Needs a current GL 3.3 context. Throws std::runtime_error if incomplete.
    Framebuffer(int width, int height, int samples = 4);
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    void bind();   // as the draw target, with the viewport set to its size
    Image read();  // resolves and reads back (rows top to bottom)
    int width() const { return width_; }
    int height() const { return height_; }

  private:
    int width_, height_;
    unsigned msFbo_ = 0, msColour_ = 0, msDepth_ = 0;
    unsigned fbo_ = 0, colour_ = 0;
};

}  // namespace articula::render
