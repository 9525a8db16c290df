// The editor's session: construction, the frame (before, during, after), playback and the
// demo. Layout is app/layout.cpp; files session/documents.cpp; undo session/undo.cpp; autosave
// session/autosave.cpp; modals dialogs/modals.cpp; the ui-map's state session/observable_state.cpp.
#include "session/editor.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_internal.h>  // FindWindowByName: the tiles' sizes after a user resize

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "articula/io/terminal_text.hpp"
#include "articula/library/pose_coverage.hpp"
#include "audio/audio_player.hpp"
#include "jobs/video_job.hpp"
#include "present/frame_stats.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

constexpr const char* kFontPaths[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                                      "/usr/share/fonts/dejavu/DejaVuSans.ttf"};
constexpr float kBaseFontSize = 16.0f;
constexpr std::size_t kFrameTimeWindow = 120;

// Glyphs the editor shows: Latin with its extensions and IPA (the English library's keys
// and eSpeak's phonemes: ɪ ɛ ʌ ɔ ʊ ə ɝ ː θ ð ʃ ʒ ɹ ŋ), combining marks, Cyrillic (the letters
// of the libraries), Greek (α β σ), punctuation (• — …), arrows and a few symbols.
const ImWchar* glyphRanges() {
    static ImVector<ImWchar> ranges;
    if (ranges.empty()) {
        ImFontGlyphRangesBuilder builder;
        builder.AddRanges(ImGui::GetIO().Fonts->GetGlyphRangesCyrillic());
        static const ImWchar extra[] = {
            0x0100, 0x024F,  // Latin Extended-A and -B
            0x0250, 0x02FF,  // IPA Extensions, Spacing Modifier Letters (ː ˈ ˌ ʰ)
            0x0300, 0x036F,  // Combining Diacritical Marks
            0x0370, 0x03FF,  // Greek
            0x1D00, 0x1DBF,  // Phonetic Extensions
            0x1E00, 0x1EFF,  // Latin Extended Additional
            0x2000, 0x206F, 0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0x2700, 0x27BF, 0};
        builder.AddRanges(extra);
        builder.BuildRanges(&ranges);
    }
    return ranges.Data;
}

}  // namespace

Editor::Editor(GLFWwindow* window, EditorOptions options)
    : window_(window),
      options_(std::move(options)),
      uiMap_(options_.uiMap),
      audio_(std::make_unique<AudioPlayer>()) {
    setCurrentUiMap(&uiMap_);
    frameTimes_.reserve(kFrameTimeWindow);
    buildActions();

    bool remembered = false;  // a settings file from an earlier run exists
    try {
        settingsPath_ = editorSettingsPath();
        std::error_code ec;
        remembered = std::filesystem::exists(settingsPath_, ec);
        EditorSettingsLoad loaded = loadEditorSettings(settingsPath_);
        settings_ = std::move(loaded.settings);
        if (!loaded.warnings.empty()) setStatus(loaded.warnings.front());
    } catch (const std::exception& e) {
        setStatus(std::string("settings are not kept: ") + e.what());
    }
    // The window where it was last time, unless --size says otherwise.
    const WindowPlacement& w = settings_.window;
    if (remembered && !options_.sizeGiven) {
        if (w.width != options_.width || w.height != options_.height)
            glfwSetWindowSize(window_, w.width, w.height);
        if (w.positioned) glfwSetWindowPos(window_, w.x, w.y);
        if (w.maximized) glfwMaximizeWindow(window_);
    }
    if (!settings_.imguiLayout.empty())
        ImGui::LoadIniSettingsFromMemory(settings_.imguiLayout.c_str(),
                                         settings_.imguiLayout.size());
    else
        layout_.reset = true;

    float sx = 1.0f, sy = 1.0f;
    glfwGetWindowContentScale(window_, &sx, &sy);
    double scale = std::max(sx, sy);
    if (settings_.uiScale > 0.0) scale = settings_.uiScale;
    if (options_.uiScale) scale = *options_.uiScale;
    scale_ = std::clamp(scale, kMinUiScale, kMaxUiScale);
    applyScale(scale_);

    // A crash last time: offer what the autosave kept, before anything else.
    if (!options_.noRecovery) {
        try {
            modals_.recovery = findRecovery();
            modals_.recoveryOpening = modals_.recovery.has_value();
        } catch (const std::exception& e) {
            setStatus(std::string("cannot look for recovery files: ") + e.what());
        }
        findTakeRecovery();
    }
    if (!options_.library.empty()) openDocument(options_.library);
    documentChanged();  // the selection for the document (opened, or new when that failed)
    updateTitle();
}

Editor::~Editor() {
    saveSettings();
    // A clean quit leaves no recovery file behind: exit_ is set once every question was
    // answered (saved, or Don't save: the changes given up).
    if (exit_) {
        try {
            discardRecovery(doc_);
        } catch (const std::exception&) {
        }
        discardTakeRecovery();
    }
    setCurrentUiMap(nullptr);
}

// ---- Frame -----------------------------------------------------------------------------------

void Editor::beforeFrame() {
    if (!layout_.pendingScale) return;
    const double s = *layout_.pendingScale;
    layout_.pendingScale.reset();
    applyScale(s);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    layout_.reset = true;
}

