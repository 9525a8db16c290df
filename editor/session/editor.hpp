#pragma once
// The pose authoring editor: one open Document (a pose library), a viewport showing the head,
// the poses / muscles / control-net panels, the text-to-speech timeline, files, undo,
// autosave and export. Every change to the library is a Command pushed on the document
// (library_commands.hpp); the editor itself holds only view state.
//
// The implementation is split by concept, one folder each (editor/CMakeLists.txt lists them with
// the folders each may include): session/ (this class: construction and the frame in
// editor.cpp, files in documents.cpp, undo.cpp, autosave.cpp, the ui-map's state in
// observable_state.cpp), app/ (main, the window layout, crash reports), actions/ (the action
// table's entries, menus, shortcuts, Help), viewport/ (which face is shown, the viewport),
// panels/ (poses, muscles, net, library, timeline, take), dialogs/ (the file dialog, exports,
// cues, modals). Each panel's own state is a struct of panel_state.hpp; data derived from the
// document and the view is keyed by what it depends on (derived.hpp).
#include <imgui.h>
#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "articula/audio/audio_clip.hpp"
#include "articula/editing/document.hpp"
#include "articula/editing/recovery.hpp"
#include "articula/head/mouth_metrics.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/render/camera.hpp"
#include "articula/render/head_scene.hpp"
#include "articula/render/screen_sampling.hpp"
#include "articula/speech/cue_writer.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/speech/timeline.hpp"
#include "articula/surface/bspline_surface.hpp"
#include "articula/surface/surface_occlusion.hpp"
#include "articula/surface/surface_pick.hpp"
#include "audio/waveform.hpp"
#include "jobs/character_export_job.hpp"
#include "jobs/fit_job.hpp"
#include "jobs/mesh_export_job.hpp"
#include "jobs/viseme_thumbnails_job.hpp"
#include "present/mesh_damage.hpp"
#include "present/ui_damage.hpp"
#include "present/view_cache.hpp"
#include "session/character_document.hpp"
#include "session/derived.hpp"
#include "session/panel_state.hpp"
#include "session/timeline_view.hpp"
#include "settings/editor_options.hpp"
#include "settings/editor_settings.hpp"
#include "ui/action_table.hpp"
#include "ui/name_prompt.hpp"
#include "ui/ui_map.hpp"

struct GLFWwindow;

namespace articula::render {
class MeshRenderer;
}

namespace articula::editor {
class AudioPlayer;
class VideoJob;
class MeshExportJob;
}  // namespace articula::editor

namespace articula::editor {

// The tiled panels (see Editor::layoutWindows).
inline constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoBackground;

enum class Panel { Poses, Muscles, Net, Info, Parts, Landmarks, Fit };  // the last 3: a character
enum class FileDialogMode {
    None,
    Open,
    SaveAs,
    ExportPng,
    ExportVideo,
    ExportJson,
    ExportCsv,
    ExportGltf,
    ExportObj,
    ExportCharacter,  // the character's own file with visemes (character_export_job.hpp)
    NewCharacter,     // a mesh to fit (fit_job.hpp)
    ExportCues,       // FileDialog::cueFormat, cueSet
    ImportCues,
    OpenAudio,
    OpenTake,
    SaveTake
};

struct FileDialog {
    FileDialogMode mode = FileDialogMode::None;
    std::string directory;  // listed directory (absolute)
    std::string path;       // the path field
    std::string error;      // the engine's message after a failed open/save
    struct Entry {
        std::string name;
        bool directory = false;
    };
    std::vector<Entry> entries;
    bool opening = false;                         // OpenPopup on the next frame
    CueFormat cueFormat = CueFormat::RhubarbTsv;  // ExportCues: which file
    MouthSet cueSet = MouthSet::Rhubarb;          // ExportCues: which shapes
    // An export onto an existing file asks first: the path waiting for Replace / Cancel, and
    // the one Replace was answered for (the next accept of that path writes it).
    std::string replaceAsked, replaceConfirmed;
    bool replaceOpening = false;
    std::string exportDirectory;  // where the last export went ("": none yet this session)
};

class Editor {
  public:
    // Needs the window's GL context current and ImGui initialised. Opens options.library
    // (a load error leaves a new library open and shows the error).
    Editor(GLFWwindow* window, EditorOptions options);
    ~Editor();
    Editor(const Editor&) = delete;
    Editor& operator=(const Editor&) = delete;

