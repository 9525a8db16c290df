// The Playback and Export menus' actions.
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

void Editor::buildPlaybackActions() {
    ActionTable& t = actions_;
    // ---- Playback
    auto hasTimeline = [this] { return playback_.timeline.has_value(); };
    t.add({.id = "play.speak",
           .name = "Speak",
           .menu = "Playback",
           .run = [this] { speak(settings_.speakPlays); },
           .help = "Build the timeline of the text field's phrase (Enter in the field); it plays "
                   "too when Speak starts playback is on"});
    t.add({.id = "play.speakPlays",
           .name = "Speak starts playback",
           .menu = "Playback",
           .run =
               [this] {
                   settings_.speakPlays = !settings_.speakPlays;
                   saveSettings();  // a choice of the user's: kept at once, not only at quit
               },
           .checked = [this] { return settings_.speakPlays; },
           .help = "Whether Speak (and Enter in the text field) also plays the phrase (off: it "
                   "builds the timeline, Space plays it; remembered)"});
    t.add({.id = "play.toggle",
           .name = "Play / pause",
           .menu = "Playback",
           .shortcuts = {key(GLFW_KEY_SPACE, "Space")},
           .run =
               [this] {
                   if (!playback_.timeline ||
                       (playback_.cueFile.empty() && playback_.spokenText != playback_.text)) {
                       speak(true);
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
    t.add({.id = "export.character",
           .name = "Character with visemes…",
           .menu = "Export",
           .enabled = [this] { return character_ && character_->fitted() && !characterJob_; },
           .run = [this] { openFileDialog(FileDialogMode::ExportCharacter); },
           .why =
               [this] {
                   if (character_ && !character_->fitted())
                       return std::string("The character is not fitted yet (the Fit tab).");
                   return std::string(character_ ? "The character is being exported."
                                                 : "No character is open (open a character "
                                                   "file, articula character fit's output).");
               },
           .help = "The character's own file with viseme morph targets (Oculus, VRChat, poses, "
                   "ARKit mouth) and optionally the phrase's animation, as articula export "
                   "--character writes it; a progress bar and Cancel"});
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
}

}  // namespace articula::editor
