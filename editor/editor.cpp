// The editor's frame: layout, menus, shortcuts, files, undo, modals, autosave, settings.
#include "editor.hpp"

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
#include "audio_player.hpp"
#include "frame_stats.hpp"
#include "video_job.hpp"
#include "widgets.hpp"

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

std::string fileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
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

    advancePlayback(dt);

    cancelDragOnEscape();
    drawMenuBar();
    layoutWindows();
    drawModals();
    drawVideoProgress();
    drawMeshExportProgress();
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
    speak();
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

// ---- Layout ----------------------------------------------------------------------------------

// The panels tile the window (menu bar, Library | Viewport | Inspector, Timeline, status bar)
// and do not move; the user resizes them by their inner edges (the sizes are kept in the
// ImGui layout of the settings). Tiles never overlap, so their backgrounds are not drawn:
// renderScene() clears the framebuffer to the window colour, which costs llvmpipe far less
// than blending a textured quad over the whole window.
void Editor::layoutWindows() {
    const ImGuiIO& io = ImGui::GetIO();
    const float W = io.DisplaySize.x, H = io.DisplaySize.y, s = float(scale_);
    const float menuH = ImGui::GetFrameHeight(), statusH = ImGui::GetFrameHeight();
    if (layout_.reset || layout_.leftW <= 0.0f) {
        layout_.leftW = std::round(290.0f * s);
        layout_.rightW = std::round(340.0f * s);
        layout_.timelineH = std::round(235.0f * s);
    }
    // The first frame takes the sizes the saved layout has (FirstUseEver), later frames ours.
    const ImGuiCond sizeCond =
        layout_.first && !layout_.reset ? ImGuiCond_FirstUseEver : ImGuiCond_Always;
    layout_.first = layout_.reset = false;
    const float minW = 120.0f * s;
    layout_.leftW = std::clamp(layout_.leftW, minW, std::max(minW, W * 0.45f));
    layout_.rightW = std::clamp(layout_.rightW, minW, std::max(minW, W * 0.45f));
    layout_.timelineH = std::clamp(layout_.timelineH, 80.0f * s, std::max(80.0f * s, H * 0.6f));
    const float midH = std::max(50.0f, H - menuH - statusH - layout_.timelineH);
    auto sizeOf = [](const char* name, ImVec2 fallback) {
        const ImGuiWindow* w = ImGui::FindWindowByName(name);
        return w ? w->Size : fallback;
    };

    ImGui::SetNextWindowPos({0, menuH + midH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({W, layout_.timelineH}, sizeCond);
    drawTimelineWindow();
    layout_.timelineH = sizeOf("Timeline", {W, layout_.timelineH}).y;

    ImGui::SetNextWindowPos({0, menuH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({layout_.leftW, midH}, sizeCond);
    drawLibraryWindow();
    layout_.leftW = sizeOf("Library", {layout_.leftW, midH}).x;

    ImGui::SetNextWindowPos({W - layout_.rightW, menuH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({layout_.rightW, midH}, sizeCond);
    drawInspectorWindow();
    layout_.rightW = sizeOf("Inspector", {layout_.rightW, midH}).x;

    ImGui::SetNextWindowPos({layout_.leftW, menuH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({std::max(50.0f, W - layout_.leftW - layout_.rightW), midH},
                             ImGuiCond_Always);
    drawViewport();

    ImGui::SetNextWindowPos({0, H - statusH}, ImGuiCond_Always);
    ImGui::SetNextWindowSize({W, statusH}, ImGuiCond_Always);
    drawStatusBar();
}

void Editor::drawLibraryWindow() {
    if (ui::begin("Library", nullptr, kPanelFlags)) {
        if (ImGui::BeginTabBar("panels")) {
            auto tab = [&](const char* label, Panel p, void (Editor::*draw)()) {
                ImGuiTabItemFlags flags = 0;
                if (panelRequest_ == p) flags |= ImGuiTabItemFlags_SetSelected;
                const bool open = ImGui::BeginTabItem(label, nullptr, flags);
                ui::record(label, "tab", open);
                if (!open) return;
                {
                    ui::Scope scope(label);
                    if (panel_ != p) {
                        panel_ = p;
                        // Each tab's tool is armed only on it: leaving the Muscles tab
                        // disarms Place muscle, leaving Net the grid tool.
                        if (p == Panel::Net)
                            view_.tool = Tool::Grid;
                        else if (view_.tool == Tool::Grid ||
                                 (view_.tool == Tool::PlaceMuscle && p != Panel::Muscles))
                            view_.tool = Tool::Orbit;
                    }
                    (this->*draw)();
                }
                ImGui::EndTabItem();
            };
            tab("Poses", Panel::Poses, &Editor::drawPosesList);
            tab("Muscles", Panel::Muscles, &Editor::drawMusclesList);
            tab("Net", Panel::Net, &Editor::drawNetList);
            tab("Info", Panel::Info, &Editor::drawLibraryInfo);
            panelRequest_.reset();
            ImGui::EndTabBar();
        }
    }
    ui::end();
}

void Editor::drawInspectorWindow() {
    if (ui::begin("Inspector", nullptr, kPanelFlags)) {
        switch (panel_) {
            case Panel::Poses:
                drawPoseInspector();
                break;
            case Panel::Muscles:
                drawMuscleInspector();
                break;
            case Panel::Net:
                drawNetInspector();
                break;
            case Panel::Info:
                drawPoseInspector();
                break;
        }
    }
    ui::end();
}

void Editor::drawStatusBar() {
    const ImGuiWindowFlags flags =
        ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
        ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8.0f * float(scale_), 2.0f});
    if (ui::begin("Status", nullptr, flags)) {
        const bool fresh = now_ - status_.time < 10.0;
        const std::string shown = statusShown();
        if (!shown.empty() && fresh)
            ImGui::TextUnformatted(shown.c_str());
        else
            ImGui::TextDisabled("%s%s", doc_.isDirty() ? "unsaved changes · " : "",
                                doc_.isUntitled() ? "untitled library" : doc_.path().c_str());
        ui::record("status", "text", shown);
        const FrameTimeSummary ft = summarizeFrameTimes(frameTimes_);
        char right[160];
        std::snprintf(right, sizeof right, "frame %.1f ms (p95 %.1f) · %.0f fps · %s%s", ft.p50,
                      ft.p95, ft.mean > 0 ? 1000.0 / ft.mean : 0.0, tessellationInfo().c_str(),
                      view_.coarse ? " · coarse while dragging" : "");
        const float w = ImGui::CalcTextSize(right).x;
        ImGui::SameLine(std::max(ImGui::GetWindowWidth() - w - 10.0f * float(scale_),
                                 ImGui::GetCursorPosX() + 20.0f));
        ImGui::TextUnformatted(right);
        ui::record("frame time", "text", ft.p50);
    }
    ui::end();
    ImGui::PopStyleVar();
}

// ---- Menus (drawn from the action table: editor_actions.cpp) ---------------------------------

void Editor::drawMenuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    drawMenus();
    ImGui::EndMainMenuBar();
}

// ---- Esc --------------------------------------------------------------------------------------

void Editor::cancelDragOnEscape() {
    const ImGuiIO& io = ImGui::GetIO();
    // A text field (a slider typed into with Ctrl+click too) reverts on Esc by itself.
    if (!ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) || io.WantTextInput) return;
    if (ImGui::GetActiveID() == 0 || !ImGui::IsAnyMouseDown()) return;
    if (doc_.inGroup()) doc_.cancelGroup();
    cancelTakeDrag();
    if (view_.gesture.kind == ViewportGesture::Kind::Orbit ||
        view_.gesture.kind == ViewportGesture::Kind::Pan)
        view_.camera = view_.gesture.camera;
    if (timelineDrag_.scrubbing) playback_.playhead = timelineDrag_.scrubStart;
    view_.gesture.kind = ViewportGesture::Kind::None;
    timelineDrag_.retime = {};
    timelineDrag_.scrubbing = false;
    ImGui::ClearActiveID();
    setStatus("Drag cancelled");
}

// ---- Undo and edits --------------------------------------------------------------------------

bool Editor::push(std::unique_ptr<Command> command) {
    std::string why;
    if (doc_.push(std::move(command), &why)) {
        take_.lastEdited = false;  // Undo undoes the library's step first
        return true;
    }
    setStatus(why);
    return false;
}

void Editor::continuousEdit(const std::string& name, bool changed,
                            const std::function<std::unique_ptr<Command>()>& make) {
    if (ImGui::IsItemActivated()) {
        if (doc_.inGroup()) doc_.endGroup();
        doc_.beginGroup(name);
    }
    if (changed) push(make());
    if (ImGui::IsItemDeactivated() && doc_.inGroup()) doc_.endGroup();
}

bool Editor::undoesTake() const {
    return take_.take && take_.lastEdited && take_.history.canUndo();
}

bool Editor::redoesTake() const {
    return take_.take && take_.lastEdited && take_.history.canRedo();
}

void Editor::undo() {
    if (doc_.inGroup() || take_.history.inGroup()) return;
    if (undoesTake()) {
        const std::string name = take_.history.undoName();
        if (take_.history.undo(*take_.take)) {
            ++take_.revision;
            setUndoStatus("Undid " + name);
        }
        return;
    }
    const std::string name = doc_.undoName();
    if (doc_.undo()) setUndoStatus("Undid " + name);
}

void Editor::redo() {
    if (doc_.inGroup() || take_.history.inGroup()) return;
    if (redoesTake()) {
        const std::string name = take_.history.redoName();
        if (take_.history.redo(*take_.take)) {
            ++take_.revision;
            setUndoStatus("Redid " + name);
        }
        return;
    }
    const std::string name = doc_.redoName();
    if (doc_.redo()) setUndoStatus("Redid " + name);
}

// ---- Documents -------------------------------------------------------------------------------

void Editor::updateTitle() {
    const std::string t = doc_.title();
    if (t != title_) {
        title_ = t;
        glfwSetWindowTitle(window_, title_.c_str());
    }
}

void Editor::newDocument() {
    adoptDocument(Document());
    setStatus("New library");
}

bool Editor::openDocument(const std::string& path) {
    try {
        Document opened = Document::open(path);
        const std::size_t warnings = opened.loadWarnings().size();
        adoptDocument(std::move(opened));
        settings_.addRecentFile(path);
        saveSettings();
        setStatus("Opened " + path +
                  (warnings ? " (" + std::to_string(warnings) + " warnings)" : std::string()));
        return true;
    } catch (const LibraryLoadError& e) {
        showError("Cannot open " + fileName(path), e.what());
    } catch (const std::exception& e) {
        showError("Cannot open " + fileName(path), e.what());
    }
    return false;
}

void Editor::adoptDocument(Document doc) {
    doc_ = std::move(doc);
    autosave_.givenUp.reset();  // another document's revisions
    documentChanged();
}

void Editor::documentChanged() {
    ++documentSerial_;
    const PoseLibrary& lib = doc_.library();
    poses_.selected =
        lib.findPose(kRestPoseKey) || lib.poses.empty() ? kRestPoseKey : lib.poses.front().key;
    for (const Pose& p : lib.poses)
        if (p.key != kRestPoseKey) {
            poses_.selected = p.key;
            break;
        }
    muscles_.selected = lib.muscles.empty() ? -1 : 0;
    grid_.selected.clear();
    compare_.key.clear();
    compare_.mode = CompareMode::Off;
    view_.source = FaceSource::Pose;
    playback_.timeline.reset();
    playback_.audio.reset();
    // The library's own sound source (its "sound_source"), where this build can use it.
    playback_.source = preferredSoundSource(lib);
    if (playback_.source == SoundSourceKind::Espeak && !espeakUsable())
        playback_.source = SoundSourceKind::LetterRules;
    field_.reset();
    playback_.playing = false;
    playback_.playhead = 0.0;
    autosave_.revision.reset();
    // The derived data is keyed by documentSerial_ too: it follows without resets.
    if (!playback_.spokenText.empty()) rebuildTimeline();
}

bool Editor::saveDocument() {
    if (doc_.isUntitled()) {
        openFileDialog(FileDialogMode::SaveAs);
        return false;
    }
    if (doc_.inGroup()) doc_.endGroup();
    const std::string err = doc_.save();
    if (!err.empty()) {
        showError("Cannot save " + doc_.displayName(), err);
        return false;
    }
    afterSave(doc_.path());
    return true;
}

void Editor::afterSave(const std::string& previousPath) {
    // The saved file holds the work now: its recovery files (under the old name too) go.
    try {
        discardRecovery(previousPath);
        if (previousPath != doc_.path()) discardRecovery(doc_);
    } catch (const std::exception& e) {
        setStatus(e.what());
    }
    autosave_.revision.reset();
    settings_.addRecentFile(doc_.path());
    saveSettings();
    setStatus("Saved " + doc_.path());
}

bool Editor::saveDocumentAs(const std::string& path) {
    if (doc_.inGroup()) doc_.endGroup();
    const std::string before = doc_.path();
    const std::string err = doc_.saveAs(path);
    if (!err.empty()) {
        dialog_.error = err;
        return false;
    }
    afterSave(before);
    return true;
}

void Editor::guardUnsaved(const std::string& what, std::function<void()> action) {
    if (!doc_.isDirty()) {
        action();
        return;
    }
    modals_.pendingWhat = what;
    modals_.pendingAction = std::move(action);
    modals_.confirmOpening = true;
}

void Editor::showError(const std::string& title, const std::string& message) {
    modals_.errorTitle = title;
    modals_.errorMessage = printable(message, Newlines::Keep);  // may quote the file's text
    modals_.errorOpening = true;
    setStatus(title);
}

void Editor::setStatus(const std::string& message) {
    status_.message = printable(message, Newlines::Keep);  // may quote the file's text
    status_.time = glfwGetTime();
    status_.describes.reset();
}

void Editor::setUndoStatus(const std::string& message) {
    setStatus(message);
    status_.describes = std::make_tuple(documentSerial_, doc_.revision(), take_.revision);
}

std::string Editor::statusShown() const {
    if (status_.describes &&
        *status_.describes != std::make_tuple(documentSerial_, doc_.revision(), take_.revision))
        return "";
    return status_.message;
}

// ---- Modals ----------------------------------------------------------------------------------

void Editor::drawModals() {
    const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
    const float s = float(scale_);
    drawRecordPopup();

    // One modal at a time: a request waits while any popup is open (opening one at the same
    // level would close the other).
    const bool popupOpen = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    if (modals_.recoveryOpening && !popupOpen) {
        ImGui::OpenPopup("Recover unsaved work?");
        modals_.recoveryOpening = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    if (ui::beginPopupModal("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        openModal_ = "Recover unsaved work?";
        if (modals_.recovery) {
            const std::time_t t = std::time_t(modals_.recovery->writtenAtMs / 1000);
            char when[64];
            std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
            ImGui::Text("The editor did not close cleanly last time. Autosaved work of");
            ImGui::Text("  %s", modals_.recovery->originalPath.empty()
                                    ? "an untitled library"
                                    : printable(modals_.recovery->originalPath).c_str());
            ImGui::Text("from %s can be restored.", when);
        }
        if (ui::button("Restore", {120 * s, 0})) {
            try {
                adoptDocument(restoreRecovery(*modals_.recovery));
                setStatus("Restored the autosaved library (not saved yet)");
            } catch (const std::exception& e) {
                showError("Cannot restore the autosaved library", e.what());
            }
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ui::button("Discard", {120 * s, 0})) {
            try {
                discardRecoveryFile(*modals_.recovery);
            } catch (const std::exception& e) {
                setStatus(e.what());
            }
            modals_.recovery.reset();
            ImGui::CloseCurrentPopup();
        }
        ui::endPopup();
    }

    if (modals_.confirmOpening && !modals_.recoveryOpening &&
        !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Unsaved changes");
        modals_.confirmOpening = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    if (ui::beginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        openModal_ = "Unsaved changes";
        ImGui::Text("%s has unsaved changes.", doc_.displayName().c_str());
        ImGui::Text("Save them before %s?", modals_.pendingWhat.c_str());
        if (ui::button("Save", {120 * s, 0})) {
            ImGui::CloseCurrentPopup();
            if (doc_.isUntitled()) {
                modals_.runPendingAfterSave = true;
                openFileDialog(FileDialogMode::SaveAs);
            } else if (saveDocument() && modals_.pendingAction) {
                auto action = std::move(modals_.pendingAction);
                modals_.pendingAction = nullptr;
                action();
            }
        }
        ImGui::SameLine();
        if (ui::button("Don't save", {120 * s, 0})) {
            ImGui::CloseCurrentPopup();
            try {
                discardRecovery(doc_);
            } catch (const std::exception&) {
            }
            autosave_.revision.reset();
            if (doc_.inGroup()) doc_.cancelGroup();
            autosave_.givenUp = doc_.revision();
            auto action = std::move(modals_.pendingAction);
            modals_.pendingAction = nullptr;
            if (action) action();
        }
        ImGui::SameLine();
        if (ui::button("Cancel", {120 * s, 0}) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
            modals_.pendingAction = nullptr;
            ImGui::CloseCurrentPopup();
        }
        ui::endPopup();
    }

    drawUnsavedTakeModal();
    drawTakeRecoveryModal();

    if (modals_.errorOpening && !modals_.recoveryOpening && !modals_.confirmOpening &&
        !modals_.takeConfirmOpening && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Error");
        modals_.errorOpening = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    ImGui::SetNextWindowSizeConstraints({300 * s, 0}, {900 * s, 600 * s});
    if (ui::beginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        openModal_ = "Error";
        ImGui::TextUnformatted(modals_.errorTitle.c_str());
        ImGui::Separator();
        ImGui::PushTextWrapPos(860 * s);
        ImGui::TextUnformatted(modals_.errorMessage.c_str());
        ImGui::PopTextWrapPos();
        ui::record("message", "text", modals_.errorMessage);
        if (ui::button("OK", {120 * s, 0}) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE) ||
            ImGui::IsKeyPressed(GLFW_KEY_ENTER))
            ImGui::CloseCurrentPopup();
        ui::endPopup();
    }
}

// ---- Autosave and settings -------------------------------------------------------------------

void Editor::autosave(double now) {
    if (autosave_.givenUp == doc_.revision()) return;  // answered Don't save
    if (!doc_.isDirty()) {
        // Undone back to the saved state: the recovery file holds nothing worth offering.
        if (autosave_.revision) {
            try {
                discardRecovery(doc_);
            } catch (const std::exception&) {
            }
            autosave_.revision.reset();
        }
        return;
    }
    if (autosave_.revision == doc_.revision() ||
        now - autosave_.lastWrite < AutosaveState::kSeconds)
        return;
    autosave_.lastWrite = now;
    try {
        writeRecovery(doc_);
        autosave_.revision = doc_.revision();
    } catch (const std::exception& e) {
        setStatus(std::string("autosave failed: ") + e.what());
    }
}

void Editor::saveSettings() {
    if (settingsPath_.empty()) return;
    WindowPlacement& w = settings_.window;
    w.maximized = glfwGetWindowAttrib(window_, GLFW_MAXIMIZED) != 0;
    if (!w.maximized) {
        glfwGetWindowSize(window_, &w.width, &w.height);
        glfwGetWindowPos(window_, &w.x, &w.y);
        w.positioned = true;
    }
    w.width = std::max(1, w.width);
    w.height = std::max(1, w.height);
    settings_.lastLibrary = doc_.path();
    std::size_t size = 0;
    const char* ini = ImGui::SaveIniSettingsToMemory(&size);
    settings_.imguiLayout.assign(ini, size);
    try {
        saveEditorSettings(settings_, settingsPath_);
    } catch (const std::exception& e) {
        setStatus(e.what());
    }
}

// ---- The ui-map's state ----------------------------------------------------------------------

nlohmann::json Editor::observableState() const {
    using nlohmann::json;
    const PoseLibrary& lib = doc_.library();
    json sounds = json::array();
    int current = -1;
    if (playback_.timeline) {
        for (const TimedSound& t : playback_.timeline->sounds())
            sounds.push_back({{"key", t.sound.key},
                              {"text", t.sound.text},
                              {"start", t.start},
                              {"end", t.end},
                              {"phoneme", t.sound.phoneme},
                              {"kind", t.sound.kind == Sound::Kind::Letter  ? "letter"
                                       : t.sound.kind == Sound::Kind::Pause ? "pause"
                                                                            : "rest"}});
        current = int(playback_.timeline->soundAt(playback_.playhead));
    }
    json activations = json::object();
    if (const Pose* p = selectedPose())
        for (const auto& [name, a] : p->muscles) {
            activations[name] = {{"alpha0", a.alpha0}, {"beta0", a.beta0}, {"r0", a.r0}};
            if (a.sigma) activations[name]["sigma"] = *a.sigma;
        }
    const PoseCoverage coverage = poseCoverage(lib);
    const FrameTimeSummary ft = summarizeFrameTimes(frameTimes_);
    json names = json::array();
    for (const Muscle& m : lib.muscles) names.push_back(m.name);
    json centre = nullptr;
    if (muscles_.selected >= 0 && muscles_.selected < int(lib.muscles.size())) {
        const Muscle m = resolveMirrors(lib)[muscles_.selected];
        centre = {m.centerI, m.centerJ};
    }
    const char* sourceName = view_.source == FaceSource::Pose ? "pose" : "timeline";
    const char* toolName = view_.tool == Tool::Orbit         ? "orbit"
                           : view_.tool == Tool::PlaceMuscle ? "place muscle"
                                                             : "grid";
    return {
        {"title", title_},
        {"path", doc_.path()},
        {"dirty", doc_.isDirty()},
        {"revision", doc_.revision()},
        {"undo", undoesTake() ? take_.history.undoName() : doc_.undoName()},
        {"redo", redoesTake() ? take_.history.redoName() : doc_.redoName()},
        {"take", takeState()},
        {"library",
         {{"name", lib.name},
          {"poses", lib.poses.size()},
          {"muscles", lib.muscles.size()},
          {"coverage", {{"covered", coverage.covered}, {"total", coverage.total()}}}}},
        {"selected_pose", poses_.selected},
        {"selected_pose_muscles", activations},
        {"selected_muscle", muscles_.selected >= 0 && muscles_.selected < int(lib.muscles.size())
                                ? lib.muscles[muscles_.selected].name
                                : ""},
        {"selected_muscle_centre", centre},
        {"muscle_names", names},
        {"selected_points", std::vector<int>(grid_.selected.begin(), grid_.selected.end())},
        {"tool", toolName},
        {"face_source", sourceName},
        {"shown_pose", shownPose() ? shownPose()->key : ""},
        {"compare",
         {{"mode", compare_.mode == CompareMode::Off  ? "off"
                   : compare_.mode == CompareMode::AB ? "ab"
                                                      : "onion"},
          {"with", compare_.key}}},
        {"text", playback_.text},
        {"spoken_text", playback_.spokenText},
        {"cue_file", playback_.cueFile},
        {"sounds", sounds},
        {"current_sound", current},
        {"playhead", playback_.playhead},
        {"duration", playback_.timeline ? playback_.timeline->duration() : 0.0},
        {"playing", playback_.playing},
        {"loop", playback_.loop},
        {"speed", playback_.speed},
        {"source", std::string(soundSourceName(playback_.source))},
        {"audio",
         {{"device", audio_->hasDevice()},
          {"description", audio_->description()},
          {"sounding", audio_->playing()},
          {"clock", playback_.onSound ? "sound" : "frame"},
          {"has_sound", playbackSound().has_value()},
          {"waveform_draw_ms", waveDrawMs_}}},
        {"blend", std::string(blendModeName(playback_.blend))},
        {"mouth",
         {{"open", mouth_.open}, {"width", mouth_.width}, {"protrusion", mouth_.protrusion}}},
        {"camera",
         {{"yaw", view_.camera.yaw},
          {"pitch", view_.camera.pitch},
          {"distance", view_.camera.distance}}},
        {"modal", openModal_},
        {"file_dialog", dialog_.mode == FileDialogMode::None ? "" : dialog_.path},
        {"file_dialog_error", dialog_.error},
        {"status", statusShown()},
        {"error", modals_.errorMessage},
        {"jobs", (videoJob_ ? 1 : 0) + (meshJob_ ? 1 : 0)},
        {"scale", scale_},
        {"tessellation", tessellationInfo()},
        {"frame_ms", {{"p50", ft.p50}, {"p95", ft.p95}, {"max", ft.max}}}};
}

}  // namespace articula::editor
