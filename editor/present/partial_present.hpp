#pragma once
// Puts only the changed rectangles of the back buffer on screen (GLX_MESA_copy_sub_buffer),
// for Mesa's software rasterizers: there a swap copies the whole 1280x720 image to the X
// server, and the back buffer keeps what was drawn into it, so a frame needs to draw only what
// changed (ui_damage.hpp). Elsewhere (a GPU: swaps are cheap and follow the display's refresh)
// available() is false and the editor swaps as usual.
#include <span>

#include "present/ui_damage.hpp"

struct GLFWwindow;

namespace articula::editor {

class PartialPresent {
  public:
    // Needs the window's GL context current.
    explicit PartialPresent(GLFWwindow* window);
    bool available() const { return copy_ != nullptr; }
    // Copies the rectangles (framebuffer pixels, y down) of the back buffer to the window.
    void present(std::span<const DamageRect> rects, int framebufferHeight);

  private:
    using CopySubBuffer = void (*)(void* display, unsigned long drawable, int x, int y, int w,
                                   int h);
    CopySubBuffer copy_ = nullptr;
    void* display_ = nullptr;
    unsigned long drawable_ = 0;
};

}  // namespace articula::editor