    void beforeFrame();     // between frames: font/scale rebuilds
    void frame(double dt);  // between ImGui::NewFrame and Render
    // After ImGui::Render, before its draw: the panels' background and the head, only inside
    // `clip` (framebuffer pixels, y down) when given.
    void renderScene(int fbWidth, int fbHeight, const DamageRect* clip = nullptr);
    // Once a frame, after ImGui::Render and before renderScene: where the viewport's image
    // will differ from what the window shows (framebuffer pixels, y down). The whole canvas
    // when anything but the face's surface and markers changed (camera, size, sampling, heat
    // map, net drawn, onion skin...); only where the surface or a marker moved when that is
    // all; nothing when the face stands still. What it returns is then taken as drawn.
    std::vector<DamageRect> viewportDamage();
    void afterFrame(double now);  // after the swap: ui-map, autosave
    bool animating() const;       // true while something moves without input (playback, jobs)
    void onCloseRequest();        // the window manager's close button / Ctrl+Q
    bool shouldExit() const { return exit_; }
    void setFrameTime(double ms);
    // Types `text` into the text field, speaks it and loops playback (--bench).
    void startDemo(const std::string& text);
    double uiScale() const { return scale_; }
    std::string tessellationInfo() const;

  private:
    // ---- app/layout.cpp, session/ (editor.cpp, documents.cpp, undo.cpp, autosave.cpp),
    // dialogs/modals.cpp
    void layoutWindows();
    // Esc while the mouse drags a widget: the drag is undone (its open undo group cancelled,
    // the camera or playhead put back) and the widget let go until the button is released.
    void cancelDragOnEscape();
    // The Place tool stays armed only for what was selected when it was armed: another
    // muscle, pose or net selection puts the viewport back to Orbit (once a frame, after the
    // panels, so the Add that selects its new muscle and arms the tool arms it for that one).
    void disarmPlaceOnSelection();
    void drawMenuBar();
    void drawStatusBar();
    void drawModals();
    void drawLibraryWindow();
    float libraryTabsWidth() const;  // the Library window's width that shows its tabs whole
    void drawInspectorWindow();
    void updateTitle();
    void newDocument();
    bool openDocument(const std::string& path);
    void adoptDocument(Document doc);
    void documentChanged();  // resets the selection and caches for doc_
    bool saveDocument();
    bool saveDocumentAs(const std::string& path);
    void afterSave(const std::string& previousPath);  // recovery, recent files, status
    // Runs `action` now when nothing would be lost, else asks (Save / Don't save / Cancel).
    void guardUnsaved(const std::string& what, std::function<void()> action);
    void autosave(double now);
    void saveSettings();
    void applyScale(double scale);
    void showError(const std::string& title, const std::string& message);
    void setStatus(const std::string& message);
    // An undo or redo's message: stale (not shown) once either document changes again.
    void setUndoStatus(const std::string& message);
    std::string statusShown() const;  // the message, or "" once stale
    nlohmann::json observableState() const;
    nlohmann::json takeState() const;  // the open take, for the ui-map

    // Editing through the document (errors go to the status line).
    bool push(std::unique_ptr<Command> command);
    // One continuous gesture (a slider drag) as one undo step: call right after the widget.
    void continuousEdit(const std::string& name, bool changed,
                        const std::function<std::unique_ptr<Command>()>& make);
    void undo();
    void redo();

    // ---- actions/
    void buildActions();  // menu by menu, in menu order
    void buildFileActions();
    void buildViewActions();
    void buildPoseActions();
    void buildPlaybackActions();
    void buildHelpActions();
    void drawMenus();  // from the action table
    void handleShortcuts();
    // A button for action `id` (label: its name), greyed out when the action cannot run (with
    // why, or its keys, as the tooltip); runs it when clicked. Returns whether it ran.
    // `width` > 0: the button's width in pixels (a label that changes keeps its neighbours in
    // place).
    bool actionButton(const char* id, const char* label = nullptr, bool small = false,
                      float width = 0.0f);
    void drawHelpWindow();  // every action with its keys (Help > Keys and actions…, F1)

