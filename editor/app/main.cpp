// articula-editor [LIBRARY]: the pose authoring editor (Dear ImGui + GLFW + OpenGL 3.3).
// This file owns the window and the frame loop; editor.hpp is the editor itself.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <clocale>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string_view>
#include <vector>

#include "app/crash_report.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/image.hpp"
#include "articula/render/software_rasterizer.hpp"
#include "present/draw_list_damage.hpp"
#include "present/frame_stats.hpp"
#include "present/partial_present.hpp"
#include "present/ui_damage.hpp"
#include "session/editor.hpp"

namespace {

using namespace articula;
using namespace articula::editor;

std::atomic<bool> gInput{false};             // an input event arrived since the last frame
volatile std::sig_atomic_t gScreenshot = 0;  // SIGUSR1: write the screenshot after this frame
std::string gGlfwError;

void onGlfwError(int code, const char* message) {
    gGlfwError = message ? message : "error " + std::to_string(code);
}

// Input callbacks installed before ImGui's (which chain to them): they only note that
// something happened, so an idle editor can sleep until then.
void noteCursor(GLFWwindow*, double, double) {
    gInput = true;
}
void noteButton(GLFWwindow*, int, int, int) {
    gInput = true;
}
void noteScroll(GLFWwindow*, double, double) {
    gInput = true;
}
void noteChar(GLFWwindow*, unsigned int) {
    gInput = true;
}
void noteFocus(GLFWwindow*, int) {
    gInput = true;
}
void noteEnter(GLFWwindow*, int) {
    gInput = true;
}
void noteSize(GLFWwindow*, int, int) {
    gInput = true;
}

std::atomic<bool> gExposed{true};  // the window's contents were lost (or never drawn)
void noteRefresh(GLFWwindow*) {
    gExposed = true;
}

void onScreenshotSignal(int) {
    gScreenshot = 1;
}

// ImGui 1.86's GLFW backend keeps only the keys' current state, so a key pressed and released
// between two frames (a quick tap while a frame takes 50 ms on llvmpipe, or xdotool) would be
// lost. Once a key went down since the last frame, releases are held back until that frame
// has seen it down.
struct KeyEvent {
    int key, scancode, mods;
};
std::vector<int> gPressedThisFrame;
std::vector<KeyEvent> gDeferredReleases;

void onKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
    gInput = true;
    // A chord's keys come one by one (ctrl down, a down, ctrl up, a up), so once a key went
    // down since the last frame every release waits, the modifiers' included.
    if (action == GLFW_RELEASE && (!gPressedThisFrame.empty() || !gDeferredReleases.empty())) {
        gDeferredReleases.push_back({key, scancode, mods});
        return;
    }
    if (action == GLFW_PRESS) gPressedThisFrame.push_back(key);
    ImGui_ImplGlfw_KeyCallback(window, key, scancode, action, mods);
}

void releaseDeferredKeys(GLFWwindow* window) {
    gPressedThisFrame.clear();
    const std::vector<KeyEvent> releases = std::move(gDeferredReleases);
    gDeferredReleases.clear();
    for (const KeyEvent& e : releases)
        ImGui_ImplGlfw_KeyCallback(window, e.key, e.scancode, GLFW_RELEASE, e.mods);
}

bool writeScreenshot(const std::string& path, int width, int height) {
    render::Image image(width, height);
    std::vector<std::uint8_t> bottomUp(image.rgb.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottomUp.data());
    const std::size_t row = std::size_t(width) * 3;
    for (int y = 0; y < height; ++y)
        std::copy_n(&bottomUp[std::size_t(height - 1 - y) * row], row, &image.rgb[y * row]);
    try {
        render::writePng(path, image);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "articula-editor: %s\n", e.what());
        return false;
    }
    std::fprintf(stderr, "articula-editor: wrote %s (%dx%d)\n", path.c_str(), width, height);
    return true;
}

