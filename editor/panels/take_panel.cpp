// A take (docs/TAKES.md): a recording, its transcript and their alignment, corrected on the
// waveform under the timeline. The take is a second document beside the library: its own
// undo history (TakeHistory, align/take_commands.hpp), saved to *.take.json atomically; the
// library stays a separate file. The timeline of an aligned take is the recording's time
// (AlignedRecordingSource, no rest padding), and its sound is the recording.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>

#include "articula/align/aligned_source.hpp"
#include "articula/audio/audio_file.hpp"
#include "articula/editing/recovery.hpp"
#include "articula/io/terminal_text.hpp"
#include "audio/audio_player.hpp"
#include "session/editor.hpp"
#include "session/language_hint.hpp"
#include "ui/boundary_fan.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace fs = std::filesystem;

namespace {

// Pixels either side of a boundary that grab it (times the scale): a 6 px margin each side.
constexpr float kBoundaryRadius = 6.0f;

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", s);
    return text;
}

}  // namespace

std::string Editor::takeVoice() const {
    // The library's eSpeak voice, else its language, else English.
    const PoseLibrary& lib = doc_.library();
    if (lib.espeak && !lib.espeak->voice.empty()) return lib.espeak->voice;
    if (!lib.language.empty()) return lib.language;
    return "en";
}

void Editor::adoptTake(Take take, std::shared_ptr<const AudioClip> recording, std::string path) {
    audio_->stop();
    playback_.clock.reset();
    playback_.playing = false;
    playback_.playhead = 0.0;
    take_.take = std::move(take);
    take_.recording = std::move(recording);
    take_.path = std::move(path);
    take_.history = TakeHistory();
    take_.drag = {};
    ++take_.revision;
    take_.lastEdited = false;
    playback_.text = playback_.spokenText = take_.take->transcript;
    view_.source = FaceSource::Timeline;
    rebuildTimeline();
}

void Editor::openAudio(const std::string& path) {
    try {
        auto clip = std::make_shared<const AudioClip>(readAudioFile(path));
        Take take;
        std::error_code ec;
        take.recording = fs::absolute(path, ec).string();
        take.transcript = playback_.text;
        take.voice = takeVoice();
        const double length = clip->duration();
        adoptTake(std::move(take), std::move(clip), "");
        const auto mismatch = languageMismatch(take_.take->transcript, take_.take->voice);
        setStatus(mismatch
                      ? *mismatch
                      : "Opened " + path + " (" + seconds(length) + "): press Align to align \"" +
                            take_.take->transcript + "\" (voice " + take_.take->voice + ")");
    } catch (const std::exception& e) {
        showError("Cannot open the recording", e.what());
    }
}

bool Editor::openTake(const std::string& path, std::string* error) {
    try {
        Take take = readTake(path);
        auto clip = std::make_shared<const AudioClip>(readAudioFile(recordingPath(path, take)));
        adoptTake(std::move(take), std::move(clip), path);
        setStatus("Opened take " + path);
        return true;
    } catch (const std::exception& e) {
        if (error) *error = e.what();
        return false;
    }
}

bool Editor::saveTake(const std::string& path, std::string* error) {
    if (!take_.take) return false;
    try {
        writeTake(path, *take_.take);
        discardTakeRecovery();  // the recording's recovery file, before the path changes
        take_.path = path;
        take_.history.markSaved();
        setStatus("Saved take " + path);
        return true;
    } catch (const std::exception& e) {
        if (error) *error = e.what();
        return false;
    }
}

bool Editor::pushTake(std::unique_ptr<TakeCommand> command) {
    std::string why;
    if (!take_.take || !take_.history.push(*take_.take, std::move(command), &why)) {
        if (!why.empty()) setStatus(why);
        return false;
    }
    ++take_.revision;
    take_.lastEdited = true;
    rebuildTimeline();
    return true;
}

