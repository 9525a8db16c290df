// The editor's action table (actions.hpp): every command with its name, shortcut, check and
// effect; and the menus, shortcuts, buttons and Help window drawn from it.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "articula/editing/library_commands.hpp"
#include "audio_player.hpp"
#include "editor.hpp"
#include "widgets.hpp"

namespace articula::editor {
namespace {

Shortcut key(int code, const char* label, bool repeats = false) {
    Shortcut s;
    s.key = code;
    s.label = label;
    s.repeats = repeats;
    return s;
}

Shortcut ctrl(int code, const char* label, bool shift = false, bool whileTyping = false) {
    Shortcut s = key(code, label);
    s.ctrl = true;
    s.shift = shift;
    s.whileTyping = whileTyping;
    return s;
}

Shortcut repeating(Shortcut s) {
    s.repeats = true;
    return s;
}

std::string fileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

}  // namespace

void Editor::buildActions() {
    ActionTable& t = actions_;
    auto hasPose = [this] { return selectedPose() != nullptr; };
    auto hasMuscle = [this] {
        return muscles_.selected >= 0 && muscles_.selected < int(doc_.library().muscles.size());
    };
    auto muscleName = [this] { return doc_.library().muscles[muscles_.selected].name; };

    // ---- File
    t.add({.id = "file.new",
           .name = "New",
           .menu = "File",
           .shortcuts = {ctrl(GLFW_KEY_N, "Ctrl+N", false, true)},
           .run = [this] { guardUnsaved("creating a new library", [this] { newDocument(); }); },
           .help = "Start a new library (asks to save unsaved changes)"});
    t.add({.id = "file.open",
           .name = "Open…",
           .menu = "File",
           .shortcuts = {ctrl(GLFW_KEY_O, "Ctrl+O", false, true)},
           .run = [this] { openFileDialog(FileDialogMode::Open); },
           .help = "Open a pose library"});
    t.add({.id = "file.recent",
           .name = "Open Recent",
           .menu = "File",
           .enabled = [this] { return !settings_.recentFiles.empty(); },
           .submenu =
               [this] {
                   const std::vector<std::string> recent = settings_.recentFiles;
                   for (const std::string& path : recent)
                       if (ui::menuItem(path.c_str()))
                           guardUnsaved("opening " + fileName(path), [this, path] {
                               if (!openDocument(path)) {
                                   settings_.removeRecentFile(path);
                                   saveSettings();
                               }
                           });
               },
           .help = "The libraries opened last"});
    t.add({.id = "file.save",
           .name = "Save",
           .menu = "File",
           .shortcuts = {ctrl(GLFW_KEY_S, "Ctrl+S", false, true)},
           .run = [this] { saveDocument(); },
           .help = "Save the library (an untitled one asks where)"});
    t.add({.id = "file.saveAs",
           .name = "Save As…",
           .menu = "File",
           .shortcuts = {ctrl(GLFW_KEY_S, "Ctrl+Shift+S", true, true)},
           .run = [this] { openFileDialog(FileDialogMode::SaveAs); },
           .help = "Save the library under another name"});
    t.add({.id = "file.importCues",
           .name = "Import cues…",
           .menu = "File",
           .run = [this] { openFileDialog(FileDialogMode::ImportCues); },
           .help = "Speak a lip-sync cue file (Rhubarb TSV/JSON/XML, Moho .dat, Papagayo .pgo, "
                   "START END KEY lines): its times and shapes go on the timeline"});
    // A take: a recording with its transcript and alignment (take_panel.cpp).
    auto hasTake = [this] { return take_.take.has_value(); };
    t.add({.id = "file.openAudio",
           .name = "Open audio…",
           .menu = "File",
           .run =
               [this] {
                   guardUnsavedTake("opening a recording",
                                    [this] { openFileDialog(FileDialogMode::OpenAudio); });
               },
           .separatorBefore = true,
           .help = "A recording as a new take of the text field's phrase (asks to save the "
                   "open take's unsaved edits)"});
    t.add({.id = "file.openTake",
           .name = "Open take…",
           .menu = "File",
           .run =
               [this] {
                   guardUnsavedTake("opening another take",
                                    [this] { openFileDialog(FileDialogMode::OpenTake); });
               },
           .help = "Open a *.take.json (asks to save the open take's unsaved edits)"});
    t.add({.id = "file.saveTake",
           .name = "Save take",
           .menu = "File",
           .enabled = hasTake,
           .run =
               [this] {
                   std::string error;
                   if (take_.path.empty())
                       openFileDialog(FileDialogMode::SaveTake);
                   else if (!saveTake(take_.path, &error))
                       showError("Cannot save the take", error);
               },
           .why = [] { return std::string("No take is open (File › Open audio…)."); },
           .help = "Save the take (a new one asks where)"});
    t.add({.id = "file.saveTakeAs",
           .name = "Save take as…",
           .menu = "File",
           .enabled = hasTake,
           .run = [this] { openFileDialog(FileDialogMode::SaveTake); },
           .why = [] { return std::string("No take is open (File › Open audio…)."); },
           .help = "Save the take under another name"});
    t.add({.id = "file.closeTake",
           .name = "Close take",
           .menu = "File",
           .enabled = [this] { return take_.take && !take_.history.isDirty(); },
           .run =
               [this] {
                   audio_->stop();
                   const std::uint64_t revision = take_.revision + 1;  // keys stay unique
                   take_ = TakeState();
                   take_.revision = revision;
                   playback_.playing = false;
                   playback_.spokenText = playback_.text;
                   rebuildTimeline();
               },
           .why =
               [this] {
                   return std::string(take_.take ? "The take has unsaved edits: Save take first."
                                                 : "No take is open.");
               },
           .help = "Close the take; the library stays open"});
    t.add({.id = "file.quit",
           .name = "Quit",
           .menu = "File",
           .shortcuts = {ctrl(GLFW_KEY_Q, "Ctrl+Q", false, true)},
           .run = [this] { onCloseRequest(); },
           .separatorBefore = true,
           .help = "Quit (asks to save the library's and the take's unsaved changes)"});

    // ---- Edit
    t.add({.id = "edit.undo",
           .name = "Undo",
           .menu = "Edit",
           .shortcuts = {repeating(ctrl(GLFW_KEY_Z, "Ctrl+Z"))},
           .enabled =
               [this] {
                   return (undoesTake() || doc_.canUndo()) && !doc_.inGroup() &&
                          !take_.history.inGroup();
               },
           .run = [this] { undo(); },
           .label =
               [this] {
                   if (undoesTake()) return "Undo " + take_.history.undoName();
                   return doc_.canUndo() ? "Undo " + doc_.undoName() : std::string("Undo");
               },
           .help = "Undo the last change (the menu says which)"});
    t.add({.id = "edit.redo",
           .name = "Redo",
           .menu = "Edit",
           .shortcuts = {repeating(ctrl(GLFW_KEY_Z, "Ctrl+Shift+Z", true)),
                         repeating(ctrl(GLFW_KEY_Y, "Ctrl+Y"))},
           .enabled =
               [this] {
                   return (redoesTake() || doc_.canRedo()) && !doc_.inGroup() &&
                          !take_.history.inGroup();
               },
           .run = [this] { redo(); },
           .label =
               [this] {
                   if (redoesTake()) return "Redo " + take_.history.redoName();
                   return doc_.canRedo() ? "Redo " + doc_.redoName() : std::string("Redo");
               },
           .help = "Redo what was undone"});

    // ---- View
    auto preset = [this](render::ViewPreset v) {
        return [this, v] { view_.camera = render::Camera::preset(v); };
    };
    t.add({.id = "view.front",
           .name = "Front",
           .menu = "View",
           .run = preset(render::ViewPreset::Front),
           .help = "Look at the face from the front"});
    t.add({.id = "view.threeQuarter",
           .name = "Three-quarter",
           .menu = "View",
           .run = preset(render::ViewPreset::ThreeQuarter),
           .help = "Look from the head's left, a little above"});
    t.add({.id = "view.side",
           .name = "Side",
           .menu = "View",
           .run = preset(render::ViewPreset::Side),
           .help = "Look from the head's left side"});
    t.add({.id = "view.frame",
           .name = "Frame the face",
           .menu = "View",
           .shortcuts = {key(GLFW_KEY_F, "F")},
           .run = [this] { frameFace(); },
           .help = "Fit the face in the viewport"});
    auto toggle = [](bool* flag) { return [flag] { *flag = !*flag; }; };
    auto state = [](const bool* flag) { return [flag] { return *flag; }; };
    t.add({.id = "view.net",
           .name = "Control net",
           .menu = "View",
           .run = toggle(&view_.showNet),
           .checked = state(&view_.showNet),
           .separatorBefore = true,
           .help = "Show the control net"});
    t.add({.id = "view.markers",
           .name = "Markers",
           .menu = "View",
           .run = toggle(&view_.showMarkers),
           .checked = state(&view_.showMarkers),
           .help = "Show the muscle centres (yellow selected, cyan muscles, magenta twins)"});
    t.add({.id = "view.heat",
           .name = "Heat map",
           .menu = "View",
           .run = toggle(&view_.showHeat),
           .checked = state(&view_.showHeat),
           .help = "Paint the selected muscle's influence on the surface"});
    t.add({.id = "view.scale",
           .name = "UI scale",
           .menu = "View",
           .submenu =
               [this] {
                   for (double s : {0.75, 1.0, 1.25, 1.5, 2.0, 2.5, 3.0}) {
                       char label[16];
                       std::snprintf(label, sizeof label, "%.0f%%", s * 100);
                       if (ui::menuItem(label, nullptr, std::abs(scale_ - s) < 1e-6)) {
                           layout_.pendingScale = s;
                           settings_.uiScale = s;
                       }
                   }
                   if (ui::menuItem("Follow the monitor", nullptr, settings_.uiScale == 0.0)) {
                       float sx = 1, sy = 1;
                       glfwGetWindowContentScale(window_, &sx, &sy);
                       settings_.uiScale = 0.0;
                       layout_.pendingScale =
                           std::clamp(double(std::max(sx, sy)), kMinUiScale, kMaxUiScale);
                   }
               },
           .separatorBefore = true,
           .help = "The size of the whole interface (remembered)"});
    t.add({.id = "view.resetLayout",
           .name = "Reset layout",
           .menu = "View",
           .run = [this] { layout_.reset = true; },
           .help = "Put the panels back to their first sizes"});

    // ---- Pose (the Poses tab's buttons)
    t.add({.id = "pose.new",
           .name = "New pose…",
           .menu = "Pose",
           .run = [this] { poses_.newPrompt.open(""); },
           .help = "Add a pose under any key (a letter, a phoneme, a name)"});
    t.add({.id = "pose.rename",
           .name = "Rename pose…",
           .menu = "Pose",
           .enabled = hasPose,
           .run = [this] { poses_.renamePrompt.open(poses_.selected); },
           .help = "Give the selected pose another key"});
    t.add({.id = "pose.delete",
           .name = "Delete pose",
           .menu = "Pose",
           .enabled = hasPose,
           .run =
               [this] {
                   const int index = doc_.library().poseIndex(poses_.selected);
                   if (push(makeDeletePose(poses_.selected))) {
                       const PoseLibrary& after = doc_.library();
                       if (!after.poses.empty())
                           selectPose(after
                                          .poses[std::min<std::size_t>(std::max(0, index - 1),
                                                                       after.poses.size() - 1)]
                                          .key);
                   }
               },
           .help = "Delete the selected pose"});
    t.add({.id = "pose.copy",
           .name = "Copy pose",
           .menu = "Pose",
           .enabled = hasPose,
           .run =
               [this] {
                   const Pose* sel = selectedPose();
                   poses_.clipboard = sel->muscles;
                   poses_.clipboardFrom = sel->key;
                   setStatus("Copied pose " + sel->key);
               },
           .separatorBefore = true,
           .help = "Copy the selected pose's muscle amplitudes"});
    t.add({.id = "pose.paste",
           .name = "Paste pose",
           .menu = "Pose",
           .enabled = [this] { return selectedPose() && poses_.clipboard.has_value(); },
           .run =
               [this] {
                   if (push(makePastePose(poses_.selected, *poses_.clipboard)))
                       setStatus("Pasted pose " + poses_.clipboardFrom + " onto " +
                                 poses_.selected);
               },
           .help = "Paste the copied amplitudes onto the selected pose"});
    t.add({.id = "pose.record",
           .name = "Record face as…",
           .menu = "Pose",
           .run =
               [this] {
                   poses_.recordKey = poses_.selected;
                   if (view_.source == FaceSource::Timeline && playback_.timeline) {
                       const TimedSound& s =
                           playback_.timeline
                               ->sounds()[playback_.timeline->soundAt(playback_.playhead)];
                       if (s.sound.kind == Sound::Kind::Letter) poses_.recordKey = s.sound.key;
                   }
                   poses_.recordOpening = true;
               },
           .separatorBefore = true,
           .help = "Assign the face as it stands (mid-playback too) to a letter; asks before "
                   "replacing a pose"});

    // ---- Muscle (the Muscles tab's buttons)
    t.add({.id = "muscle.add",
           .name = "Add muscle",
           .menu = "Muscle",
           .run =
               [this] {
                   const PoseLibrary& lib = doc_.library();
                   Muscle m;
                   m.name = uniqueMuscleName(lib, "muscle");
                   m.centerI = lib.head.midlineColumn();
                   m.centerJ = (lib.head.spec.nv - 1) / 2.0;
                   m.sigma = 1.5;
                   if (push(makeAddMuscle(m))) {
                       muscles_.selected = int(doc_.library().muscles.size()) - 1;
                       view_.tool = Tool::PlaceMuscle;
                       setStatus("Click the face to place " + m.name);
                   }
               },
           .help = "Add a muscle and arm the Place tool"});
    t.add({.id = "muscle.duplicate",
           .name = "Duplicate muscle",
           .menu = "Muscle",
           .enabled = hasMuscle,
           .run =
               [this, muscleName] {
                   const std::string name = muscleName();
                   if (push(makeDuplicateMuscle(name,
                                                uniqueMuscleName(doc_.library(), name + ".copy"))))
                       ++muscles_.selected;
               },
           .help = "Copy the selected muscle"});
    auto twinOf = [this, muscleName] {
        return uniqueMuscleName(doc_.library(), mirrorMuscleName(muscleName()));
    };
    t.add({.id = "muscle.mirror",
           .name = "Mirror muscle",
           .menu = "Muscle",
           .enabled =
               [this, hasMuscle, muscleName, twinOf] {
                   return hasMuscle() && doc_.canRun(*makeCreateMirror(muscleName(), twinOf()));
               },
           .run =
               [this, muscleName, twinOf] {
                   if (push(makeCreateMirror(muscleName(), twinOf()))) ++muscles_.selected;
               },
           .why =
               [this, hasMuscle, muscleName, twinOf] {
                   std::string why;
                   if (hasMuscle()) doc_.canRun(*makeCreateMirror(muscleName(), twinOf()), &why);
                   return why;
               },
           .help = "Create the selected muscle's twin on the other side (linked)"});
    t.add({.id = "muscle.rename",
           .name = "Rename muscle…",
           .menu = "Muscle",
           .enabled = hasMuscle,
           .run = [this, muscleName] { muscles_.renamePrompt.open(muscleName()); },
           .help = "Rename the selected muscle"});
    t.add({.id = "muscle.delete",
           .name = "Delete muscle",
           .menu = "Muscle",
           .enabled = hasMuscle,
           .run =
               [this, muscleName] {
                   if (push(makeDeleteMuscle(muscleName())))
                       muscles_.selected =
                           std::min(muscles_.selected, int(doc_.library().muscles.size()) - 1);
               },
           .help = "Delete the selected muscle"});

    // ---- Grid (the Net tab's buttons)
    auto hasPoints = [this] { return !grid_.selected.empty(); };
    t.add({.id = "grid.selectNone",
           .name = "Select no control point",
           .menu = "Grid",
           .enabled = hasPoints,
           .run = [this] { grid_.selected.clear(); },
           .help = "Clear grid mode's selection"});
    t.add({.id = "grid.growRow",
           .name = "Grow the selection along rows",
           .menu = "Grid",
           .enabled = hasPoints,
           .run = [this] { growSelection(true); },
           .help = "Add each selected point's neighbours in its row (around the head)"});
    t.add({.id = "grid.growColumn",
           .name = "Grow the selection along columns",
           .menu = "Grid",
           .enabled = hasPoints,
           .run = [this] { growSelection(false); },
           .help = "Add each selected point's neighbours above and below"});

    // ---- Playback
    auto hasTimeline = [this] { return playback_.timeline.has_value(); };
    t.add(
        {.id = "play.speak",
         .name = "Speak",
         .menu = "Playback",
         .run = [this] { speak(); },
         .help = "Build the timeline of the text field's phrase and play it (Enter in the field)"});
    t.add({.id = "play.toggle",
           .name = "Play / pause",
           .menu = "Playback",
           .shortcuts = {key(GLFW_KEY_SPACE, "Space")},
           .run =
               [this] {
                   if (!playback_.timeline ||
                       (playback_.cueFile.empty() && playback_.spokenText != playback_.text)) {
                       speak();
                       return;
                   }
                   if (!playback_.playing && playback_.playhead >= playback_.timeline->duration())
                       playback_.playhead = 0.0;
                   playback_.playing = !playback_.playing;
                   view_.source = FaceSource::Timeline;
               },
           .help = "Play or pause the phrase (speaks it first when the text changed)"});
    t.add({.id = "take.align",
           .name = "Align",
           .menu = "Playback",
           .enabled = [this] { return take_.take && take_.recording && !take_.history.inGroup(); },
           .run = [this] { alignTake(); },
           .why = [] { return std::string("Open a recording first (File › Open audio…)."); },
           .label =
               [this] {
                   if (take_.take && take_.take->alignment &&
                       playback_.text != take_.take->transcript)
                       return std::string("Re-align the edited transcript");
                   return take_.take && !take_.take->corrections.empty()
                              ? std::string("Re-align around fixes")
                              : std::string("Align");
               },
           .help = "Align the take's transcript to its recording (through the boundaries "
                   "dragged by hand)"});
    auto step = [this](double dir) {
        const double frameStep = 1.0 / 30.0;
        playback_.playing = false;
        view_.source = FaceSource::Timeline;
        playback_.playhead =
            std::clamp(std::round(playback_.playhead / frameStep + dir) * frameStep, 0.0,
                       playback_.timeline->duration());
    };
    t.add({.id = "play.back",
           .name = "Step back a frame",
           .menu = "Playback",
           .shortcuts = {key(GLFW_KEY_LEFT, "←", true)},
           .enabled = hasTimeline,
           .run = [step] { step(-1.0); },
           .separatorBefore = true,
           .help = "Move the playhead back 1/30 s"});
    t.add({.id = "play.forward",
           .name = "Step forward a frame",
           .menu = "Playback",
           .shortcuts = {key(GLFW_KEY_RIGHT, "→", true)},
           .enabled = hasTimeline,
           .run = [step] { step(1.0); },
           .help = "Move the playhead on 1/30 s"});
    t.add({.id = "play.start",
           .name = "Go to the start",
           .menu = "Playback",
           .shortcuts = {key(GLFW_KEY_HOME, "Home")},
           .run = [this] { playback_.playhead = 0.0; },
           .help = "The playhead to the start"});
    t.add({.id = "play.end",
           .name = "Go to the end",
           .menu = "Playback",
           .shortcuts = {key(GLFW_KEY_END, "End")},
           .enabled = hasTimeline,
           .run = [this] { playback_.playhead = playback_.timeline->duration(); },
           .help = "The playhead to the end"});

    // ---- Export
    t.add({.id = "export.png",
           .name = "PNG of the view…",
           .menu = "Export",
           .run = [this] { openFileDialog(FileDialogMode::ExportPng); },
           .help = "Write the viewport's image"});
    t.add({.id = "export.video",
           .name = "Video of the phrase…",
           .menu = "Export",
           .enabled = [this] { return !videoJob_; },
           .run = [this] { openFileDialog(FileDialogMode::ExportVideo); },
           .why = [] { return std::string("A video is being exported."); },
           .help = "Render the phrase to a video (H.264), with a progress bar and Cancel"});
    t.add({.id = "export.json",
           .name = "Track (JSON)…",
           .menu = "Export",
           .run = [this] { openFileDialog(FileDialogMode::ExportJson); },
           .help = "The phrase's parameter track, as `articula say` writes it"});
    t.add({.id = "export.csv",
           .name = "Track (CSV)…",
           .menu = "Export",
           .run = [this] { openFileDialog(FileDialogMode::ExportCsv); },
           .help = "The same track as CSV"});
    t.add({.id = "export.gltf",
           .name = "glTF of the phrase…",
           .menu = "Export",
           .enabled = [this] { return !meshJob_; },
           .run = [this] { openFileDialog(FileDialogMode::ExportGltf); },
           .why = [] { return std::string("A mesh is being exported."); },
           .help = "The head, a morph target per pose and the phrase's animation (glb or "
                   "gltf, docs/GLTF.md), with a progress bar and Cancel"});
    t.add({.id = "export.obj",
           .name = "OBJ of the face…",
           .menu = "Export",
           .enabled = [this] { return !meshJob_; },
           .run = [this] { openFileDialog(FileDialogMode::ExportObj); },
           .why = [] { return std::string("A mesh is being exported."); },
           .help = "The head at a pose or at a time of the phrase, with normals and UVs"});
    for (CueFormat format : {CueFormat::MohoDat, CueFormat::RhubarbTsv, CueFormat::RhubarbJson,
                             CueFormat::RhubarbXml}) {
        static const char* const names[] = {"Cues: Moho switch data (.dat)…", "Cues: Rhubarb TSV…",
                                            "Cues: Rhubarb JSON…", "Cues: Rhubarb XML…"};
        t.add({.id = "export." + std::string(cueFormatName(format)),
               .name = names[int(format)],
               .menu = "Export",
               .run =
                   [this, format] {
                       dialog_.cueFormat = format;
                       openFileDialog(FileDialogMode::ExportCues);
                   },
               .help = "The phrase's mouth shapes for Moho, OpenToonz and Rhubarb users' "
                       "tools (Rhubarb A-H X or the Oculus visemes, through the library's cue "
                       "map; docs/CUES.md)"});
    }

    // ---- Help
    t.add({.id = "help.keys",
           .name = "Keys and actions…",
           .menu = "Help",
           .shortcuts = {key(GLFW_KEY_F1, "F1")},
           .run = [this] { showHelp_ = !showHelp_; },
           .checked = state(&showHelp_),
           .help = "This list"});
}

void Editor::drawMenus() {
    ui::Scope scope("Menu");
    for (const std::string& menu : actions_.menus()) {
        if (!ui::beginMenu(menu.c_str())) continue;
        bool first = true;
        for (const Action* a : actions_.inMenu(menu)) {
            if (a->separatorBefore && !first) ImGui::Separator();
            first = false;
            const bool can = a->canRun();
            if (a->submenu) {
                if (ui::beginMenu(a->name.c_str(), can)) {
                    a->submenu();
                    ui::endMenu();
                }
                continue;
            }
            // The ID is the fixed name: a changing label ("Undo Change …") keeps its place.
            const std::string label = a->shownName() + "###" + a->name;
            const std::string keys = a->shortcuts.empty() ? "" : a->shortcuts.front().label;
            if (ui::menuItem(label.c_str(), keys.empty() ? nullptr : keys.c_str(),
                             a->checked && a->checked(), can) &&
                can)
                a->run();
            if (!can && a->why && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
                ImGui::SetTooltip("%s", a->why().c_str());
        }
        ui::endMenu();
    }
}

void Editor::handleShortcuts() {
    if (!openModal_.empty()) return;
    const ImGuiIO& io = ImGui::GetIO();
    // The focused text field has the keys (and its own undo), but for the file commands.
    const bool typing = io.WantTextInput;
    for (const Action& a : actions_.all())
        for (const Shortcut& s : a.shortcuts) {
            if (s.empty() || !ImGui::IsKeyPressed(s.key, s.repeats)) continue;
            if (actions_.forKey(s.key, io.KeyCtrl, io.KeyShift, typing) != &a) continue;
            if (a.run && a.canRun()) a.run();
        }
}

bool Editor::actionButton(const char* id, const char* label, bool small, float width) {
    const Action& a = actions_.get(id);
    const bool can = a.canRun();
    ImGui::BeginDisabled(!can);
    const std::string text = label ? label : a.name.c_str();
    const bool pressed =
        small ? ImGui::SmallButton(text.c_str()) : ImGui::Button(text.c_str(), {width, 0.0f});
    // In the ui-map with its action and whether it can run (what greys it out).
    ui::record(text.c_str(), "button", {{"enabled", can}, {"action", a.id}});
    ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) {
        const std::string why = !can && a.why ? a.why() : "";
        const std::string keys = a.shortcutText();
        if (!why.empty())
            ImGui::SetTooltip("%s", why.c_str());
        else if (!keys.empty())
            ImGui::SetTooltip("%s (%s)", a.name.c_str(), keys.c_str());
    }
    if (pressed && can && a.run) a.run();
    return pressed && can;
}

void Editor::drawHelpWindow() {
    if (!showHelp_) return;
    const float s = float(scale_);
    // Most of the window: the table lists every action of every menu, one line each where the
    // width allows (a small window wrapped the help and hid the Edit menu's rows).
    const ImVec2 view = ImGui::GetMainViewport()->Size;
    ImGui::SetNextWindowSize({std::min(1000 * s, 0.9f * view.x), std::max(520 * s, 0.85f * view.y)},
                             ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_FirstUseEver,
                            {0.5f, 0.5f});
    if (ui::begin("Help", &showHelp_)) {
        ImGui::TextDisabled(
            "Viewport: drag orbit · right/middle drag (Shift+Alt+drag) pan · "
            "wheel zoom · Esc cancels a drag");
        if (ImGui::BeginTable("actions", 3,
                              ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
            ImGui::TableSetupColumn("Action");
            ImGui::TableSetupColumn("Keys");
            ImGui::TableSetupColumn("What it does");
            ImGui::TableHeadersRow();
            for (const std::string& menu : actions_.menus())
                for (const Action* a : actions_.inMenu(menu)) {
                    ImGui::TableNextRow();
                    ImGui::TableNextColumn();
                    ImGui::Text("%s › %s", menu.c_str(), a->name.c_str());
                    ImGui::TableNextColumn();
                    ImGui::TextUnformatted(a->shortcutText().c_str());
                    ui::record(("keys of " + a->id).c_str(), "text", a->shortcutText());
                    ImGui::TableNextColumn();
                    ImGui::TextWrapped("%s", a->help.empty() ? a->name.c_str() : a->help.c_str());
                }
            ImGui::EndTable();
        }
        // Whether the phrase is heard, and why not (said once in the status line too).
        ImGui::TextDisabled("Sound: %s", audio_->description().c_str());
        ui::record("sound", "text", audio_->description());
    }
    ui::end();
}

}  // namespace articula::editor
