// Which face the viewport shows (the selected pose, its A/B partner, or the timeline at the
// playhead), and the caches behind it: tessellated scene, pose field, timeline, heat map.
#include <algorithm>
#include <cmath>

#include "articula/head/muscle_influence.hpp"
#include "articula/speech/frame_sampler.hpp"
#include "editor.hpp"

namespace articula::editor {
namespace {

bool sameLandmarks(const HeadModel& a, const HeadModel& b) {
    if (a.landmarks.size() != b.landmarks.size()) return false;
    for (std::size_t k = 0; k < a.landmarks.size(); ++k)
        if (a.landmarks[k].name != b.landmarks[k].name || a.landmarks[k].u != b.landmarks[k].u ||
            a.landmarks[k].v != b.landmarks[k].v)
            return false;
    return true;
}

constexpr const char* kTimelineKey = "\x01timeline";

}  // namespace

const Pose* Editor::selectedPose() const {
    return doc_.library().findPose(poses_.selected);
}

const Pose* Editor::shownPose() const {
    if (compare_ == CompareMode::AB && poses_.showB)
        if (const Pose* b = doc_.library().findPose(poses_.compareKey)) return b;
    return selectedPose();
}

void Editor::selectPose(const std::string& key) {
    poses_.selected = key;
    source_ = FaceSource::Pose;
    playing_ = false;
    poses_.showB = false;
}

void Editor::ensureScene() {
    const HeadModel& head = doc_.library().head;
    const bool stale =
        !scene_ || !(scene_->head().spec == head.spec) || !sameLandmarks(scene_->head(), head);
    if (stale) {
        scene_ = std::make_unique<render::HeadScene>(head, options_.samplesU, options_.samplesV);
        compareScene_.reset();
        coarse_ = false;
        overlayKey_.reset();
        netKey_.reset();
        markers_.clear();
        ++sceneVersion_;
    }
    // The sampling the viewport needs (viewport.cpp: from its size in pixels, coarser while
    // a drag changes the face every frame).
    coarse_ = dragging_;
    const render::Sampling want = viewSampling();
    const Tessellator& t = scene_->tessellator();
    if (t.su() != want.su || t.sv() != want.sv) {
        scene_->setSampling(want.su, want.sv);
        if (compareScene_) compareScene_->setSampling(want.su, want.sv);
        // The heat map's buffer has one weight per vertex of the old sampling: drop it (a
        // draw must never read past its end); updateOverlay() makes a new one if shown.
        scene_->renderer().setOverlay({});
        overlayKey_.reset();
        ++sceneVersion_;
    }
}

void Editor::ensureField() {
    // A library the field refuses is not tried again until it changes.
    if (!fieldKey_.update({documentSerial_, doc_.revision()})) return;
    try {
        field_ = std::make_unique<PoseField>(doc_.library());
    } catch (const std::exception& e) {
        field_.reset();
        setStatus(e.what());
    }
}

SpeechOptions Editor::speechOptions() const {
    SpeechOptions o;
    o.blend = blend_;
    // Lenient by choice, unlike the CLI: a typed or pasted text with ill-formed bytes is still
    // spoken (the bytes replaced and reported in the status line) instead of refused.
    o.lenient = true;
    return o;
}

void Editor::rebuildTimeline() {
    timelineRevision_ = doc_.revision();
    curve_.reset();
    if (spokenText_.empty()) {
        speech_.clear();
        timeline_.reset();
        return;
    }
    try {
        // A muscle edit (a sigma drag: a new revision every frame) changes neither the sounds
        // nor the timeline: the cache then does nothing and the face is re-sampled from the
        // new PoseField only.
        const SpeechCache::Rebuilt rebuilt =
            speech_.update(spokenText_, doc_.library(), speechOptions());
        if (rebuilt == SpeechCache::Rebuilt::Nothing && timeline_) return;
        const Speech& speech = *speech_.speech();
        textReports_.clear();
        for (const TextReport& r : speech.reports) textReports_.push_back(r.message);
        timeline_.emplace(speech.timeline);
        playhead_ = std::clamp(playhead_, 0.0, timeline_->duration());
    } catch (const std::exception& e) {
        timeline_.reset();
        setStatus(e.what());
    }
}

void Editor::speak() {
    spokenText_ = text_;
    playhead_ = 0.0;
    rebuildTimeline();
    if (!timeline_) return;
    source_ = FaceSource::Timeline;
    playing_ = true;
    if (!textReports_.empty())
        setStatus(std::to_string(textReports_.size()) +
                  " characters have no pose: " + textReports_.front());
    else
        setStatus("Speaking " + std::to_string(timeline_->sounds().size()) + " sounds, " +
                  std::to_string(timeline_->duration()).substr(0, 4) + " s");
}

std::vector<MuscleActivation> Editor::currentAmplitudes() const {
    if (!field_) return {};
    if (source_ == FaceSource::Timeline && timeline_) return field_->amplitudes(state_);
    const int pose = doc_.library().poseIndex(shownPose() ? shownPose()->key : "");
    if (pose < 0) return std::vector<MuscleActivation>(doc_.library().muscles.size());
    const PoseWeight mix[] = {{pose, 1.0}};
    return field_->amplitudes(mix);
}

void Editor::updateFace() {
    // A slider or viewport drag in progress (an open undo group with the mouse held).
    dragging_ = doc_.inGroup() && ImGui::IsMouseDragging(ImGuiMouseButton_Left);
    // Selections that an undo (or another document) left pointing past the end.
    const PoseLibrary& current = doc_.library();
    if (selectedMuscle_ >= int(current.muscles.size()))
        selectedMuscle_ = int(current.muscles.size()) - 1;
    const int points = current.head.spec.nu * current.head.spec.nv;
    while (!grid_.selected.empty() && *grid_.selected.rbegin() >= points)
        grid_.selected.erase(std::prev(grid_.selected.end()));
    ensureScene();
    if (!spokenText_.empty() && timelineRevision_ != doc_.revision()) rebuildTimeline();
    const PoseLibrary& lib = doc_.library();
    const std::uint64_t rev = doc_.revision();

    bool changed = false;
    if (source_ == FaceSource::Timeline && timeline_) {
        ensureField();
        if (field_ && netKey_.update({documentSerial_, rev, kTimelineKey, playhead_})) {
            // The engine's frame recipe (frame_sampler.hpp); the mouth is measured below on
            // the net the viewport draws anyway.
            SamplerOptions netOnly;
            netOnly.amplitudes = netOnly.landmarks = false;
            netOnly.net = true;
            FrameSampler sampler(*timeline_, *field_, netOnly);
            sampler.sample(playhead_);
            state_.assign(sampler.state().begin(), sampler.state().end());
            net_.assign(sampler.net().begin(), sampler.net().end());
            netShows_ = kTimelineKey;
            changed = true;
        }
    } else {
        source_ = FaceSource::Pose;
        const Pose* pose = shownPose();
        const std::string key = pose ? pose->key : std::string();
        if (netKey_.update({documentSerial_, rev, key, 0.0})) {
            try {
                net_ = pose ? deformedNet(lib, *pose) : toCartesian(lib.head.rest);
            } catch (const std::exception& e) {
                net_ = toCartesian(lib.head.rest);
                setStatus(e.what());
            }
            netShows_ = key;
            changed = true;
        }
    }
    if (changed) {
        scene_->setNet(net_);
        ++sceneVersion_;
        try {
            surface_.emplace(lib.head.spec, net_);
        } catch (const std::exception&) {
            surface_.reset();
        }
        if (meterKey_.update({documentSerial_, rev})) {
            try {
                meter_ = std::make_unique<MouthMeter>(lib.head);
            } catch (const std::exception&) {
                meter_.reset();
            }
        }
        mouth_ = meter_ ? meter_->measure(net_) : MouthMetrics{};
    }

    // The onion skin: the compare pose, translucent over the shown face.
    const Pose* ghost = compare_ == CompareMode::Onion ? lib.findPose(poses_.compareKey) : nullptr;
    onionShown_ = ghost && ghost->key != netShows_;
    if (onionShown_) {
        if (!compareScene_) {
            compareScene_ = std::make_unique<render::HeadScene>(
                lib.head, scene_->tessellator().su(), scene_->tessellator().sv());
            compareNetKey_.reset();
        }
        if (compareNetKey_.update({documentSerial_, rev, ghost->key})) {
            try {
                compareNet_ = deformedNet(lib, *ghost);
            } catch (const std::exception&) {
                compareNet_ = toCartesian(lib.head.rest);
            }
            compareScene_->setNet(compareNet_);
            ++sceneVersion_;
        }
    } else {
        compareNetKey_.reset();
    }
    updateOverlay();
}

void Editor::updateOverlay() {
    const PoseLibrary& lib = doc_.library();
    if (!showHeat_ || selectedMuscle_ < 0 || selectedMuscle_ >= int(lib.muscles.size())) {
        if (!overlayKey_.empty()) {
            scene_->renderer().setOverlay({});
            ++sceneVersion_;
        }
        overlayKey_.reset();
        return;
    }
    // The shown pose's sigma override of the muscle (a twin's comes from its source).
    std::optional<double> sigma;
    const Muscle& m = lib.muscles[selectedMuscle_];
    const std::string& owner = m.mirrorOf.empty() ? m.name : m.mirrorOf;
    if (const Pose* p = shownPose(); p && source_ == FaceSource::Pose)
        if (auto it = p->muscles.find(owner); it != p->muscles.end()) sigma = it->second.sigma;
    if (!overlayKey_.update(
            {documentSerial_, doc_.revision(), m.name, scene_->tessellator().su(), sigma}))
        return;
    try {
        scene_->renderer().setOverlay(
            muscleSurfaceInfluence(lib, selectedMuscle_, scene_->tessellator(), sigma));
        ++sceneVersion_;
    } catch (const std::exception& e) {
        setStatus(e.what());
    }
}

}  // namespace articula::editor