void Editor::alignTake() {
    if (!take_.take || !take_.recording) return;
    AlignOptions options;
    options.voice = take_.take->voice;
    try {
        // The text field as it is now is the transcript: typed after the audio was opened, or
        // edited after an align (then the corrections, of the old phonemes, are dropped).
        // Else through the take's start corrections (anchors), then its end corrections.
        auto command =
            playback_.text != take_.take->transcript
                ? makeAlignTranscript(*take_.take, playback_.text, *take_.recording, options)
                : makeRealign(*take_.take, *take_.recording, options);
        const auto mismatch = languageMismatch(playback_.text, take_.take->voice);
        if (!pushTake(std::move(command))) return;
        if (mismatch)
            setStatus(*mismatch);
        else
            setStatus("Aligned " + std::to_string(take_.take->alignment->phonemes.size()) +
                      " phonemes of " + std::to_string(take_.take->alignment->words.size()) +
                      " words" +
                      (take_.take->corrections.empty()
                           ? std::string()
                           : " around " + std::to_string(take_.take->corrections.size()) +
                                 " manual fixes"));
    } catch (const std::exception& e) {
        showError("Cannot align the recording", e.what());
    }
}

bool Editor::takeTimeline() {
    if (!take_.take) return false;
    // The recording's time: no padding, the alignment tiles [0, duration].
    // Timed by what is heard: poses reached while heard, min_hold off (docs/TRACKS.md).
    SpeechOptions options = speechOptions();
    options.source = SoundSourceKind::Recording;
    options.restPadding = 0.0;
    if (!take_.take->alignment) {
        // Not aligned yet: the recording's length at rest, so its waveform shows, scrubs and
        // plays before Align.
        Sound rest;
        rest.kind = Sound::Kind::Pause;
        rest.key = kRestPoseKey;
        rest.pose = doc_.library().poseIndex(kRestPoseKey);
        rest.duration = std::max(take_.recording ? take_.recording->duration() : 0.0, 1e-3);
        playback_.textReports.clear();
        playback_.timeline.emplace(doc_.library(), std::vector<Sound>{rest},
                                   options.timelineOptions());
        playback_.spokenText = take_.take->transcript;
        return true;
    }
    const AlignedRecordingSource source(*take_.take->alignment, take_.take->transcript,
                                        kDefaultLeadSeconds);
    Speech speech = articula::speak(take_.take->transcript, doc_.library(), options, source);
    playback_.textReports.clear();
    playback_.unmappedPhonemes = playback_.unspokenNumbers = 0;
    playback_.firstNumberReport.clear();
    for (const TextReport& r : speech.reports) playback_.textReports.push_back(placedMessage(r));
    playback_.timeline.emplace(std::move(speech.timeline));
    playback_.spokenText = take_.take->transcript;
    return true;
}

