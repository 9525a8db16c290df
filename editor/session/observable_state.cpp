// What the ui-map reports of the editor's state, for the GUI tests and for scripts.
#include <imgui.h>

#include "articula/library/pose_coverage.hpp"
#include "audio/audio_player.hpp"
#include "present/frame_stats.hpp"
#include "session/editor.hpp"

namespace articula::editor {
namespace {

// The parts' roles and the landmarks as the Parts and Landmarks steps left them.
nlohmann::json rolesOf(const CharacterSetup& setup) {
    nlohmann::json roles = nlohmann::json::array();
    for (const auto role : setup.roles) roles.push_back(std::string(character::partRoleName(role)));
    return roles;
}

nlohmann::json landmarksOf(const CharacterSetup& setup) {
    nlohmann::json points = nlohmann::json::object();
    for (const auto& [name, p] : character::namedLandmarks(setup.landmarks))
        points[name] = {p.x, p.y, p.z};
    points["seam"] = setup.landmarks.seamUpper.size();
    return points;
}

}  // namespace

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
    json character = nullptr;
    if (character_) {
        character = {
            {"path", character_->path()},
            {"mesh", character_->meshPath()},
            {"fitted", character_->fitted()},
            {"step", panel_ == Panel::Parts       ? "parts"
                     : panel_ == Panel::Landmarks ? "landmarks"
                     : panel_ == Panel::Fit       ? "fit"
                                                  : ""},
            {"detect_error", character_->detectError()},
            {"parts", character_->scene().mesh->primitives.size()},
            {"vertices", character_->scene().mesh->vertexCount()},
            {"posed", character_->poseRevision()},
            {"surface", characterSurface_},
            {"roles", rolesOf(character_->setup())},
            {"tinted", characterTinted()},
            {"landmarks", landmarksOf(character_->setup())},
            {"landmarks_shown", characterLandmarksShown()},
            {"heat_shown", characterHeatShown()},
            {"fit",
             {{"mean", character_->file().figures.meanPercent},
              {"p95", character_->file().figures.p95Percent},
              {"max", character_->file().figures.maxPercent}}},
            {"camera_target",
             {view_.camera.target.x, view_.camera.target.y, view_.camera.target.z}},
            {"visemes", visemeStrip_.size()},
            {"visemes_current",
             visemeStripFor_ == std::make_tuple(documentSerial_, doc_.revision()) && !visemeJob_}};
    }
    return {
        {"title", title_},
        {"character", character},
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
        {"speak_plays", settings_.speakPlays},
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
        {"jobs", (videoJob_ ? 1 : 0) + (meshJob_ ? 1 : 0) + (characterJob_ ? 1 : 0) +
                     (fitJob_ ? 1 : 0) + (readJob_ ? 1 : 0)},
        {"scale", scale_},
        {"tessellation", tessellationInfo()},
        {"view_draws", viewDraws_},
        {"view_damage", viewDamage_},
        {"frame_ms", {{"p50", ft.p50}, {"p95", ft.p95}, {"max", ft.max}}}};
}

}  // namespace articula::editor