    // ---- viewport/face.cpp
    void updateFace();
    void ensureScene();
    void ensureField();
    void rebuildTimeline();
    SpeechOptions speechOptions() const;  // the timeline's options, for the face and exports
    // The text field's phrase on the timeline; `play` starts playback from its start
    // (Speak plays only when settings_.speakPlays says so; Space always plays).
    void speak(bool play);
    // The sound of the spoken phrase and where it lies on the timeline (none: silent).
    struct PlaybackSound {
        std::shared_ptr<const AudioClip> clip;
        SoundSpan span;
    };
    std::optional<PlaybackSound> playbackSound() const;
    // Whether the espeak source can speak for this build and library (else why not).
    bool espeakUsable(std::string* whyNot = nullptr) const;
    void advancePlayback(double dt);  // the playhead, on the sound's clock or the frame clock
    const Pose* shownPose() const;    // the pose the viewport shows in Pose mode (A or B)
    const Pose* selectedPose() const;
    void selectPose(const std::string& key);
    void updateOverlay();
    std::vector<MuscleActivation> currentAmplitudes() const;  // per library muscle

    // ---- viewport/viewport.cpp
    void drawViewport();
    void handleViewportInput(ImVec2 min, ImVec2 max);
    render::ViewportRect viewportRect() const;  // the canvas, for the camera's maths
    Ray viewRay(ImVec2 mouse) const;
    std::optional<GridPosition> pickGrid(ImVec2 mouse) const;
    // inFront: the point is in front of the camera (not whether the surface hides it).
    ImVec2 project(const glm::dvec3& p, bool* inFront = nullptr) const;
    // Whether the surface hides world point p from the camera (as drawn, at its sampling).
    bool hiddenBySurface(const glm::dvec3& p) const;
    // Per control point: in front of the camera and not hidden by the surface (cached for
    // the current image: what clicks, box-select and the ui-map may pick).
    const std::vector<char>& controlPointsSeen() const;
    int nearestControlPoint(ImVec2 mouse, float radius) const;
    void updateMarkers();
    void frameFace();
    void drawHead(int x, int y, int w, int h, const int* scissor = nullptr);
    // The viewport's canvas in framebuffer pixels: left, top (y down), width, height.
    struct CanvasPixels {
        int x = 0, top = 0, w = 0, h = 0;
        bool shown = false;  // at least 2 x 2 (ImGui) pixels: something to draw into
    };
    CanvasPixels canvasPixels() const;
    // The tessellation for the viewport's size in pixels and the camera (at most
    // --tessellation; half that while dragging).
    render::Sampling viewSampling();

    // ---- panels/poses_panel.cpp
    void drawPosesList();
    void drawPoseInspector();
    void drawRecordPopup();

    // ---- panels/muscles_panel.cpp
    void drawMusclesList();
    void drawMuscleInspector();

    // ---- panels/library_panel.cpp
    void drawLibraryInfo();

    // ---- panels/control_net_panel.cpp
    void drawNetList();
    void drawNetInspector();
    void moveSelectedPoints(const glm::dvec3& worldDelta);
    void growSelection(bool alongRow);  // adds the neighbours in the rows (or columns)

    // ---- panels/timeline_panel.cpp
    void drawTimelineWindow();
    void drawTimelineCanvas();
    void drawSourceChoice();  // letters / espeak, next to Speak
    void drawCurves(ImVec2 min, ImVec2 max, double t0, double t1);  // seconds t0..t1 across
    // The timeline's wheel, Shift+wheel and middle-drag (timeline_view.hpp); keys zoom with
    // zoomTimeline (about the playhead).
    void zoomAndPanTimeline(bool hovered, float x0, float x1, double duration);
    void zoomTimeline(double factor);
    // The sound's waveform in [min, max] for timeline times [t0, t1] (xOf maps a time to x).
    void drawWaveform(ImVec2 min, ImVec2 max, double t0, double t1);