// The alignment's boundaries over the waveform band [min, max]: a phoneme's start, and its end
// where the next phoneme does not start there (before a pause). Dragging one moves it (and a
// neighbour touching it): one undoable take step per drag.
void Editor::drawTakeBoundaries(ImVec2 min, ImVec2 max, const std::function<float(double)>& xOf,
                                double secondsPerPixel, bool activated, bool active,
                                bool deactivated, bool hovered) {
    if (!take_.take || !take_.take->alignment) return;
    const Alignment& al = *take_.take->alignment;
    const float s = float(scale_), r = kBoundaryRadius * s;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    struct Hit {
        std::size_t phoneme = 0;
        BoundaryCorrection::Edge edge = BoundaryCorrection::Edge::Start;
    };
    std::optional<Hit> hit;
    auto corrected = [&](std::size_t k, BoundaryCorrection::Edge e) {
        for (const BoundaryCorrection& c : take_.take->corrections)
            if (c.phoneme == k && c.edge == e) return true;
        return false;
    };
    TakeState::Drag& drag = take_.drag;
    // The pose spoken at t (the timeline's sound there), "" for a pause.
    auto poseAt = [&](double t) -> std::string {
        if (!playback_.timeline) return "";
        const Sound& sound = playback_.timeline->sounds()[playback_.timeline->soundAt(t)].sound;
        return sound.kind == Sound::Kind::Letter ? sound.key : "";
    };
    // Every boundary drawn: each phoneme's start, and its end where the next does not start
    // there. Stacked ones (zero-length phonemes) spread under the cursor (boundary_fan.hpp).
    struct Boundary {
        std::size_t phoneme = 0;
        BoundaryCorrection::Edge edge = BoundaryCorrection::Edge::Start;
        double time = 0.0;
    };
    std::vector<Boundary> boundaries;
    std::vector<float> xs;
    for (std::size_t k = 0; k < al.phonemes.size(); ++k) {
        const AlignedPhoneme& p = al.phonemes[k];
        boundaries.push_back({k, BoundaryCorrection::Edge::Start, p.start});
        if (k + 1 == al.phonemes.size() || al.phonemes[k + 1].start != p.end)
            boundaries.push_back({k, BoundaryCorrection::Edge::End, p.end});
    }
    for (const Boundary& b : boundaries) xs.push_back(xOf(b.time));
    const bool inBand = hovered && mouse.y >= min.y && mouse.y <= max.y;
    const BoundaryFan fan = spreadUnderCursor(
        xs, r, 2.0f * s, inBand && !drag.active() ? std::optional<float>(mouse.x) : std::nullopt);
    for (std::size_t index = 0; index < boundaries.size(); ++index) {
        const Boundary& bd = boundaries[index];
        const AlignedPhoneme& p = al.phonemes[bd.phoneme];
        const bool spread = int(index) >= fan.first && int(index) <= fan.last;
        const float x = fan.xs[index];
        const bool fixed = corrected(bd.phoneme, bd.edge);
        const ImU32 colour = fixed             ? IM_COL32(255, 210, 80, 255)
                             : p.lowConfidence ? IM_COL32(230, 110, 90, 200)
                                               : IM_COL32(200, 200, 220, 140);
        if (spread) {
            // Drawn where it can be grabbed, a leg down to where it is.
            const float knee = max.y - 8.0f * s;
            dl->AddLine({x, min.y}, {x, knee}, colour, 2.0f * s);
            dl->AddLine({x, knee}, {xs[index], max.y}, colour, 1.0f);
        } else {
            dl->AddLine({x, min.y}, {x, max.y}, colour, fixed ? 2.0f * s : 1.0f);
        }
        const bool start = bd.edge == BoundaryCorrection::Edge::Start;
        ui::recordRect("boundary " + std::to_string(index), p.mnemonic, "boundary", {x - r, min.y},
                       {x + r, max.y},
                       {{"phoneme", bd.phoneme},
                        {"edge", start ? "start" : "end"},
                        {"time", bd.time},
                        {"mnemonic", p.mnemonic},
                        {"corrected", fixed},
                        {"spread", spread}});
        if (inBand && std::abs(mouse.x - x) <= r) {
            hit = Hit{bd.phoneme, bd.edge};
            if (spread && !drag.active())
                ImGui::SetTooltip("%s of %s at %.3f s", start ? "start" : "end", p.mnemonic.c_str(),
                                  bd.time);
        }
    }
    for (std::size_t k = 0; k < al.phonemes.size(); ++k) {
        const AlignedPhoneme& p = al.phonemes[k];
        // The phoneme over its span and the pose it speaks ("m → м"), where that fits, else the
        // mnemonic alone; hovering the span says all of it.
        const float a = xOf(p.start), b = xOf(p.end);
        const std::string pose = poseAt(0.5 * (p.start + p.end));
        const std::string full =
            pose.empty() || pose == p.mnemonic ? p.mnemonic : p.mnemonic + " → " + pose;
        std::string shown;
        for (const std::string* c : {&full, &p.mnemonic})
            if (ImGui::CalcTextSize(c->c_str()).x + 4 * s < b - a) {
                shown = *c;
                break;
            }
        if (!shown.empty())
            dl->AddText({(a + b - ImGui::CalcTextSize(shown.c_str()).x) * 0.5f, min.y},
                        IM_COL32(220, 230, 220, 255), shown.c_str());
        ui::recordRect("phoneme " + std::to_string(k), p.mnemonic, "phoneme", {a, min.y},
                       {b, max.y}, {{"label", full}, {"shown", shown}, {"pose", pose}});
        if (inBand && !hit && !drag.active() && fan.first < 0 && mouse.x >= a && mouse.x < b)
            ImGui::SetTooltip("phoneme %s%s\n%.3f – %.3f s, confidence %.2f%s", p.mnemonic.c_str(),
                              pose.empty() ? "" : (" → pose " + pose).c_str(), p.start, p.end,
                              p.confidence, p.lowConfidence ? " (low)" : "");
    }
    if (hit || drag.phoneme >= 0) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (activated && hit && !drag.active()) {
        drag = {};
        drag.phoneme = int(hit->phoneme);
        drag.edge = hit->edge;
        drag.mouseX = mouse.x;
        drag.secondsPerPixel = secondsPerPixel;
        const AlignedPhoneme& p = al.phonemes[hit->phoneme];
        drag.startTime = hit->edge == BoundaryCorrection::Edge::Start ? p.start : p.end;
        if (take_.history.inGroup()) take_.history.endGroup();
        take_.history.beginGroup("Move boundary of " + p.mnemonic);
    }
    if (active && drag.phoneme >= 0) {
        const double wanted = drag.startTime + double(mouse.x - drag.mouseX) * drag.secondsPerPixel;
        if (wanted != drag.asked) {
            drag.asked = wanted;
            pushTake(makeMoveBoundary(std::size_t(drag.phoneme), drag.edge, wanted));
        }
    }
    if (deactivated && drag.phoneme >= 0) {
        if (take_.history.inGroup()) take_.history.endGroup();
        drag = {};
    }
}