bool parseSize(const std::string& s, int& w, int& h, int lo, int hi) {
    int a = 0, b = 0;
    char x = 0, rest = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &a, &x, &b, &rest) != 3 || (x != 'x' && x != 'X'))
        return false;
    if (a < lo || b < lo || a > hi || b > hi) return false;
    w = a;
    h = b;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    std::setlocale(LC_CTYPE, "");  // GLFW's text input (Cyrillic from X) needs the locale
    EditorOptions o;
    std::string size = "1280x720", tessellation = "160x120";
    std::optional<double> scale;
    int screenshotFrame = 0;
    CLI::App app{"articula-editor: author pose libraries for the speaking B-spline face"};
    app.add_option("LIBRARY", o.library, "pose library to open (default: a new library)");
    app.add_option("--ui-map", o.uiMap,
                   "keep FILE updated with every labelled widget's rectangle (JSON)");
    app.add_option("--bench", o.benchFrames,
                   "play the demo phrase for N frames and print frame-time percentiles")
        ->check(CLI::Range(1, 1000000));
    app.add_option("--screenshot", o.screenshot,
                   "write the window as PNG at --screenshot-frame (default 10, or the last "
                   "frame of --quit-after-frames / --bench) and on every SIGUSR1");
    app.add_option("--screenshot-frame", screenshotFrame, "frame number of the screenshot")
        ->check(CLI::Range(1, 100000000));
    app.add_option("--quit-after-frames", o.quitAfterFrames, "quit after N frames")
        ->check(CLI::Range(1, 100000000));
    CLI::Option* sizeOption =
        app.add_option("--size", size, "initial window size WxH (default: as last time)")
            ->capture_default_str();
    app.add_option("--scale", scale, "UI scale (overrides the settings and the monitor)")
        ->check(CLI::Range(kMinUiScale, kMaxUiScale));
    app.add_option("--tessellation", tessellation, "viewport sampling UxV (u around, v up)")
        ->capture_default_str();
    app.add_flag("--no-recovery", o.noRecovery, "do not offer to restore autosaved work");
    CLI11_PARSE(app, argc, argv);
    o.uiScale = scale;
    o.sizeGiven = sizeOption->count() > 0;
    if (!parseSize(size, o.width, o.height, 64, 16384)) {
        std::fprintf(stderr, "articula-editor: --size: expected WxH, got '%s'\n", size.c_str());
        return 2;
    }
    if (!parseSize(tessellation, o.samplesU, o.samplesV, 3, 4096)) {
        std::fprintf(stderr, "articula-editor: --tessellation: expected UxV (3..4096), got '%s'\n",
                     tessellation.c_str());
        return 2;
    }
    if (screenshotFrame == 0 && !o.screenshot.empty())
        screenshotFrame = o.quitAfterFrames ? o.quitAfterFrames
                          : o.benchFrames   ? -1  // the last measured frame
                                            : 10;

#ifndef __SANITIZE_ADDRESS__  // a sanitizer's own report says more
    try {
        installCrashReport(recoveryDirectory());
    } catch (const std::exception&) {  // no state directory, so no autosave either
        installCrashReport("");
    }
