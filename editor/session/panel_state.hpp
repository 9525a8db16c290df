#pragma once
// The editor's state by panel: what each panel (and the frame around them) remembers between
// frames that is not the document. The Editor holds one of each; drawing code reads and sets
// them, the document changes only through commands.
#include <imgui.h>

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "articula/align/take.hpp"
#include "articula/align/take_commands.hpp"
#include "articula/editing/recovery.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/render/camera.hpp"
#include "articula/speech/timeline.hpp"
#include "audio/playback_clock.hpp"
#include "settings/editor_options.hpp"
#include "ui/name_prompt.hpp"

namespace articula::editor {

enum class FaceSource { Pose, Timeline };  // what the viewport shows
enum class CompareMode { Off, AB, Onion };
enum class Tool { Orbit, PlaceMuscle, Grid };

// The tiles' sizes and the UI scale waiting to be applied (editor.cpp).
struct LayoutState {
    std::optional<double> pendingScale;  // applied between frames (fonts are rebuilt)
    bool reset = false;                  // back to the first sizes
    bool first = true;                   // the first frame takes the saved layout's sizes
    float leftW = 0.0f, rightW = 0.0f, timelineH = 0.0f;  // tile sizes (pixels)
};

// The Poses tab and its inspector (poses_panel.cpp).
struct PosesPanelState {
    std::string selected = kRestPoseKey;                               // the selected pose's key
    std::optional<std::map<std::string, MuscleActivation>> clipboard;  // Copy
    std::string clipboardFrom;    // whose amplitudes the clipboard holds
    std::string recordKey;        // Record face as…: the letter
    bool recordOpening = false;   // open the Record popup on the next frame
    std::string recordReplacing;  // the existing pose the Record popup asks to replace
    std::string scrollTo;         // a pose to scroll the list to when it is next drawn
    NamePrompt newPrompt{"New pose", "Key (a letter, a phoneme or a name):", "Key", "Add"};
    NamePrompt renamePrompt{"Rename pose", "", "New key", "Rename"};
};

// The Muscles tab (muscles_panel.cpp).
struct MusclesPanelState {
    int selected = -1;  // the selected muscle's index (-1: none)
    NamePrompt renamePrompt{"Rename muscle", "", "New name", "Rename"};
};

// The Net tab: grid mode's selection (control_net_panel.cpp, viewport.cpp).
struct GridState {
    std::set<int> selected;  // control point indices
    bool symmetric = true;   // edits move each point's mirror partner too
    // The offsets the inspector applies to a multiple selection.
    double dAlpha = 0.0, dBeta = 0.0, dR = 0.0;
};

// The Info tab (library_panel.cpp): the alias being typed.
struct LibraryInfoState {
    std::string aliasLetter, aliasPose;
};

// A mouse gesture in the viewport (viewport.cpp).
struct ViewportGesture {
    enum class Kind { None, Orbit, Pan, PlaceCentre, BoxSelect, MovePoints, MoveLandmark };
    Kind kind = Kind::None;
    ImVec2 start{0, 0};
    render::Camera camera;               // the camera when it began (Esc puts it back)
    std::map<int, Spherical> moveStart;  // rest points at the start of a move
    glm::dvec3 moveAnchor{};             // picked world point the move follows
    double moveDepth = 0.0;              // the anchor's view depth
    std::string landmark;                // MoveLandmark: its name (namedLandmarks)
};

// The viewport (viewport.cpp): how it looks at the head, what it overlays, the tool the
// mouse uses there, and the gesture under way.
struct ViewportState {
    render::Camera camera = render::Camera::preset(render::ViewPreset::Front);
    FaceSource source = FaceSource::Pose;                        // a pose or the timeline
    bool showNet = false, showMarkers = true, showHeat = false;  // View > Net / Markers / Heat
    Tool tool = Tool::Orbit;
    // While the Place tool is armed: what was selected when it was (the muscle, the pose, the
    // net points); selecting anything else disarms it (Editor::disarmPlaceOnSelection).
    std::optional<std::tuple<int, std::string, std::set<int>>> placeArmedWith;
    ImVec2 canvasMin{0, 0}, canvasMax{0, 0};  // the canvas (ImGui coordinates)
    bool dragging = false;                    // a drag that coarsens the tessellation
    bool coarse = false;                      // the tessellation is coarsened this frame
    ViewportGesture gesture;                  // the mouse gesture in the viewport
};

// Comparing the shown pose with another (poses_panel.cpp, viewport.cpp, face.cpp).
struct CompareState {
    CompareMode mode = CompareMode::Off;
    std::string key;     // the pose compared with (A/B, onion)
    bool showB = false;  // A/B: the compare pose is shown
};

// The text spoken and its playback (timeline_panel.cpp, face.cpp).
struct PlaybackState {
    std::string text = kDemoPhrase;  // the text field
    std::string spokenText;          // what Speak last took from it ("" = nothing spoken)
    // File > Import cues: the cue file whose bytes spokenText then holds (its times and shapes
    // drive the face, docs/CUES.md); "" when the text field was spoken. Not part of the
    // document, as the typed phrase is not.
    std::string cueFile;
    // The spoken text's timeline (rebuilt when the library changes; none when it failed).
    std::optional<Timeline> timeline;
    std::vector<std::string> textReports;  // characters (or phonemes) without a pose
    std::size_t unmappedPhonemes = 0;      // of textReports: eSpeak phonemes the map lacks
    std::size_t unspokenNumbers = 0;       // of textReports: numbers the letters cannot say
    std::string firstNumberReport;         // the first of those, "" when none
    // Where the sounds come from: the letter rules or eSpeak NG (the library's sound_source
    // when a library is opened; the Source combo next to Speak).
    SoundSourceKind source = SoundSourceKind::LetterRules;
    std::shared_ptr<const AudioClip> audio;  // the spoken phrase's sound (espeak), or none
    double playhead = 0.0;                   // seconds
    bool playing = false, loop = false;
    float speed = 1.0f;
    BlendMode blend = BlendMode::Linear;
    // While playing: the sound's clock or the frame clock (editor.cpp's frame()).
    PlaybackClock clock;
    bool onSound = false;     // the playhead followed the sound in the last frame
    bool toldSilent = false;  // the status line said once that there is no audio device
};

// A drag on the timeline canvas (timeline_panel.cpp).
struct TimelineDrag {
    // A segment end being dragged. The time scale and the sound's duration are taken when the
    // drag starts, so the end follows the mouse and holding still changes nothing (the
    // timeline's length changes under the drag when the letter occurs more than once).
    struct Retime {
        int sound = -1;                // whose end (-1: none)
        float mouseX = 0.0f;           // where the drag started
        double secondsPerPixel = 0.0;  // the canvas's scale then
        double canvasDuration = 0.0;   // the time the canvas spans during the drag
        double startDuration = 0.0;    // the sound's duration then
        double asked = -1.0;           // the last duration pushed
    };
    Retime retime;
    bool scrubbing = false;
    double scrubStart = 0.0;  // the playhead when the scrub began (Esc goes back to it)
    bool panning = false;     // a middle-button drag moving the view (timeline_view.hpp)
    float panX = 0.0f;        // the pointer's x at the last frame of that drag
};

// The open take (take_panel.cpp): a recording, its transcript and alignment, a document of
// its own with its own undo history, beside the library.
struct TakeState {
    std::optional<Take> take;                    // none: no recording open
    std::string path;                            // its *.take.json ("" = not saved yet)
    TakeHistory history;                         // the take's undo (one drag = one step)
    std::shared_ptr<const AudioClip> recording;  // the take's recording, read
    std::uint64_t revision = 0;                  // bumped on every change (derived keys)
    bool lastEdited = false;  // the take was edited after the library: Undo undoes it first
    // A boundary dragged on the waveform (a phoneme's) or on the word row over it (a word's):
    // the scale and the time are taken when it starts.
    struct Drag {
        int phoneme = -1;  // -1: none
        int word = -1;     // -1: none
        bool active() const { return phoneme >= 0 || word >= 0; }
        BoundaryCorrection::Edge edge = BoundaryCorrection::Edge::Start;
        float mouseX = 0.0f;
        double secondsPerPixel = 0.0, startTime = 0.0, asked = -1.0;
    };
    Drag drag;
};

// The status bar's message (editor.cpp): shown for a while after it was set.
struct StatusLine {
    std::string message;
    double time = 0.0;  // when it was set (glfwGetTime)
    // An Undid / Redid message describes the documents as they were then (document serial,
    // library revision, take revision): once they change it is stale and no longer shown.
    std::optional<std::tuple<std::uint64_t, std::uint64_t, std::uint64_t>> describes;
};

// Autosave (editor.cpp). `revision` is not a cache but the record of a side effect: the
// revision the recovery file on disk holds (none: this document has no recovery file since it
// was opened, saved or discarded), so an unchanged revision is not written again and a
// recovery file is removed only when one was written.
struct AutosaveState {
    static constexpr double kSeconds = 3.0;  // at most one write per this many seconds
    double lastWrite = 0.0;                  // when it last tried to write (glfwGetTime)
    std::optional<std::uint64_t> revision;
    // The revision "Don't save" was answered for: its changes are given up, so autosave must
    // not write them back (while the next question, the take's, is open); an edit after a
    // Cancel makes a new revision and autosave goes on.
    std::optional<std::uint64_t> givenUp;
    // The take's recovery file (take_panel.cpp): when it was last tried, the take revision it
    // holds, the take revision Don't save gave up.
    double takeLastWrite = 0.0;
    std::optional<std::uint64_t> takeRevision, takeGivenUp;
};

// The modals of the frame (editor.cpp): unsaved changes, recovery, errors.
struct ModalState {
    std::function<void()> pendingAction;  // what waits for the unsaved-changes answer
    std::string pendingWhat;              // "quitting"
    bool confirmOpening = false;
    bool takeConfirmOpening = false;   // the take's own prompt (take_panel.cpp)
    bool runPendingAfterSave = false;  // Save As of an untitled library, then the action
    std::optional<RecoveryFile> recovery;
    bool recoveryOpening = false;
    std::string takeRecovery;  // a take's recovery file found at start ("": none)
    bool takeRecoveryOpening = false;
    std::string errorTitle, errorMessage;
    bool errorOpening = false;
};

}  // namespace articula::editor
