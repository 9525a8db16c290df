#pragma once
// What the editor remembers between runs: recent files, window placement, the last library,
// the UI scale and ImGui's window layout. Plain data and JSON; saved atomically.
//
// Where: editorSettingsPath() =
//   $ARTICULA_CONFIG_DIR/editor.json            when ARTICULA_CONFIG_DIR is set and non-empty
//                                               (tests point it at a temporary directory),
//   $XDG_CONFIG_HOME/articula/editor.json       when XDG_CONFIG_HOME is an absolute path,
//   $HOME/.config/articula/editor.json          otherwise.
//
// The file is the editor's own, not a shared artefact, so loading is forgiving: a missing
// file gives the defaults silently; an unreadable or malformed file, or a field of the wrong
// type or out of range, gives the default for what is wrong plus a warning naming the file
// and the place, read with the pose libraries' strict JSON reader (io/json_reader.hpp):
//   editor.json: /ui_scale: must be 0 (automatic) or a number in [0.5, 4], got 9
//   editor.json: /window/width: must be in 1..1048576, got -5
//   editor.json:1:15: syntax error: unexpected end of input; expected '[', '{', or a
//   literal; using the default settings
// Unknown fields are ignored (a newer editor may have written them).
#include <cstddef>
#include <string>
#include <vector>

namespace articula {

inline constexpr int kEditorSettingsVersion = 1;
inline constexpr std::size_t kMaxRecentFiles = 10;
inline constexpr double kMinUiScale = 0.5;
inline constexpr double kMaxUiScale = 4.0;

struct WindowPlacement {
    int x = 0, y = 0;                // top-left corner in screen coordinates (used when positioned)
    bool positioned = false;         // false: let the window manager place the window
    int width = 1280, height = 720;  // >= 1
    bool maximized = false;
};

struct EditorSettings {
    std::vector<std::string> recentFiles;  // absolute paths, most recent first, unique, <= 10
    WindowPlacement window;
    std::string lastLibrary;  // the library open at the last quit ("" = none / untitled)
    double uiScale = 0.0;     // 0 = follow the monitor's content scale; else [0.5, 4]
    std::string imguiLayout;  // ImGui's .ini text (SaveIniSettingsToMemory), "" = default
    bool speakPlays = false;  // Speak also starts playback (Playback › Speak starts playback)

    // Puts path (made absolute and normalised) first, removing an earlier entry of the same
    // file and dropping the oldest beyond kMaxRecentFiles. An empty path is ignored.
    void addRecentFile(const std::string& path);
    // Removes path (e.g. a recent file that no longer opens).
    void removeRecentFile(const std::string& path);
};

struct EditorSettingsLoad {
    EditorSettings settings;
    std::vector<std::string> warnings;  // "<file>: <pointer>: <what is wrong>" (or <file>:<l>:<c>:)
};

// Throws std::runtime_error when no directory can be found (see above).
std::string editorSettingsPath();

// Never throws for file contents (see above).
EditorSettingsLoad loadEditorSettings(const std::string& path);
// Parses settings JSON text; displayName is what warnings are reported under.
EditorSettingsLoad parseEditorSettings(const std::string& json, const std::string& displayName);
// Deterministic JSON text (fixed key order, 2-space indentation).
std::string serializeEditorSettings(const EditorSettings& settings);
// Writes atomically, creating the directory. Throws std::runtime_error naming the file.
void saveEditorSettings(const EditorSettings& settings, const std::string& path);

}  // namespace articula
