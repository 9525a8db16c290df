// Which face the viewport shows (the selected pose, its A/B partner, or the timeline at the
// playhead), and the caches behind it: tessellated scene, pose field, timeline, heat map.
#include <algorithm>
#include <cmath>

#include "articula/head/muscle_influence.hpp"
#include "articula/speech/frame_sampler.hpp"
#include "articula/voice/espeak_synth.hpp"
#include "audio/audio_player.hpp"
#include "session/editor.hpp"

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

// "1 phoneme", "3 characters", "" for none.
std::string count(std::size_t n, const char* what) {
    if (n == 0) return "";
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

const Pose* Editor::selectedPose() const {
    return doc_.library().findPose(poses_.selected);
}

const Pose* Editor::shownPose() const {
    if (compare_.mode == CompareMode::AB && compare_.showB)
        if (const Pose* b = doc_.library().findPose(compare_.key)) return b;
    return selectedPose();
}

void Editor::selectPose(const std::string& key) {
    poses_.selected = key;
    view_.source = FaceSource::Pose;
    playback_.playing = false;
    compare_.showB = false;
}

void Editor::ensureScene() {
    const HeadModel& head = doc_.library().head;
    const bool stale =
        !scene_ || !(scene_->head().spec == head.spec) || !sameLandmarks(scene_->head(), head);
    if (stale) {
        scene_ = std::make_unique<render::HeadScene>(head, options_.samplesU, options_.samplesV);
        compareScene_.reset();
        view_.coarse = false;
        overlayKey_.reset();
        netKey_.reset();
        markers_.clear();
        sceneChanged();
    }
    // The sampling the viewport needs (viewport.cpp: from its size in pixels, coarser while
    // a drag changes the face every frame).
    view_.coarse = view_.dragging;
    const render::Sampling want = viewSampling();
    const Tessellator& t = scene_->tessellator();
    if (t.su() != want.su || t.sv() != want.sv) {
        scene_->setSampling(want.su, want.sv);
        if (compareScene_) compareScene_->setSampling(want.su, want.sv);
        // The heat map's buffer has one weight per vertex of the old sampling: drop it (a
        // draw must never read past its end); updateOverlay() makes a new one if shown.
        scene_->renderer().setOverlay({});
        overlayKey_.reset();
        sceneChanged();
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
    o.blend = playback_.blend;
    // Lenient by choice, unlike the CLI: a typed or pasted text with ill-formed bytes is still
    // spoken (the bytes replaced and reported in the status line) instead of refused.
    o.lenient = true;
    o.source = playback_.source;
    if (!playback_.cueFile.empty()) {  // an imported cue file: its times, no padding
        o.source = SoundSourceKind::Cues;
        o.restPadding = 0.0;
    }
    return o;
}

void Editor::rebuildTimeline() {
    timelineKey_.update({documentSerial_, doc_.revision(), take_.revision});
    curve_.reset();
    try {
        if (takeTimeline()) {
            playback_.playhead =
                std::clamp(playback_.playhead, 0.0, playback_.timeline->duration());
            return;
        }
    } catch (const std::exception& e) {
        playback_.timeline.reset();
        setStatus(e.what());
        return;
    }
    if (playback_.spokenText.empty()) {
        speech_.clear();
        playback_.timeline.reset();
        return;
    }
    try {
        // A muscle edit (a sigma drag: a new revision every frame) changes neither the sounds
        // nor the timeline: the cache then does nothing and the face is re-sampled from the
        // new PoseField only.
        const SpeechCache::Rebuilt rebuilt =
            speech_.update(playback_.spokenText, doc_.library(), speechOptions());
        if (rebuilt == SpeechCache::Rebuilt::Nothing && playback_.timeline) return;
        const Speech& speech = *speech_.speech();
        playback_.textReports.clear();
        playback_.unmappedPhonemes = 0;
        playback_.unspokenNumbers = 0;
        playback_.firstNumberReport.clear();
        for (const TextReport& r : speech.reports) {
            playback_.textReports.push_back(placedMessage(r));
            playback_.unmappedPhonemes += r.kind == TextReport::Kind::UnmappedPhoneme;
            if (r.kind == TextReport::Kind::Number && playback_.unspokenNumbers++ == 0)
                playback_.firstNumberReport = playback_.textReports.back();
        }
        // New sounds: a new clip (on the timeline's clock, so its span is the timeline). What
        // was playing stops; the clock starts it again from the playhead.
        audio_->stop();
        playback_.clock.reset();
        if (speech.audio)
            playback_.audio = std::make_shared<const AudioClip>(*speech.audio);
        else
            playback_.audio.reset();
        playback_.timeline.emplace(speech.timeline);
        playback_.playhead = std::clamp(playback_.playhead, 0.0, playback_.timeline->duration());
    } catch (const std::exception& e) {
        playback_.timeline.reset();
        playback_.audio.reset();
        setStatus(e.what());
    }
}

std::optional<Editor::PlaybackSound> Editor::playbackSound() const {
    // A take's recording: the timeline is its time.
    if (take_.recording && take_.take && playback_.timeline)
        return PlaybackSound{take_.recording, {0.0, take_.recording->duration()}};
    // eSpeak's audio lies on the timeline's clock (Speech::audio): from 0 to its end.
    if (!playback_.audio || !playback_.timeline) return std::nullopt;
    return PlaybackSound{playback_.audio, {0.0, playback_.audio->duration()}};
}

bool Editor::espeakUsable(std::string* whyNot) const {
    std::string why;
    if (!espeakAvailable())
        why = "This articula was built without eSpeak NG.";
    else if (!doc_.library().espeak)
        why = "The library has no \"espeak\" settings (voice, phoneme map): see poses/FORMAT.md.";
    if (whyNot) *whyNot = why;
    return why.empty();
}

void Editor::speak(bool play) {
    if (take_.take && take_.take->alignment && playback_.text != take_.take->transcript) {
        setStatus(
            "The text is not the take's transcript any more: Re-align the edited "
            "transcript (next to the time, or Playback › Align) to align it");
    } else if (take_.take) {
        // The timeline is the recording's while a take is open (aligned or not).
        setStatus(
            "A take is open: its timeline is the recording's (File › Close take to speak "
            "the text)");
        view_.source = FaceSource::Timeline;
        playback_.playing = play;
        return;
    }
    playback_.cueFile.clear();  // the text field speaks again, not an imported cue file
    playback_.spokenText = playback_.text;
    playback_.playhead = 0.0;
    rebuildTimeline();
    if (!playback_.timeline) return;
    view_.source = FaceSource::Timeline;
    playback_.playing = play;
    // What was not spoken, by kind, then the first report (line:column: what, in which word)
    // and the first number's when that is not the first report: digits never pass unnoticed.
    const std::size_t phonemes = playback_.unmappedPhonemes, numbers = playback_.unspokenNumbers;
    const std::size_t characters = playback_.textReports.size() - phonemes - numbers;
    if (!playback_.textReports.empty()) {
        std::string what;
        if (characters + phonemes > 0)
            what = count(characters, "character") + (characters && phonemes ? " and " : "") +
                   count(phonemes, "phoneme") + (characters + phonemes == 1 ? " has" : " have") +
                   " no pose";
        if (numbers > 0)
            what += (what.empty() ? "" : ", ") + count(numbers, "number") +
                    (numbers == 1 ? " is" : " are") + " not spoken";
        std::string shown = what + ": " + playback_.textReports.front();
        if (!playback_.firstNumberReport.empty() &&
            playback_.firstNumberReport != playback_.textReports.front())
            shown += " · " + playback_.firstNumberReport;
        setStatus(shown);
    } else {
        setStatus((play ? "Speaking " : "Spoken: ") +
                  std::to_string(playback_.timeline->sounds().size()) + " sounds, " +
                  std::to_string(playback_.timeline->duration()).substr(0, 4) + " s" +
                  (play ? "" : " (Space plays)"));
    }
}

std::vector<MuscleActivation> Editor::currentAmplitudes() const {
    if (!field_) return {};
    if (view_.source == FaceSource::Timeline && playback_.timeline)
        return field_->amplitudes(state_);
    const int pose = doc_.library().poseIndex(shownPose() ? shownPose()->key : "");
    if (pose < 0) return std::vector<MuscleActivation>(doc_.library().muscles.size());
    const PoseWeight mix[] = {{pose, 1.0}};
    return field_->amplitudes(mix);
}

void Editor::updateFace() {
    // A slider or viewport drag in progress (an open undo group with the mouse held).
    view_.dragging = doc_.inGroup() && ImGui::IsMouseDragging(ImGuiMouseButton_Left);
    // Selections that an undo (or another document) left pointing past the end.
    const PoseLibrary& current = doc_.library();
    if (muscles_.selected >= int(current.muscles.size()))
        muscles_.selected = int(current.muscles.size()) - 1;
    const int points = current.head.spec.nu * current.head.spec.nv;
    while (!grid_.selected.empty() && *grid_.selected.rbegin() >= points)
        grid_.selected.erase(std::prev(grid_.selected.end()));
    ensureScene();
    if ((!playback_.spokenText.empty() || take_.take) &&
        !timelineKey_.current({documentSerial_, doc_.revision(), take_.revision}))
        rebuildTimeline();
    const PoseLibrary& lib = doc_.library();
    const std::uint64_t rev = doc_.revision();

    bool changed = false;
    if (view_.source == FaceSource::Timeline && playback_.timeline) {
        ensureField();
        if (field_ && netKey_.update({documentSerial_, rev, kTimelineKey, playback_.playhead})) {
            // The engine's frame recipe (frame_sampler.hpp); the mouth is measured below on
            // the net the viewport draws anyway.
            SamplerOptions netOnly;
            netOnly.amplitudes = netOnly.landmarks = false;
            netOnly.net = true;
            FrameSampler sampler(*playback_.timeline, *field_, netOnly);
            sampler.sample(playback_.playhead);
            state_.assign(sampler.state().begin(), sampler.state().end());
            net_.assign(sampler.net().begin(), sampler.net().end());
            netShows_ = kTimelineKey;
            changed = true;
        }
    } else {
        view_.source = FaceSource::Pose;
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
        if (character_) {
            // The mesh moves with the net: viewportDamage boxes its moved triangles.
            character_->pose(net_);
            surfaceMoved();
        } else {
            surfaceMoved();
        }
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
    const Pose* ghost = compare_.mode == CompareMode::Onion ? lib.findPose(compare_.key) : nullptr;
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
            sceneChanged();
        }
    } else {
        compareNetKey_.reset();
    }
    updateOverlay();
}

void Editor::updateOverlay() {
    const PoseLibrary& lib = doc_.library();
    if (!view_.showHeat || muscles_.selected < 0 || muscles_.selected >= int(lib.muscles.size())) {
        if (!overlayKey_.empty()) {
            scene_->renderer().setOverlay({});
            sceneChanged();
        }
        overlayKey_.reset();
        return;
    }
    // The shown pose's sigma override of the muscle (a twin's comes from its source).
    std::optional<double> sigma;
    const Muscle& m = lib.muscles[muscles_.selected];
    const std::string& owner = m.mirrorOf.empty() ? m.name : m.mirrorOf;
    if (const Pose* p = shownPose(); p && view_.source == FaceSource::Pose)
        if (auto it = p->muscles.find(owner); it != p->muscles.end()) sigma = it->second.sigma;
    if (!overlayKey_.update(
            {documentSerial_, doc_.revision(), m.name, scene_->tessellator().su(), sigma}))
        return;
    try {
        scene_->renderer().setOverlay(
            muscleSurfaceInfluence(lib, muscles_.selected, scene_->tessellator(), sigma));
        sceneChanged();
    } catch (const std::exception& e) {
        setStatus(e.what());
    }
}

}  // namespace articula::editor