    // ---- panels/take_panel.cpp
    std::string takeVoice() const;  // the eSpeak voice a new take aligns with
    void adoptTake(Take take, std::shared_ptr<const AudioClip> recording, std::string path);
    void openAudio(const std::string& path);  // a new take of the recording (errors: a dialog)
    bool openTake(const std::string& path, std::string* error);
    bool saveTake(const std::string& path, std::string* error);
    bool pushTake(std::unique_ptr<TakeCommand> command);
    void alignTake();
    bool takeTimeline();  // the aligned take's timeline into playback_ (false: no alignment)
    void drawTakeBoundaries(ImVec2 min, ImVec2 max, const std::function<float(double)>& xOf,
                            double secondsPerPixel, bool activated, bool active, bool deactivated,
                            bool hovered);
    // The word row over the waveform band [min, max]: a word's start or end dragged.
    void drawTakeWords(ImVec2 min, ImVec2 max, const std::function<float(double)>& xOf,
                       double secondsPerPixel, bool activated, bool active, bool deactivated,
                       bool hovered);
    bool cancelTakeDrag();  // Esc: the boundary drag undone, no step left (false: none)
    // `action` now, or after asking Save / Don't save / Cancel when the take has unsaved edits.
    void guardUnsavedTake(const std::string& what, std::function<void()> action);
    void drawUnsavedTakeModal();
    // The take's autosave: while it has unsaved edits it is written every few seconds to a
    // recovery file of its own (recoveryDirectory()/takes/, its recording as an absolute
    // path); saving it, Don't save and a clean quit remove it; the next start offers it.
    std::string takeRecoveryPath() const;
    void autosaveTake(double now);
    void discardTakeRecovery();
    void findTakeRecovery();
    void drawTakeRecoveryModal();
    bool undoesTake() const;  // Undo / Redo act on the take (edited last) rather than the library
    bool redoesTake() const;

    // ---- session/character_files.cpp: the character (character_document.hpp)
    // Opens a character file: its library becomes the document, its mesh the viewport's face.
    // A mesh that moved or changed asks where it is (dialogs/character_mesh_dialog.cpp).
    bool openCharacter(const std::string& path, const std::string& meshPath = {});
    // The character file, atomically, with the document's library ("" or the error).
    std::string saveCharacterAs(const std::string& path);
    void closeCharacter();
    // The document's file is a character file but no character is open (restored autosaved
    // work): its mesh is opened under the document, so Save writes the character file again.
    void attachCharacterOfDocument();
    // The recovery file's character_setup (CharacterDocument::setupJson): the parts and
    // landmarks put back, and a character not fitted yet made again from its mesh.
    void restoreCharacterSetup(const std::string& setup);
    void drawFindMeshModal();  // dialogs/character_mesh_dialog.cpp
    // ---- viewport/viseme_strip.cpp
    void updateVisemeStrip();  // polls and starts the thumbnails' job
    void drawVisemeStrip();    // in the viewport window, above the canvas
    void clearVisemeStrip();   // its textures (the window's context current)
    // ---- viewport/character_view.cpp
    void drawCharacter(int w, int h);      // into the bound framebuffer and viewport
    bool characterTinted() const;          // the Parts step: each part in its role's colour
    void drawCharacterHeat(int w, int h);  // the Fit step: distances to the fitted surface
    // ---- panels/character_parts_panel.cpp: the Parts step
    void drawCharacterParts();
    // ---- panels/character_landmarks_panel.cpp: the Landmarks step (Re-detect)
    void drawCharacterLandmarks();
    // ---- panels/character_fit_panel.cpp: the Fit step (Refit, the heat map's worst region)
    void drawCharacterFit();
    // Fit (the first) or Refit: fitJob_ with the confirmed parts and landmarks; pollFitJob
    // pushes the result as one undo step and writes the character file.
    bool startCharacterFit();
    bool characterFittable(std::string* why) const;  // a skin part, a lip seam, a head height
    void frameWorstFitRegion();
    bool characterHeatShown() const {
        return character_ && character_->fitted() && panel_ == Panel::Fit;
    }
    // ---- viewport/character_landmarks_view.cpp: the landmarks and lip seam over the mesh
    bool characterLandmarksShown() const { return character_ && panel_ == Panel::Landmarks; }
    void drawLandmarkOverlay(ImDrawList* dl);
    // Per landmark, then per seam point (upper row, lower row): seen, not behind the skin.
    const std::vector<char>& landmarksSeen() const;
    bool beginLandmarkDrag(ImVec2 mouse);  // true: a landmark was grabbed (one undo group)
    void dragLandmark(ImVec2 mouse);       // snaps it to the rest skin under the mouse
    void endLandmarkDrag();                // retraces the seam into the same step
    std::optional<GridPosition> pickCharacterGrid(ImVec2 mouse) const;

