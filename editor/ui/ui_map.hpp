#pragma once
// --ui-map FILE: the editor keeps FILE updated with where every labelled widget is, so test
// tools (xdotool, scripts) can click and type by name. The file is rewritten atomically a few
// times a second with the widgets of the last complete frame:
//
//   {"format": "articula-ui-map", "version": 1, "frame": 812, "time": 13.52,
//    "window": {"width": 1280, "height": 720, "title": "• ru.json — articula"},
//    "widgets": {
//      "Library/Poses/pose list/а": {"label": "а", "kind": "selectable", "window": "Library",
//                                    "rect": [12, 140, 280, 20], "visible": true,
//                                    "value": false, "active": false},
//      ...},
//    "state": {...}}                       (the editor's observable state: see editor.cpp)
//
// Keys are ID paths: the window name (a popup's or modal's own name for what it holds, e.g.
// "Unsaved changes/Cancel", "file dialog/##path"), then every ID scope, then the widget's ID
// (the label, or the part after "###"). Combo items follow their combo ("Timeline/Blend/hold");
// the timeline's segments and segment ends are "Timeline/segment <k>" and "Timeline/end <k>",
// and in grid mode the visible control points "Viewport/control point <index>". Rects are [x, y, w,
// h] in window (client) pixels, the coordinates `xdotool mousemove --window` takes. "visible" is
// false for widgets scrolled or clipped out of view. "value" is the widget's current value where it
// has one (slider numbers, text, checkbox and selection state; an action's button
// {"enabled": bool, "action": id}). "active" is true while the widget
// is being used: a slider dragged, a text field holding the keyboard. "missing_glyphs" (only
// where there are any) lists the label's characters the font atlas has no glyph for: ImGui
// draws them as its fallback glyph ("?").
#include <nlohmann/json.hpp>
#include <string>

namespace articula::editor {

class UiMap {
  public:
    explicit UiMap(std::string path = {}) : path_(std::move(path)) {}
    bool enabled() const { return !path_.empty(); }
    const std::string& path() const { return path_; }

    // Starts collecting a new frame (the previous one stays the one written until then).
    void beginFrame();
    void add(const std::string& id, const std::string& label, const char* kind,
             const std::string& window, float x, float y, float w, float h, bool visible,
             nlohmann::json value = nullptr, bool active = false,
             const std::string& missingGlyphs = {});
    void setState(nlohmann::json state) { state_ = std::move(state); }
    // Ends the frame; writes the file when at least `interval` seconds passed since the last
    // write (or force). Write failures are returned as a message ("" = fine or not due).
    std::string endFrame(double now, int width, int height, const std::string& title,
                         bool force = false, double interval = 0.2);

  private:
    std::string path_;
    nlohmann::json widgets_ = nlohmann::json::object();
    nlohmann::json state_ = nlohmann::json::object();
    unsigned long long frame_ = 0;
    double lastWrite_ = -1e9;
};

// The map the widget helpers record into (null: nothing is recorded).
UiMap* currentUiMap();
void setCurrentUiMap(UiMap* map);

}  // namespace articula::editor
