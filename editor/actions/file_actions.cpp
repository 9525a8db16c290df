// The File and Edit menus' actions: libraries, takes, recordings, cue files; undo and redo.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "actions/action_builders.hpp"
#include "articula/editing/library_commands.hpp"
#include "audio/audio_player.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

namespace {

std::string fileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

}  // namespace

void Editor::buildFileActions() {
    ActionTable& t = actions_;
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
           .help = "Open a pose library or a character file"});
    t.add({.id = "file.newCharacter",
           .name = "New character from mesh…",
           .menu = "File",
           .enabled = [this] { return !fitJob_ && !readJob_; },
           .run = [this] { openFileDialog(FileDialogMode::NewCharacter); },
           .why = [] { return std::string("A fit is running."); },
           .help = "Read your mesh (glTF / GLB / VRM, OBJ, FBX, DAE) and find its parts and "
                   "landmarks, as articula character fit does; confirm or change them in the "
                   "Parts and Landmarks steps, then Fit (a worker thread with progress and "
                   "Cancel; one undo step)"});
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
}

}  // namespace articula::editor