    // ---- dialogs/character_export_dialog.cpp
    std::string characterExportExtension() const;  // the mesh's family: .vrm, .gltf or .glb
    float characterExportOptionsHeight() const;    // 0 unless exporting the character
    void drawCharacterExportOptions();
    bool exportCharacter(const std::string& path);  // starts characterJob_
    void pollCharacterExportJob();
    void drawCharacterExportProgress();

    // ---- dialogs/new_character_dialog.cpp
    // Reads the mesh and finds its parts and landmarks: a character not fitted yet becomes
    // the document (after the unsaved-changes question), on the Parts step.
    bool startFit(const std::string& meshPath);
    void pollCharacterRead();  // the read of startFit's mesh done: its Parts step opens
    void drawCharacterReadProgress();
    void pollFitJob();
    void drawFitProgress();

    // ---- dialogs/file_dialog.cpp
    // Exports open where the last successful one went (this session).
    void rememberExportDirectory(const std::string& written);
    void openFileDialog(FileDialogMode mode);
    void drawFileDialog();
    void listDirectory();
    void acceptFileDialog();
    // Why `path` must not be written by the dialog's mode ("" when it may): it is the open
    // library, the open take or its recording (an export, Save take, Save As).
    std::string refusedTarget(const std::string& path) const;
    void drawReplaceQuestion();  // "X exists. Replace it?" over the file dialog

    // ---- dialogs/export_dialogs.cpp
    // What the phrase's exports speak and carry (video_job.hpp): the open take when there is
    // one (its timing, its recording), else the spoken text. None, with why, when the take is
    // not aligned yet.
    std::optional<ExportPhrase> exportPhrase(std::string* whyNot) const;
    bool exportPng(const std::string& path);
    bool exportTrack(const std::string& path, bool csv);
    // The phrase's cues (cue_writer.hpp) in dialog_.cueFormat and dialog_.cueSet.
    bool exportCues(const std::string& path);
    // Reads the cue file (refused with its located error) and speaks it (dialogs/cue_dialogs.cpp).
    bool importCues(const std::string& path);
    bool exportVideo(const std::string& path);  // starts videoJob_
    void pollVideoJob();                        // reports a finished job
    void drawVideoProgress();                   // its progress bar and Cancel

    // ---- dialogs/mesh_export_dialog.cpp: glTF / OBJ
    void prepareMeshExport(FileDialogMode mode);  // the dialog's options when it opens
    float meshExportOptionsHeight() const;        // room the options take in the dialog
    void drawMeshExportOptions();
    bool exportMesh(const std::string& path);  // starts meshJob_
    void pollMeshExportJob();
    void drawMeshExportProgress();

    GLFWwindow* window_;
    EditorOptions options_;
    EditorSettings settings_;
    std::string settingsPath_;
    UiMap uiMap_;
    bool exit_ = false;
    ActionTable actions_;
    bool showHelp_ = false;

    Document doc_;
    std::uint64_t documentSerial_ = 0;  // changes when another document is adopted
    std::string title_;

    // Scale (HiDPI) and layout.
    double scale_ = 1.0;
    LayoutState layout_;

    // Each panel's own state (panel_state.hpp).
    PosesPanelState poses_;
    MusclesPanelState muscles_;
    GridState grid_;
    LibraryInfoState info_;
    ViewportState view_;
    CompareState compare_;
    PlaybackState playback_;
    TimelineDrag timelineDrag_;
    TimelineView timelineView_;  // the timeline's zoom and pan (view state, not undoable)
    TakeState take_;
    ModalState modals_;

    // Which inspector tab is shown.
    Panel panel_ = Panel::Poses;
    std::optional<Panel> panelRequest_;

