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

#include "articula/render/gl.hpp"
#include "articula/render/image.hpp"
#include "crash_report.hpp"
#include "editor.hpp"
#include "frame_stats.hpp"
#include "partial_present.hpp"
#include "ui_damage.hpp"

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

// ImGui's draw lists as damage layers (ui_damage.hpp), in framebuffer pixels, each with where
// it differs from the same list's last frame: ImGui's vertices are absolute positions, so a
// changed label changes only its own glyphs' vertices (the ones after it keep theirs, even
// when the label's length changes), and a moved playhead only its own.
class DrawListDamage {
  public:
    std::vector<DamageLayer> layers(const ImDrawData& dd) {
        std::vector<DamageLayer> out;
        std::vector<Memory> memory;
        scale_ = dd.FramebufferScale;
        origin_ = dd.DisplayPos;
        for (int l = 0; l < dd.CmdListsCount; ++l) {
            const ImDrawList& list = *dd.CmdLists[l];
            Memory now;
            now.name = list._OwnerName ? list._OwnerName : "";
            now.vertices.assign(list.VtxBuffer.begin(), list.VtxBuffer.end());
            now.indices.assign(list.IdxBuffer.begin(), list.IdxBuffer.end());
            for (const ImDrawCmd& c : list.CmdBuffer)
                now.commands.push_back(
                    {c.ClipRect, c.TextureId, c.UserCallback != nullptr, c.VtxOffset});
            DamageLayer layer;
            layer.name = now.name;
            layer.bounds = bounds(now, 0, now.vertices.size());
            layer.hash = hash(now);
            const Memory* last = std::size_t(l) < last_.size() ? &last_[l] : nullptr;
            if (last && last->name == now.name) layer.changed = changedRun(*last, now);
            out.push_back(std::move(layer));
            memory.push_back(std::move(now));
        }
        last_ = std::move(memory);
        return out;
    }

  private:
    struct Command {
        ImVec4 clip;
        ImTextureID texture;
        bool callback;
        unsigned vertexOffset;
    };
    struct Memory {
        std::string name;
        std::vector<ImDrawVert> vertices;
        std::vector<ImDrawIdx> indices;
        std::vector<Command> commands;
    };

    static bool same(const ImDrawVert& a, const ImDrawVert& b) {
        return a.pos.x == b.pos.x && a.pos.y == b.pos.y && a.uv.x == b.uv.x && a.uv.y == b.uv.y &&
               a.col == b.col;
    }

    static std::uint64_t hash(const Memory& m) {
        const auto bytes = [](const void* p, std::size_t n) {
            return std::uint64_t(std::hash<std::string_view>{}({static_cast<const char*>(p), n}));
        };
        std::uint64_t h = bytes(m.vertices.data(), m.vertices.size() * sizeof(ImDrawVert));
        h = h * 1099511628211ull ^ bytes(m.indices.data(), m.indices.size() * sizeof(ImDrawIdx));
        for (const Command& c : m.commands) {
            const float clip[] = {c.clip.x, c.clip.y, c.clip.z, c.clip.w};
            h = h * 1099511628211ull ^ bytes(clip, sizeof clip);
            h = h * 1099511628211ull ^ std::uint64_t(reinterpret_cast<std::uintptr_t>(c.texture));
            h = h * 1099511628211ull ^ std::uint64_t(c.callback);
        }
        return h;
    }

    // Where vertices [from, to) may draw: their box (a pixel wider, for anti-aliasing) inside
    // the union of the list's clip rectangles.
    DamageRect bounds(const Memory& m, std::size_t from, std::size_t to) const {
        DamageRect clip{1e30f, 1e30f, -1e30f, -1e30f}, box = clip;
        for (const Command& c : m.commands) {
            clip.x0 = std::min(clip.x0, c.clip.x), clip.y0 = std::min(clip.y0, c.clip.y);
            clip.x1 = std::max(clip.x1, c.clip.z), clip.y1 = std::max(clip.y1, c.clip.w);
        }
        for (std::size_t k = from; k < to; ++k) {
            const ImVec2 p = m.vertices[k].pos;
            box.x0 = std::min(box.x0, p.x), box.y0 = std::min(box.y0, p.y);
            box.x1 = std::max(box.x1, p.x), box.y1 = std::max(box.y1, p.y);
        }
        DamageRect r{(std::max(clip.x0, box.x0 - 1) - origin_.x) * scale_.x,
                     (std::max(clip.y0, box.y0 - 1) - origin_.y) * scale_.y,
                     (std::min(clip.x1, box.x1 + 1) - origin_.x) * scale_.x,
                     (std::min(clip.y1, box.y1 + 1) - origin_.y) * scale_.y};
        return r.empty() ? DamageRect{} : r;
    }