void Editor::applyScale(double scale) {
    scale_ = scale;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    ImFont* font = nullptr;
    for (const char* path : kFontPaths)
        if (std::filesystem::exists(path)) {
            font = io.Fonts->AddFontFromFileTTF(path, std::round(kBaseFontSize * float(scale)),
                                                nullptr, glyphRanges());
            if (font) break;
        }
    if (!font) {
        ImFontConfig config;
        config.SizePixels = std::round(13.0f * float(scale));
        io.Fonts->AddFontDefault(&config);
        setStatus("DejaVu Sans not found (fonts-dejavu-core): Cyrillic text will not show");
    }
    io.Fonts->Build();
    ImGuiStyle& style = ImGui::GetStyle();
    style = ImGuiStyle();
    ImGui::StyleColorsDark(&style);
    style.WindowRounding = 0.0f;
    style.FrameRounding = 3.0f;
    style.ScaleAllSizes(float(scale));
}

void Editor::frame(double dt) {
    now_ = glfwGetTime();
    uiMap_.beginFrame();
    openModal_.clear();
    pollVideoJob();
    pollMeshExportJob();
    pollCharacterExportJob();
    pollCharacterRead();
    pollFitJob();
    updateVisemeStrip();

    advancePlayback(dt);

    cancelDragOnEscape();
    drawMenuBar();
    layoutWindows();
    drawModals();
    drawVideoProgress();
    drawMeshExportProgress();
    drawCharacterExportProgress();
    drawCharacterReadProgress();
    drawFitProgress();
    drawHelpWindow();
    drawFileDialog();
    handleShortcuts();
    disarmPlaceOnSelection();
    updateFace();
    updateTitle();
    if (uiMap_.enabled()) uiMap_.setState(observableState());
}

void Editor::disarmPlaceOnSelection() {
    if (view_.tool != Tool::PlaceMuscle) {
        view_.placeArmedWith.reset();
        return;
    }
    auto selection = std::make_tuple(muscles_.selected, poses_.selected, grid_.selected);
    if (!view_.placeArmedWith) {
        view_.placeArmedWith = std::move(selection);
    } else if (*view_.placeArmedWith != selection &&
               view_.gesture.kind == ViewportGesture::Kind::None) {
        view_.tool = Tool::Orbit;
        view_.placeArmedWith.reset();
        setStatus("Place tool off: something else was selected (back to Orbit)");
    }
}

void Editor::advancePlayback(double dt) {
    audio_->update();
    if (!playback_.playing || !playback_.timeline) {
        // Paused, stopped, or nothing to play: the sound stops with the timeline (a scrub's
        // grains play while the mouse holds the playhead).
        if (audio_->playing() && !timelineDrag_.scrubbing) audio_->stop();
        playback_.clock.reset();
        playback_.onSound = false;
        return;
    }
    const std::optional<PlaybackSound> sound = playbackSound();
    if (sound && !audio_->hasDevice() && !playback_.toldSilent) {
        playback_.toldSilent = true;
        setStatus("No audio device: the phrase plays silently, on the frame clock");
    }
    PlaybackClock::Frame f;
    f.playhead = playback_.playhead;
    f.dt = dt;
    f.speed = playback_.speed;
    f.duration = playback_.timeline->duration();
    f.loop = playback_.loop;
    if (sound) f.span = sound->span;
    f.device = sound && audio_->hasDevice();
    f.heard = audio_->heard();
    const PlaybackClock::Step step = playback_.clock.advance(f);
    if (step.sound == PlaybackClock::SoundCommand::Stop) audio_->stop();
    if (step.sound == PlaybackClock::SoundCommand::Start)
        audio_->play(sound->clip, step.startAt, playback_.speed);
    else if (audio_->playing())
        audio_->setSpeed(playback_.speed);  // the Speed slider moved: the pitch follows
    playback_.playhead = step.playhead;
    playback_.playing = step.playing;
    playback_.onSound = step.onSound;
    if (!step.playing) {
        audio_->stop();
        playback_.clock.reset();
    }
}

bool Editor::animating() const {
    return playback_.playing || videoJob_ || layout_.pendingScale || view_.dragging ||
           modals_.recoveryOpening || modals_.takeRecoveryOpening || modals_.confirmOpening ||
           modals_.errorOpening || modals_.takeConfirmOpening || dialog_.opening ||
           dialog_.replaceOpening || poses_.recordOpening;
}

void Editor::afterFrame(double now) {
    autosave(now);
    autosaveTake(now);
    int w = 0, h = 0;
    glfwGetWindowSize(window_, &w, &h);
    const std::string err = uiMap_.endFrame(now, w, h, title_, false, kUiMapInterval);
    if (!err.empty()) setStatus("ui-map: " + err);
}

void Editor::setFrameTime(double ms) {
    if (frameTimes_.size() < kFrameTimeWindow)
        frameTimes_.push_back(ms);
    else
        frameTimes_[frameTimeNext_] = ms;
    frameTimeNext_ = (frameTimeNext_ + 1) % kFrameTimeWindow;
}

void Editor::onCloseRequest() {
    // The library, then the take (two documents, each with its own prompt).
    guardUnsaved("quitting", [this] { guardUnsavedTake("quitting", [this] { exit_ = true; }); });
}

void Editor::startDemo(const std::string& text) {
    playback_.text = text;
    speak(true);
    playback_.loop = true;
    playback_.playing = true;
}

std::string Editor::tessellationInfo() const {
    // What the viewport draws now (from its size on screen), and the most it may draw.
    const int su = scene_ ? scene_->tessellator().su() : options_.samplesU;
    const int sv = scene_ ? scene_->tessellator().sv() : options_.samplesV;
    return std::to_string(su) + "x" + std::to_string(sv) + " (" +
           std::to_string(2 * su * (sv - 1)) + " triangles, at most " +
           std::to_string(options_.samplesU) + "x" + std::to_string(options_.samplesV) + ")";
}

}  // namespace articula::editor