    // The viewport's GPU scenes and what is derived from them.
    std::unique_ptr<render::HeadScene> scene_, compareScene_;
    // Bumped whenever what the scenes hold on the GPU changes (net, sampling, heat map,
    // markers): part of the view cache's key. structureVersion_ counts the changes that are
    // not only the shown surface or its markers moving (those the viewport can redraw where
    // they happened: viewportDamage).
    std::uint64_t sceneVersion_ = 0, structureVersion_ = 0;
    double viewDamage_ = 0.0;      // the share of the canvas the last frame drew again
    std::uint64_t viewDraws_ = 0;  // drawHead calls (whole or part): the ui-map's view_draws
    void sceneChanged() { ++sceneVersion_, ++structureVersion_; }
    void surfaceMoved() { ++sceneVersion_; }
    std::vector<render::Marker> markers_;
    std::vector<render::Marker> movedMarkers_;      // old and new places since viewportDamage
    std::vector<DamageRect> viewportDamageRects();  // viewportDamage's, before it is measured
    // Occlusion by the shown net's tessellation (per scene version), and the control points
    // seen (per scene version and eye).
    mutable Derived<SurfaceOcclusion, std::uint64_t> occlusion_;
    mutable Derived<std::vector<char>, std::uint64_t, float, float, float, std::size_t> seen_;
    // Everything the viewport's image depends on (viewportDamage): scene version, size in pixels,
    // camera (target, yaw, pitch, distance, field of view), UI scale, net drawn, heat map drawn,
    // onion skin drawn, tool.
    using ViewKey = std::tuple<std::uint64_t, int, int, float, float, float, float, float, float,
                               float, double, bool, bool, bool, int>;
    ViewCache viewCache_;
    ViewKey viewKey_{};              // this frame's (viewportDamage)
    DerivedKey<ViewKey> viewShown_;  // what the previous frame's viewport showed
    bool viewMoving_ = false;        // this frame's image differs from the last one's
    // What the window's canvas shows, but for the surface and markers (structureVersion_
    // instead of sceneVersion_) and with the canvas's place: while it stays, the window's
    // pixels need redrawing only where the face moved.
    using WindowViewKey = std::tuple<ViewKey, int, int>;
    DerivedKey<WindowViewKey> windowView_;
    DerivedKey<ViewKey> viewCached_;  // what viewCache_'s image shows
    bool viewCacheFailed_ = false;
    render::Sampling viewSampling_;  // what viewSampling() last chose

    // The face shown.
    std::vector<glm::dvec3> net_;  // displayed (deformed) net
    // What each piece of derived data was computed for (derived.hpp): the document (serial,
    // revision) and whatever else it depends on.
    std::vector<glm::dvec3> compareNet_;
    DerivedKey<std::tuple<std::uint64_t, std::uint64_t, std::string>> compareNetKey_;
    bool onionShown_ = false;  // the onion skin is drawn (a compare pose other than the shown)
    std::optional<BSplineSurface> surface_;  // of net_, for picking and markers
    // The shown net: document, revision, pose key (or the timeline) and playhead.
    DerivedKey<std::tuple<std::uint64_t, std::uint64_t, std::string, double>> netKey_;
    std::string netShows_;  // the pose key net_ shows (or the timeline's marker)
    std::unique_ptr<PoseField> field_;
    DerivedKey<std::tuple<std::uint64_t, std::uint64_t>> fieldKey_;
    std::unique_ptr<MouthMeter> meter_;
    DerivedKey<std::tuple<std::uint64_t, std::uint64_t>> meterKey_;
    MouthMetrics mouth_;
    std::vector<PoseWeight> state_;
    // The heat map: document, revision, muscle, sampling, the shown pose's σ override.
    DerivedKey<std::tuple<std::uint64_t, std::uint64_t, std::string, int, std::optional<double>>>
        overlayKey_;

    // The spoken text's timeline (playback_.timeline): text -> sounds -> timeline, redone
    // only for what changed, and the document (serial, revision) it was last rebuilt for.
    SpeechCache speech_;
    // ... and the take's revision (an aligned take's timeline follows its edits).
    DerivedKey<std::tuple<std::uint64_t, std::uint64_t, std::uint64_t>> timelineKey_;
    // Curves of the selected muscle as polylines in window pixels (α0, β0, r0 one after the
    // other), so playback redraws them without sampling: per document, revision, text, blend,
    // muscle, samples, duration, the view's seconds and canvas rectangle.
    struct CurvePolylines {
        std::vector<ImVec2> points;  // 3 * samples
        double peak = 1e-9;          // the largest |amplitude|, the scale of the plot
    };
    Derived<CurvePolylines, std::uint64_t, std::uint64_t, std::string, BlendMode, int, int, double,
            double, double, float, float, float, float>
        curve_;
    // The waveform under the timeline: the clip's block summary (per clip), and its columns
    // per clip, view range (seconds on the clip) and width in pixels, so scrubbing and
    // playback redraw cached columns. A clip's address is a sound key: the summary holds the
    // clip, so no other clip can take its address while it is cached. The last draw's cost,
    // for the ui-map (ms).
    Derived<WaveformSummary, const AudioClip*> waveSummary_;
    Derived<std::vector<WaveColumn>, const AudioClip*, double, double, int> waveColumns_;
    double waveDrawMs_ = 0.0;