// The word row over the waveform (Papagayo's word bars): each word of the alignment as a
// box over its span, its text inside. Dragging a box's start or end moves the word's edge:
// its phonemes (and a touching neighbour word's) scale along (moveWordBoundary), one
// undoable take step per drag, recorded as a correction re-align passes through.
void Editor::drawTakeWords(ImVec2 min, ImVec2 max, const std::function<float(double)>& xOf,
                           double secondsPerPixel, bool activated, bool active, bool deactivated,
                           bool hovered) {
    if (!take_.take || !take_.take->alignment) return;
    const Alignment& al = *take_.take->alignment;
    const float s = float(scale_), r = kBoundaryRadius * s;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    TakeState::Drag& drag = take_.drag;
    struct Hit {
        std::size_t word = 0;
        BoundaryCorrection::Edge edge = BoundaryCorrection::Edge::Start;
        double distance = 0;
    };
    std::optional<Hit> hit;
    for (std::size_t w = 0; w < al.words.size(); ++w) {
        const AlignedWord& word = al.words[w];
        if (!wordPhonemes(al, w)) continue;  // merged into a neighbour by eSpeak: no span
        const float a = xOf(word.start), b = xOf(word.end);
        const bool dragged = drag.word == int(w);
        dl->AddRectFilled({a, min.y}, {std::max(b, a + 1.0f), max.y},
                          dragged ? IM_COL32(120, 100, 60, 255) : IM_COL32(64, 84, 110, 255));
        dl->AddRect({a, min.y}, {std::max(b, a + 1.0f), max.y}, IM_COL32(150, 170, 200, 255));
        const ImVec2 ts = ImGui::CalcTextSize(word.text.c_str());
        if (ts.x + 4 * s < b - a)
            dl->AddText({(a + b - ts.x) * 0.5f, (min.y + max.y - ts.y) * 0.5f},
                        IM_COL32(235, 235, 240, 255), word.text.c_str());
        ui::recordRect("word " + std::to_string(w), word.text, "word", {a, min.y}, {b, max.y},
                       {{"word", w}, {"start", word.start}, {"end", word.end}});
        for (int e = 0; e < 2; ++e) {
            const auto edge =
                e == 0 ? BoundaryCorrection::Edge::Start : BoundaryCorrection::Edge::End;
            const double t = e == 0 ? word.start : word.end;
            const float x = e == 0 ? a : b;
            ui::recordRect("word " + std::string(e == 0 ? "start " : "end ") + std::to_string(w),
                           word.text, "word boundary", {x - r, min.y}, {x + r, max.y},
                           {{"word", w}, {"edge", e == 0 ? "start" : "end"}, {"time", t}});
            // Where a word's end meets the next one's start, the pointer's side of the line
            // decides: the start right of it (and on it), the end left of it.
            const double d = double(mouse.x - x) * (e == 0 ? -1.0 : 1.0);
            if (hovered && std::abs(mouse.x - x) <= r && mouse.y >= min.y && mouse.y <= max.y &&
                (!hit || d < hit->distance || (d == hit->distance && e == 0)))
                hit = Hit{w, edge, d};
        }
    }
    if (hit || drag.word >= 0) ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);
    if (activated && hit && !drag.active()) {
        const AlignedWord& word = al.words[hit->word];
        drag = {};
        drag.word = int(hit->word);
        drag.edge = hit->edge;
        drag.mouseX = mouse.x;
        drag.secondsPerPixel = secondsPerPixel;
        drag.startTime = hit->edge == BoundaryCorrection::Edge::Start ? word.start : word.end;
        if (take_.history.inGroup()) take_.history.endGroup();
        take_.history.beginGroup(
            "Move " + std::string(hit->edge == BoundaryCorrection::Edge::Start ? "start" : "end") +
            " of word " + word.text);
    }
    if (active && drag.word >= 0) {
        const double wanted = drag.startTime + double(mouse.x - drag.mouseX) * drag.secondsPerPixel;
        if (wanted != drag.asked) {
            drag.asked = wanted;
            pushTake(makeMoveWordBoundary(std::size_t(drag.word), drag.edge, wanted));
        }
    }
    if (deactivated && drag.word >= 0) {
        if (take_.history.inGroup()) take_.history.endGroup();
        drag = {};
    }
}