    // Where the triangles that use a changed vertex were and are, a rectangle per run of such
    // triangles (the playhead, a label, a highlighted segment: a few small rectangles rather
    // than the box around them all). Changed vertices: those that differ when the count is the
    // same, else those between the longest common prefix and suffix. Nothing (meaning: all of
    // it) when the commands differ, or the indices do while no vertex did.
    std::vector<DamageRect> changedRun(const Memory& last, const Memory& now) const {
        if (last.commands.size() != now.commands.size()) return {};
        for (std::size_t k = 0; k < now.commands.size(); ++k) {
            const Command &a = last.commands[k], &b = now.commands[k];
            if (a.clip.x != b.clip.x || a.clip.y != b.clip.y || a.clip.z != b.clip.z ||
                a.clip.w != b.clip.w || a.texture != b.texture || a.callback || b.callback ||
                a.vertexOffset != 0 || b.vertexOffset != 0)
                return {};
        }
        const std::size_t n0 = last.vertices.size(), n1 = now.vertices.size();
        std::vector<char> changed0(n0, 0), changed1(n1, 0);
        bool any = false;
        if (n0 == n1) {
            for (std::size_t k = 0; k < n0; ++k)
                any |= changed0[k] = changed1[k] = !same(last.vertices[k], now.vertices[k]);
        } else {
            std::size_t p = 0, q = 0;
            while (p < n0 && p < n1 && same(last.vertices[p], now.vertices[p])) ++p;
            while (q < n0 - p && q < n1 - p &&
                   same(last.vertices[n0 - 1 - q], now.vertices[n1 - 1 - q]))
                ++q;
            std::fill(changed0.begin() + std::ptrdiff_t(p), changed0.end() - std::ptrdiff_t(q), 1);
            std::fill(changed1.begin() + std::ptrdiff_t(p), changed1.end() - std::ptrdiff_t(q), 1);
            any = true;
        }
        if (!any) {
            if (last.indices == now.indices) return {DamageRect{}};  // nothing changed
            return {};
        }
        std::vector<DamageRect> rects;
        for (const Memory* m : {&last, &now}) {
            const std::vector<char>& changed = m == &last ? changed0 : changed1;
            std::size_t runEnd = 0;  // triangles after the last damaged one, in the run
            DamageRect run{1e30f, 1e30f, -1e30f, -1e30f};
            bool open = false;
            for (std::size_t t = 0; t + 2 < m->indices.size(); t += 3) {
                const ImDrawIdx i = m->indices[t], j = m->indices[t + 1], k = m->indices[t + 2];
                if (i >= m->vertices.size() || j >= m->vertices.size() || k >= m->vertices.size())
                    return {};
                if (!(changed[i] || changed[j] || changed[k])) {
                    if (open && ++runEnd > 2) {  // a run ends after 2 unchanged triangles
                        rects.push_back(toPixels(run, *m));
                        run = {1e30f, 1e30f, -1e30f, -1e30f};
                        open = false;
                    }
                    continue;
                }
                for (const ImDrawIdx v : {i, j, k}) {
                    const ImVec2 p = m->vertices[v].pos;
                    run.x0 = std::min(run.x0, p.x), run.y0 = std::min(run.y0, p.y);
                    run.x1 = std::max(run.x1, p.x), run.y1 = std::max(run.y1, p.y);
                }
                open = true;
                runEnd = 0;
            }
            if (open) rects.push_back(toPixels(run, *m));
        }
        rects = mergeOverlapping(std::move(rects));
        if (rects.size() > 8) {  // many: one box around them
            DamageRect all = rects.front();
            for (const DamageRect& r : rects)
                all = {std::min(all.x0, r.x0), std::min(all.y0, r.y0), std::max(all.x1, r.x1),
                       std::max(all.y1, r.y1)};
            rects = {all};
        }
        if (rects.empty()) rects.push_back(DamageRect{});
        return rects;
    }

