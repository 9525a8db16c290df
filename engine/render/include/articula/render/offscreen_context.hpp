#pragma once
// A headless OpenGL 3.3 core context (EGL, Mesa's surfaceless platform): no X server, no
// window, no config; render into a Framebuffer. Falls back to the default EGL display.
#include <memory>
#include <string>

namespace articula::render {

class OffscreenContext {
  public:
    // Creates and makes current a context; throws std::runtime_error explaining what failed.
    static std::unique_ptr<OffscreenContext> create();
    ~OffscreenContext();
    OffscreenContext(const OffscreenContext&) = delete;
    OffscreenContext& operator=(const OffscreenContext&) = delete;

    void makeCurrent();
    std::string renderer() const;  // GL_RENDERER / GL_VERSION for logs

  private:
    OffscreenContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
};

}  // namespace articula::render