// Esc during a boundary drag: what the drag moved goes back, and no undo step is left.
bool Editor::cancelTakeDrag() {
    if (!take_.drag.active()) return false;
    if (take_.take && take_.history.inGroup()) take_.history.cancelGroup(*take_.take);
    take_.drag = {};
    ++take_.revision;
    rebuildTimeline();
    return true;
}

// Before what would drop the take (quitting, opening another take or recording): a take with
// edits since it was saved asks Save / Don't save / Cancel, as the library does.
void Editor::guardUnsavedTake(const std::string& what, std::function<void()> action) {
    if (!take_.take || !take_.history.isDirty()) {
        action();
        return;
    }
    modals_.pendingWhat = what;
    modals_.pendingAction = std::move(action);
    modals_.takeConfirmOpening = true;
}

void Editor::drawUnsavedTakeModal() {
    const float s = float(scale_);
    if (modals_.takeConfirmOpening && !modals_.recoveryOpening && !modals_.confirmOpening &&
        !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Unsaved take");
        modals_.takeConfirmOpening = false;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            {0.5f, 0.5f});
    if (!ui::beginPopupModal("Unsaved take", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    openModal_ = "Unsaved take";
    const std::string name =
        take_.path.empty() ? std::string("The new take") : fs::path(take_.path).filename().string();
    ImGui::Text("%s has unsaved edits.", printable(name).c_str());
    ImGui::Text("Save them before %s?", modals_.pendingWhat.c_str());
    auto runPending = [this] {
        auto action = std::move(modals_.pendingAction);
        modals_.pendingAction = nullptr;
        if (action) action();
    };
    if (ui::button("Save", {120 * s, 0})) {
        ImGui::CloseCurrentPopup();
        std::string error;
        if (take_.path.empty()) {
            modals_.runPendingAfterSave = true;  // after the Save take dialog
            openFileDialog(FileDialogMode::SaveTake);
        } else if (saveTake(take_.path, &error)) {
            runPending();
        } else {
            modals_.pendingAction = nullptr;
            showError("Cannot save the take", error);
        }
    }
    ImGui::SameLine();
    if (ui::button("Don't save", {120 * s, 0})) {
        ImGui::CloseCurrentPopup();
        if (take_.history.inGroup()) take_.history.endGroup();
        discardTakeRecovery();
        autosave_.takeGivenUp = take_.revision;  // not written back while quitting
        runPending();
    }
    ImGui::SameLine();
    if (ui::button("Cancel", {120 * s, 0}) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
        modals_.pendingAction = nullptr;
        ImGui::CloseCurrentPopup();
    }
    ui::endPopup();
}

std::string Editor::takeRecoveryPath() const {
    if (!take_.take) return "";
    const std::string recording =
        take_.path.empty() ? take_.take->recording : recordingPath(take_.path, *take_.take);
    // One file per recording (its absolute path's hash), beside the libraries' recovery files.
    char name[40];
    std::snprintf(name, sizeof name, "%016zx.take.json", std::hash<std::string>{}(recording));
    return (fs::path(recoveryDirectory()) / "takes" / name).string();
}

void Editor::autosaveTake(double now) {
    if (!take_.take) return;
    if (autosave_.takeGivenUp == take_.revision) return;  // answered Don't save
    if (!take_.history.isDirty()) {
        if (autosave_.takeRevision) discardTakeRecovery();
        return;
    }
    if (autosave_.takeRevision == take_.revision ||
        now - autosave_.takeLastWrite < AutosaveState::kSeconds)
        return;
    autosave_.takeLastWrite = now;
    try {
        Take copy = *take_.take;  // its recording as an absolute path: the copy lives elsewhere
        std::error_code ec;
        copy.recording =
            fs::absolute(take_.path.empty() ? copy.recording : recordingPath(take_.path, copy), ec);
        const std::string path = takeRecoveryPath();
        fs::create_directories(fs::path(path).parent_path(), ec);
        writeTake(path, copy);
        autosave_.takeRevision = take_.revision;
    } catch (const std::exception& e) {
        setStatus(std::string("autosave of the take failed: ") + e.what());
    }
}

void Editor::discardTakeRecovery() {
    autosave_.takeRevision.reset();
    if (!take_.take) return;
    try {
        std::error_code ec;
        fs::remove(takeRecoveryPath(), ec);
    } catch (const std::exception&) {
    }
}

void Editor::findTakeRecovery() {
    try {
        std::error_code ec;
        const fs::path dir = fs::path(recoveryDirectory()) / "takes";
        fs::file_time_type newest{};
        for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
            const std::string name = it->path().filename().string();
            if (name.size() < 10 || name.substr(name.size() - 10) != ".take.json") continue;
            const auto t = fs::last_write_time(it->path(), ec);
            if (modals_.takeRecovery.empty() || t > newest) {
                modals_.takeRecovery = it->path().string();
                newest = t;
            }
        }
    } catch (const std::exception&) {
    }
    modals_.takeRecoveryOpening = !modals_.takeRecovery.empty();
}

void Editor::drawTakeRecoveryModal() {
    if (modals_.takeRecoveryOpening && !modals_.recoveryOpening &&
        !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Recover unsaved take?");
        modals_.takeRecoveryOpening = false;
    }
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            {0.5f, 0.5f});
    if (!ui::beginPopupModal("Recover unsaved take?", nullptr, ImGuiWindowFlags_AlwaysAutoResize))
        return;
    openModal_ = "Recover unsaved take";
    const float s = float(scale_);
    ImGui::TextUnformatted("The editor did not close cleanly last time. The take's unsaved");
    ImGui::TextUnformatted("edits (its alignment and boundary fixes) can be restored.");
    ImGui::TextDisabled("%s", modals_.takeRecovery.c_str());
    const std::string file = modals_.takeRecovery;
    if (ui::button("Restore", {120 * s, 0})) {
        ImGui::CloseCurrentPopup();
        modals_.takeRecovery.clear();
        std::string error;
        try {
            Take take = readTake(file);
            auto clip = std::make_shared<const AudioClip>(readAudioFile(take.recording));
            std::error_code ec;
            fs::remove(file, ec);
            adoptTake(std::move(take), std::move(clip), "");
            take_.history.markUnsaved();  // not on disk: Save take asks where
            setStatus("Restored the autosaved take (not saved yet)");
        } catch (const std::exception& e) {
            showError("Cannot restore the autosaved take", e.what());
        }
    }
    ImGui::SameLine();
    if (ui::button("Discard", {120 * s, 0})) {
        ImGui::CloseCurrentPopup();
        std::error_code ec;
        fs::remove(file, ec);
        modals_.takeRecovery.clear();
    }
    ui::endPopup();
}

