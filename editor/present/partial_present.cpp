#include "present/partial_present.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "articula/render/gl.hpp"

// GLFW's native access (glfw3native.h would need the X headers, which nothing else needs):
// the X display and the window's GLX drawable, as the library exports them.
struct _XDisplay;
extern "C" _XDisplay* glfwGetX11Display(void);
extern "C" unsigned long glfwGetGLXWindow(GLFWwindow* window);

namespace articula::editor {

PartialPresent::PartialPresent(GLFWwindow* window) {
    const unsigned char* renderer = glGetString(GL_RENDERER);
    const std::string name = renderer ? reinterpret_cast<const char*>(renderer) : "";
    if (name.find("llvmpipe") == std::string::npos && name.find("softpipe") == std::string::npos)
        return;
    if (!glfwExtensionSupported("GLX_MESA_copy_sub_buffer")) return;
    copy_ = reinterpret_cast<CopySubBuffer>(glfwGetProcAddress("glXCopySubBufferMESA"));
    display_ = glfwGetX11Display();  // null when GLFW does not run on X11
    drawable_ = display_ ? glfwGetGLXWindow(window) : 0;
    if (!display_ || !drawable_) copy_ = nullptr;
}

void PartialPresent::present(std::span<const DamageRect> rects, int framebufferHeight) {
    for (const DamageRect& r : rects) {
        const int x0 = int(std::floor(r.x0)), x1 = int(std::ceil(r.x1));
        const int y0 = int(std::floor(r.y0)), y1 = int(std::ceil(r.y1));
        if (x1 > x0 && y1 > y0)  // GL's window coordinates: origin at the lower left
            copy_(display_, drawable_, x0, framebufferHeight - y1, x1 - x0, y1 - y0);
    }
}

}  // namespace articula::editor