#endif
    // Before any GL context, the window's or a video export's (software_rasterizer.hpp).
    render::useSingleThreadedSoftwareRasterizer();
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
        std::fprintf(stderr,
                     "articula-editor: cannot open a window: %s\n(the editor needs an X display; "
                     "headless, run it under xvfb-run, or use the articula CLI)\n",
                     gGlfwError.c_str());
        return 3;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);  // no multisampling: llvmpipe pays for every sample
    GLFWwindow* window = glfwCreateWindow(o.width, o.height, "articula", nullptr, nullptr);
    if (!window) {
        std::fprintf(stderr, "articula-editor: cannot create an OpenGL 3.3 window: %s\n",
                     gGlfwError.c_str());
        glfwTerminate();
        return 3;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(o.benchFrames ? 0 : 1);
    glfwSetCursorPosCallback(window, noteCursor);
    glfwSetMouseButtonCallback(window, noteButton);
    glfwSetScrollCallback(window, noteScroll);
    glfwSetCharCallback(window, noteChar);
    glfwSetWindowFocusCallback(window, noteFocus);
    glfwSetCursorEnterCallback(window, noteEnter);
    glfwSetFramebufferSizeCallback(window, noteSize);
    glfwSetWindowRefreshCallback(window, noteRefresh);
    std::signal(SIGUSR1, onScreenshotSignal);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // the layout lives in the editor's settings file
    ImGui_ImplGlfw_InitForOpenGL(window, true);
    glfwSetKeyCallback(window, onKey);  // replaces the backend's, which onKey calls
    ImGui_ImplOpenGL3_Init("#version 330 core");

    int rc = 0;
    try {
        Editor editor(window, o);
        std::vector<double> benchTimes;
        double phases[4] = {0, 0, 0, 0};  // seconds: UI + face, head GL, ImGui GL, swap
        const char* phasesEnv = std::getenv("ARTICULA_BENCH_PHASES");
        const bool phasesTimed = o.benchFrames > 0 && phasesEnv && std::string(phasesEnv) == "1";
        constexpr int kBenchWarmup = 5;
        int frame = 0, quiet = 0, fbw = 0, fbh = 0;
        double last = glfwGetTime(), lastEnd = last;
        double idle = 0.0;  // seconds waited for input since lastEnd: not a frame's time
        double start = last, tUi = last, tHead = last, tImgui = last;  // the submitted frame's
        bool submitted = false;  // a frame is drawn (or being drawn) but not yet on screen
        // Only what changed is drawn and copied to the screen where the back buffer keeps its
        // contents (Mesa's software rasterizers); ARTICULA_FULL_REDRAW=1 turns that off.
        const char* fullEnv = std::getenv("ARTICULA_FULL_REDRAW");
        PartialPresent partial(window);
        const bool partialOn = partial.available() && !(fullEnv && std::string(fullEnv) == "1");
        UiDamage uiDamage;
        DrawListDamage drawListDamage;
        Damage damage, shownDamage;  // this frame's; the submitted frame's
        bool benchDone = false;
        // Puts the submitted frame on screen: the screenshot it is due for, the swap (which
        // waits for the frame's GL work to finish), the frame-time bookkeeping.
        auto present = [&] {
            if (!submitted) return;
            submitted = false;
            const int measured = frame - kBenchWarmup - 1;
            benchDone = o.benchFrames && measured >= o.benchFrames;
            if (!o.screenshot.empty() &&
                (gScreenshot || frame == screenshotFrame || (screenshotFrame < 0 && benchDone))) {
                gScreenshot = 0;
                writeScreenshot(o.screenshot, fbw, fbh);
            }
            const double tSwap = glfwGetTime();
            if (shownDamage.full)
                glfwSwapBuffers(window);
            else
                partial.present(shownDamage.rects, fbh);
            const double end = glfwGetTime();
            // The frame time of drawn frames: an idle wait between two frames is not drawing
            // (it read as "p95 254 ms · 5 fps" in an idle editor).
            editor.setFrameTime((end - lastEnd - idle) * 1000.0);
            idle = 0.0;
            if (o.benchFrames && measured > 0) {
                benchTimes.push_back((end - lastEnd) * 1000.0);
                phases[0] += tUi - start;
                phases[1] += tHead - tUi;
                phases[2] += tImgui - tHead;
                phases[3] += end - tSwap;
            }
            lastEnd = end;
        };
        for (;;) {
            const bool scripted = o.benchFrames || o.quitAfterFrames;
            if (!scripted && !editor.animating() && quiet > 3) {
                present();  // nothing may wait behind the sleep
                // Under a test's driver (--ui-map) an idle editor looks again sooner, so what
                // the driver did shows in the map without waiting out the idle sleep.
                const double waitStart = glfwGetTime();
                glfwWaitEventsTimeout(o.uiMap.empty() ? 0.25 : kUiMapIdleWait);
                idle += glfwGetTime() - waitStart;
            } else {
                glfwPollEvents();
            }
            quiet = gInput.exchange(false) ? 0 : quiet + 1;
            if (glfwWindowShouldClose(window)) {
                glfwSetWindowShouldClose(window, GLFW_FALSE);
                editor.onCloseRequest();
            }
            const double now = glfwGetTime();
            const double dt = std::min(now - last, 0.1);
            last = now;

            // The UI of this frame is built while the GPU (or, on llvmpipe, the X server's copy)
            // still works on the previous one (flushed below), and only then is that one
            // swapped: the two overlap. ARTICULA_BENCH_PHASES=1 with --bench times each
            // phase (with glFinish, so GL work is counted where it is issued, which itself costs
            // a few ms): building the UI, drawing the head, drawing ImGui, the swap.
            const bool timing = phasesTimed;
            const double buildStart = now;
            editor.beforeFrame();
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            editor.frame(dt);
            ImGui::Render();
            const double buildEnd = glfwGetTime();

            present();  // the previous frame
            if (benchDone) break;
            glfwGetFramebufferSize(window, &fbw, &fbh);
            damage = Damage{};
            const std::vector<DamageRect> viewport = editor.viewportDamage();
            if (partialOn) {
                const std::vector<DamageLayer> layers =
                    drawListDamage.layers(*ImGui::GetDrawData());
                damage = uiDamage.update(layers, viewport, float(fbw), float(fbh),
                                         gExposed.exchange(false));
            }
            shownDamage = damage;
            start = buildStart;
            tUi = buildEnd;
            if (damage.full) {
                editor.renderScene(fbw, fbh);
                if (timing) glFinish();
                tHead = glfwGetTime();
                ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            } else {
                for (const DamageRect& r : damage.rects) editor.renderScene(fbw, fbh, &r);
                if (timing) glFinish();
                tHead = glfwGetTime();
                for (const DamageRect& r : damage.rects) renderImGuiInside(r);
            }
            glFlush();  // let the GPU draw it while the next frame's UI is built
            if (timing) glFinish();
            tImgui = glfwGetTime();
            submitted = true;
            ++frame;
            if (o.benchFrames && frame == 1) editor.startDemo(kDemoPhrase);

            editor.afterFrame(glfwGetTime());
            releaseDeferredKeys(window);
            if (editor.shouldExit() || (o.quitAfterFrames && frame >= o.quitAfterFrames)) {
                present();
                break;
            }
        }
        if (o.benchFrames) {
            const FrameTimeSummary s = summarizeFrameTimes(benchTimes);
            std::printf(
                "articula-editor --bench: %zu frames of \"%s\" at %dx%d (framebuffer), "
                "tessellation %s, UI scale %.2f\n"
                "frame time: p50 %.2f ms, p95 %.2f ms, max %.2f ms (mean %.2f ms, %.1f fps; "
                "the first %d frames not counted)\n",
                s.count, kDemoPhrase, fbw, fbh, editor.tessellationInfo().c_str(), editor.uiScale(),
                s.p50, s.p95, s.max, s.mean, s.mean > 0 ? 1000.0 / s.mean : 0.0, kBenchWarmup + 1);
            const double n = std::max<double>(1, double(s.count)) / 1000.0;
            if (phasesTimed)
                std::printf(
                    "mean per phase: UI and face %.2f ms, head %.2f ms, ImGui %.2f ms, "
                    "swap %.2f ms\n",
                    phases[0] / n, phases[1] / n, phases[2] / n, phases[3] / n);
            std::fflush(stdout);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "articula-editor: %s\n", e.what());
        rc = 1;
    }

    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return rc;
}