nlohmann::json Editor::takeState() const {
    if (!take_.take) return nullptr;
    nlohmann::json phonemes = nlohmann::json::array();
    if (take_.take->alignment)
        for (const AlignedPhoneme& p : take_.take->alignment->phonemes)
            phonemes.push_back({{"mnemonic", p.mnemonic},
                                {"start", p.start},
                                {"end", p.end},
                                {"word", p.word},
                                {"low_confidence", p.lowConfidence}});
    nlohmann::json lowConfidence = nlohmann::json::array();
    if (take_.take->alignment)
        for (const TimeSpan& span : take_.take->alignment->lowConfidenceSpans)
            lowConfidence.push_back({span.start, span.end});
    nlohmann::json words = nlohmann::json::array();
    if (take_.take->alignment)
        for (const AlignedWord& w : take_.take->alignment->words)
            words.push_back({{"text", w.text}, {"start", w.start}, {"end", w.end}});
    return {{"path", take_.path},
            {"recording", take_.take->recording},
            {"seconds", take_.recording ? take_.recording->duration() : 0.0},
            {"transcript", take_.take->transcript},
            {"voice", take_.take->voice},
            {"aligned", take_.take->alignment.has_value()},
            {"aligner", take_.take->alignment ? take_.take->alignment->aligner : ""},
            {"low_confidence", lowConfidence},
            {"phonemes", phonemes},
            {"corrections", take_.take->corrections.size()},
            {"words", words},
            {"dirty", take_.history.isDirty()},
            {"undo", take_.history.undoName()}};
}

}  // namespace articula::editor
