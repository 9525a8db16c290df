#include "articula/render/offscreen_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>
#include <link.h>

#include <stdexcept>

#include "articula/render/gl.hpp"
#include "articula/render/software_rasterizer.hpp"

namespace articula::render {
namespace {

std::string eglError(const char* what) {
    char code[16];
    std::snprintf(code, sizeof code, "0x%04x", eglGetError());
    return std::string("EGL: ") + what + " failed (error " + code +
           "); headless rendering needs Mesa's EGL (libegl-mesa0)";
}

#if defined(__SANITIZE_ADDRESS__)
#define ARTICULA_LEAK_CHECKED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ARTICULA_LEAK_CHECKED 1
#endif
#endif

// Under AddressSanitizer only: every shared object loaded now (Mesa's driver, LLVM, ...) stays
// mapped after eglTerminate unloads it. LeakSanitizer runs at exit, after the unload: the
// driver's allocations would then be leaks from an <unknown module> that no suppression can
// name; mapped, they stay reachable from its globals, so our own leaks can be checked.
void keepLoadedObjectsMapped() {
#ifdef ARTICULA_LEAK_CHECKED
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            if (info->dlpi_name && *info->dlpi_name)
                if (void* h = dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE))
                    dlclose(h);
            return 0;
        },
        nullptr);
#endif
}

}  // namespace

std::unique_ptr<OffscreenContext> OffscreenContext::create() {
    useSingleThreadedSoftwareRasterizer();  // a no-op where the program already did
    std::unique_ptr<OffscreenContext> ctx(new OffscreenContext);
    EGLDisplay dpy = EGL_NO_DISPLAY;
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (getPlatformDisplay)
        dpy = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (dpy == EGL_NO_DISPLAY) dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (dpy == EGL_NO_DISPLAY) throw std::runtime_error(eglError("eglGetDisplay"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(dpy, &major, &minor)) throw std::runtime_error(eglError("eglInitialize"));
    ctx->display_ = dpy;
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(eglError("eglBindAPI"));
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 3,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
    EGLContext c = eglCreateContext(dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
    if (c == EGL_NO_CONTEXT) throw std::runtime_error(eglError("eglCreateContext (GL 3.3 core)"));
    ctx->context_ = c;
    ctx->makeCurrent();
    return ctx;
}

OffscreenContext::~OffscreenContext() {
    if (display_) {
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context_) eglDestroyContext(display_, context_);
        keepLoadedObjectsMapped();
        eglTerminate(display_);
    }
}

void OffscreenContext::makeCurrent() {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        throw std::runtime_error(eglError("eglMakeCurrent (surfaceless)"));
}

std::string OffscreenContext::renderer() const {
    const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

}  // namespace articula::render
