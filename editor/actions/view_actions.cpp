// The View and Help menus' actions: camera presets, overlays, the timeline's zoom, the Help
// window.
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

void Editor::buildViewActions() {
    ActionTable& t = actions_;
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
    t.add({.id = "view.headSurface",
           .name = "Head surface over the character",
           .menu = "View",
           .enabled = [this] { return character_ != nullptr; },
           .run = toggle(&characterSurface_),
           .why = [] { return std::string("No character is open (File > Open a character file)"); },
           .checked = state(&characterSurface_),
           .help = "Draw the fitted B-spline surface translucent over the character's mesh "
                   "(the heat map is painted on it)"});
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

    // The timeline's zoom (docs/EDITOR.md, "Zoom and pan"): Audacity's Ctrl+F fits, + and -
    // (either row) zoom about the playhead; the wheel zooms about the cursor.
    auto hasTimeline = [this] { return playback_.timeline.has_value(); };
    Shortcut plus = key(GLFW_KEY_EQUAL, "+", true);
    plus.shift = true;  // + is Shift+= on most layouts; = alone zooms too
    t.add({.id = "timeline.fit",
           .name = "Fit the timeline",
           .menu = "View",
           .shortcuts = {ctrl(GLFW_KEY_F, "Ctrl+F")},
           .enabled = hasTimeline,
           .run = [this] { timelineView_.fit(); },
           .separatorBefore = true,
           .help = "Show the whole timeline (undoes its zoom)"});
    t.add({.id = "timeline.zoomIn",
           .name = "Zoom the timeline in",
           .menu = "View",
           .shortcuts = {plus, key(GLFW_KEY_EQUAL, "=", true),
                         key(GLFW_KEY_KP_ADD, "Keypad +", true)},
           .enabled = hasTimeline,
           .run = [this] { zoomTimeline(2.0); },
           .help = "Twice the detail, about the playhead (the wheel: about the cursor)"});
    t.add(
        {.id = "timeline.zoomOut",
         .name = "Zoom the timeline out",
         .menu = "View",
         .shortcuts = {key(GLFW_KEY_MINUS, "-", true), key(GLFW_KEY_KP_SUBTRACT, "Keypad -", true)},
         .enabled = hasTimeline,
         .run = [this] { zoomTimeline(0.5); },
         .help = "Half the detail (out to the whole timeline)"});
}

void Editor::buildHelpActions() {
    ActionTable& t = actions_;
    // ---- Help
    t.add({.id = "help.keys",
           .name = "Keys and actions…",
           .menu = "Help",
           .shortcuts = {key(GLFW_KEY_F1, "F1")},
           .run = [this] { showHelp_ = !showHelp_; },
           .checked = state(&showHelp_),
           .help = "This list"});
}

}  // namespace articula::editor
