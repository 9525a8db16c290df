// The Pose, Muscle and Grid actions (the Poses, Muscles and Net tabs' buttons).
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

void Editor::buildPoseActions() {
    ActionTable& t = actions_;
    auto hasPose = [this] { return selectedPose() != nullptr; };
    auto hasMuscle = [this] {
        return muscles_.selected >= 0 && muscles_.selected < int(doc_.library().muscles.size());
    };
    auto muscleName = [this] { return doc_.library().muscles[muscles_.selected].name; };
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
}

}  // namespace articula::editor