    // A box of ImGui coordinates as pixels, a pixel wider (anti-aliasing), inside the list's
    // clip rectangles.
    DamageRect toPixels(const DamageRect& box, const Memory& m) const {
        DamageRect clip{1e30f, 1e30f, -1e30f, -1e30f};
        for (const Command& c : m.commands) {
            clip.x0 = std::min(clip.x0, c.clip.x), clip.y0 = std::min(clip.y0, c.clip.y);
            clip.x1 = std::max(clip.x1, c.clip.z), clip.y1 = std::max(clip.y1, c.clip.w);
        }
        DamageRect r{(std::max(clip.x0, box.x0 - 1) - origin_.x) * scale_.x,
                     (std::max(clip.y0, box.y0 - 1) - origin_.y) * scale_.y,
                     (std::min(clip.x1, box.x1 + 1) - origin_.x) * scale_.x,
                     (std::min(clip.y1, box.y1 + 1) - origin_.y) * scale_.y};
        return r.empty() ? DamageRect{} : r;
    }

    std::vector<Memory> last_;
    ImVec2 scale_{1, 1}, origin_{0, 0};
};

// Draws ImGui's frame only inside r (framebuffer pixels): every command's clip rectangle is
// narrowed to it for the call, then restored.
void renderImGuiInside(const DamageRect& r) {
    ImDrawData* dd = ImGui::GetDrawData();
    const ImVec2 scale = dd->FramebufferScale, origin = dd->DisplayPos;
    const ImVec4 box{r.x0 / scale.x + origin.x, r.y0 / scale.y + origin.y,
                     r.x1 / scale.x + origin.x, r.y1 / scale.y + origin.y};
    std::vector<ImVec4> saved;
    for (int l = 0; l < dd->CmdListsCount; ++l)
        for (ImDrawCmd& c : dd->CmdLists[l]->CmdBuffer) {
            saved.push_back(c.ClipRect);
            c.ClipRect = {std::max(c.ClipRect.x, box.x), std::max(c.ClipRect.y, box.y),
                          std::min(c.ClipRect.z, box.z), std::min(c.ClipRect.w, box.w)};
        }
    ImGui_ImplOpenGL3_RenderDrawData(dd);
    std::size_t k = 0;
    for (int l = 0; l < dd->CmdListsCount; ++l)
        for (ImDrawCmd& c : dd->CmdLists[l]->CmdBuffer) c.ClipRect = saved[k++];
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
        // waits for llvmpipe's threads to finish it), the frame-time bookkeeping.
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
            editor.setFrameTime((end - lastEnd) * 1000.0);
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
                glfwWaitEventsTimeout(0.25);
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

            // The UI of this frame is built while llvmpipe's threads still draw the previous
            // one (flushed below), and only then is that one swapped: the two overlap instead of
            // taking turns on the two cores. ARTICULA_BENCH_PHASES=1 with --bench times each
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
            if (partialOn) {
                const ImDrawData& dd = *ImGui::GetDrawData();
                const DamageRect c = editor.viewportCanvas();
                const DamageRect canvas{c.x0 * dd.FramebufferScale.x, c.y0 * dd.FramebufferScale.y,
                                        c.x1 * dd.FramebufferScale.x, c.y1 * dd.FramebufferScale.y};
                const std::vector<DamageLayer> layers = drawListDamage.layers(dd);
                damage = uiDamage.update(layers, {&canvas, 1}, float(fbw), float(fbh),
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
            glFlush();  // let llvmpipe's threads draw it while the next frame's UI is built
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