    // Files, modals and messages.
    FileDialog dialog_;
    StatusLine status_;
    std::string openModal_;  // name of the open modal ("" = none), for the ui-map

    AutosaveState autosave_;  // the recovery file (panel_state.hpp)

    // Frame times (ms) for the status bar.
    std::vector<double> frameTimes_;
    std::size_t frameTimeNext_ = 0;
    double now_ = 0.0;

    std::unique_ptr<VideoJob> videoJob_;      // the video being exported
    MeshExportSettings meshExport_;           // the glTF / OBJ dialog's options
    std::unique_ptr<MeshExportJob> meshJob_;  // the glTF / OBJ being exported
    std::unique_ptr<AudioPlayer> audio_;      // sound out (silent without a device)

    // The open character (none: the built-in head is shown), its renderer (made on the first
    // draw, in the window's context), the pose it was last given, and the find-the-mesh
    // question (a moved or changed mesh).
    std::unique_ptr<CharacterDocument> character_;
    CharacterExportSettings characterExport_;           // the Export dialog's options
    std::unique_ptr<CharacterExportJob> characterJob_;  // the character being exported
    std::unique_ptr<FitJob> fitJob_;                    // File > New character from mesh
    std::unique_ptr<CharacterReadJob> readJob_;         // its mesh being read
    // The viseme strip: its thumbnails (GL textures), what they were made for (document serial,
    // revision), the job making the next ones.
    struct VisemeStripEntry {
        std::string name, poseKey;
        unsigned texture = 0;
    };
    std::vector<VisemeStripEntry> visemeStrip_;
    std::optional<std::tuple<std::uint64_t, std::uint64_t>> visemeStripFor_;
    std::unique_ptr<VisemeThumbnailsJob> visemeJob_;
    std::string visemeStripError_;
    std::unique_ptr<render::MeshRenderer> characterRenderer_;
    std::uint64_t characterDrawn_ = ~std::uint64_t(0);     // the pose revision uploaded
    std::uint64_t characterFitDrawn_ = ~std::uint64_t(0);  // the fit the renderers were made for
    MeshDamage characterDamage_;  // the posed character's part of viewportDamage
    std::vector<std::span<const std::uint32_t>> characterTriangles_;  // its parts' triangles
    bool characterSurface_ = false;  // View > Head surface over the character
    // The Parts step's tinted copy of the mesh, and the setup revision it shows.
    std::unique_ptr<render::MeshRenderer> characterTint_;
    std::uint64_t characterTintFor_ = ~std::uint64_t(0), characterTintKey_ = 0;
    std::unique_ptr<render::MeshRenderer> characterHeat_;  // the Fit step's heat map
    std::uint64_t characterHeatFor_ = ~std::uint64_t(0);   // the pose revision it shows
    // The document (serial, revision) a Refit started from: unchanged when it ends, the
    // refitted file holds all of it and reopens without asking.
    std::tuple<std::uint64_t, std::uint64_t> refitFrom_{~std::uint64_t(0), 0};
    std::tuple<std::uint64_t, std::uint64_t> readFrom_{~std::uint64_t(0),
                                                       0};  // the same, for readJob_
    mutable std::vector<char> landmarksSeen_;               // landmarksSeen(), for the key below
    mutable std::optional<std::tuple<float, float, float, float, float, float, float, float, float,
                                     float, float, std::uint64_t, std::uint64_t>>
        landmarksSeenFor_;
    struct FindMesh {
        std::optional<MeshProblem> problem;
        std::string path;  // the field
        std::string error;
        bool opening = false;
    } findMesh_;
};

}  // namespace articula::editor
