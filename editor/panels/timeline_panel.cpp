// The text field, Speak, playback controls and the timeline: one labelled segment per sound,
// the source text with the current sound highlighted, a playhead to scrub, segment ends to
// drag (retiming the letter's pose or the pause: an undoable library edit), and the curves
// of the selected muscle's amplitudes.

#include <imgui.h>
// imgui_stdlib.h needs imgui.h first.
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "articula/editing/sound_retime.hpp"
#include "articula/speech/frame_sampler.hpp"
#include "audio/audio_player.hpp"
#include "panels/low_confidence_markers.hpp"
#include "session/editor.hpp"
#include "session/language_hint.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

constexpr float kHandleRadius = 5.0f;  // pixels either side of a segment end (times the scale)
constexpr double kScrubGrainSeconds = 0.08;  // heard per scrub step

ImU32 segmentColour(const TimedSound& s, bool current) {
    if (current) return IM_COL32(214, 150, 60, 255);
    switch (s.sound.kind) {
        case Sound::Kind::Letter:
            return IM_COL32(70, 110, 160, 255);
        case Sound::Kind::Pause:
            return IM_COL32(70, 78, 90, 255);
        case Sound::Kind::Rest:
            break;
    }
    return IM_COL32(52, 56, 64, 255);
}

// What a segment of `width` pixels says: a phoneme and its pose ("m → м") where both fit,
// else the pose key, else nothing; a letter its text; a pause a dot.
std::string segmentLabel(const Sound& sound, float width) {
    std::vector<std::string> candidates;
    if (sound.kind == Sound::Kind::Pause) candidates = {"·"};
    if (sound.kind == Sound::Kind::Letter) {
        if (!sound.phoneme.empty()) {
            if (sound.phoneme != sound.key) candidates.push_back(sound.phoneme + " → " + sound.key);
            candidates.push_back(sound.key);
        } else {
            candidates.push_back(sound.text);
        }
    }
    for (const std::string& c : candidates)
        if (ImGui::CalcTextSize(c.c_str()).x < width) return c;
    return "";
}

}  // namespace

void Editor::drawTimelineWindow() {
    // The wheel zooms and pans the canvas (drawTimelineCanvas), never scrolls the panel.
    if (!ui::begin(
            "Timeline", nullptr,
            kPanelFlags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse)) {
        ui::end();
        return;
    }
    const float s = float(scale_);
    ImGui::SetNextItemWidth(std::max(120.0f * s, ImGui::GetContentRegionAvail().x - 760.0f * s));
    const bool enter = ui::inputText("Text", &playback_.text, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if (!actionButton("play.speak") && enter) actions_.run("play.speak");
    ImGui::SameLine();
    drawSourceChoice();
    ImGui::SameLine();
    // As wide as its wider label: Loop, Speed and Blend stay put when Play becomes Pause.
    const float playWidth =
        std::max(ImGui::CalcTextSize("Play").x, ImGui::CalcTextSize("Pause").x) +
        2.0f * ImGui::GetStyle().FramePadding.x;
    actionButton("play.toggle", playback_.playing ? "Pause###Play" : "Play###Play", false,
                 playWidth);
    ImGui::SameLine();
    ui::checkbox("Loop", &playback_.loop);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110.0f * s);
    ui::sliderFloat("Speed", &playback_.speed, 0.1f, 2.0f, "%.2f×");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(110.0f * s);
    const char* blends[] = {"linear", "eased", "hold", "dominance"};
    int blend = int(playback_.blend);
    if (ui::combo("Blend", &blend, blends, 4)) {
        playback_.blend = BlendMode(blend);
        rebuildTimeline();
    }
    actionButton("pose.record");

    ImGui::SameLine();
    if (!playback_.timeline) {
        ImGui::TextDisabled("Type a phrase and press Speak (or Enter, or Space).");
        ui::end();
        return;
    }

    // The spoken text, the sound at the playhead highlighted.
    const std::size_t current = playback_.timeline->soundAt(playback_.playhead);
    const Sound& cs = playback_.timeline->sounds()[current].sound;
    {
        const std::size_t a = std::min(cs.offset, playback_.spokenText.size());
        const std::size_t b = std::min(cs.offset + cs.length, playback_.spokenText.size());
        // The transcript edited after an align: the offer to align it again.
        if (take_.take && take_.take->alignment && playback_.text != take_.take->transcript) {
            actionButton("take.align", "Re-align the edited transcript###realign offer", true);
            ImGui::SameLine();
        }
        // An aligned take: which aligner made it and how many spans to check.
        if (take_.take && take_.take->alignment) {
            const Alignment& al = *take_.take->alignment;
            const std::string said =
                "aligner " + (al.aligner.empty() ? std::string("?") : al.aligner) + ", " +
                std::to_string(al.lowConfidenceSpans.size()) + " low-confidence";
            ImGui::TextDisabled("%s", said.c_str());
            ui::record("aligner", "text",
                       {{"text", said},
                        {"aligner", al.aligner},
                        {"low_confidence", al.lowConfidenceSpans.size()}});
            ImGui::SameLine();
        }
        // A transcript in another alphabet than the take's voice reads: say so, and what to do.
        if (take_.take) {
            if (const auto hint = languageMismatch(playback_.text, take_.take->voice)) {
                ImGui::TextColored({1.0f, 0.75f, 0.3f, 1.0f}, "Language?");
                ui::record("language hint", "text", *hint);
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", hint->c_str());
                ImGui::SameLine();
            }
        }
        actionButton("timeline.fit", "Fit###timeline fit", true);
        ImGui::SameLine();
        ImGui::Text("%.2f / %.2f s", playback_.playhead, playback_.timeline->duration());
        ImGui::SameLine(0, 16.0f * s);
        const char* text = playback_.spokenText.c_str();
        ImGui::TextUnformatted(text, text + playback_.spokenText.size());
        // Over the text as drawn (a line after buttons is offset by their frame padding).
        const ImVec2 origin = ImGui::GetItemRectMin();
        const float before = ImGui::CalcTextSize(text, text + a).x;
        const float width = ImGui::CalcTextSize(text + a, text + b).x;
        if (b > a)
            ImGui::GetWindowDrawList()->AddRectFilled(
                {origin.x + before - 1, origin.y},
                {origin.x + before + width + 1, ImGui::GetItemRectMax().y},
                IM_COL32(230, 150, 50, 120), 2.0f);
        ui::record("spoken text", "text", {{"text", playback_.spokenText}, {"highlight", {a, b}}});
    }
    drawTimelineCanvas();
    ui::end();
}

void Editor::drawSourceChoice() {
    // Letters or eSpeak NG's phonemes; choosing espeak where it cannot speak says why.
    ImGui::SetNextItemWidth(100.0f * float(scale_));
    const char* sources[] = {"letters", "espeak"};
    int chosen = playback_.source == SoundSourceKind::Espeak ? 1 : 0;
    if (ui::combo("Source", &chosen, sources, 2)) {
        std::string why;
        if (chosen == 1 && !espeakUsable(&why)) {
            setStatus("espeak cannot speak here: " + why);
        } else {
            playback_.source = chosen == 1 ? SoundSourceKind::Espeak : SoundSourceKind::LetterRules;
            // Spoken again with the new source (SpeechCache sees the options change).
            if (!playback_.spokenText.empty()) rebuildTimeline();
        }
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "Where the sounds come from: the library's letter rules, or eSpeak NG's "
            "phonemes, timing and voice");
}

void Editor::drawTimelineCanvas() {
    const float s = float(scale_);
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    if (avail.x < 20 || avail.y < 20) return;
    ui::invisibleButton("timeline", avail);
    const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    const bool activated = ImGui::IsItemActivated(), active = ImGui::IsItemActive(),
               deactivated = ImGui::IsItemDeactivated(), hovered = ImGui::IsItemHovered();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    // Only an outline: a filled background would cost llvmpipe a blended quad this size.
    dl->AddRect(min, max, IM_COL32(60, 64, 72, 255));

    // While an end is dragged the canvas keeps the time scale the drag started with.
    const double duration = timelineDrag_.retime.sound >= 0
                                ? timelineDrag_.retime.canvasDuration
                                : std::max(playback_.timeline->duration(), 1e-6);
    const float pad = 6.0f * s;
    const float x0 = min.x + pad, x1 = max.x - pad;
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    zoomAndPanTimeline(hovered, x0, x1, duration);
    // The seconds shown (all of them when fitted: timeline_view.hpp).
    const TimelineView::Window view = timelineView_.window(duration);
    auto xOf = [&](double t) { return x0 + float((t - view.start) / view.span()) * (x1 - x0); };
    auto tOf = [&](float x) {
        return std::clamp(view.start + double(x - x0) / (x1 - x0) * view.span(), 0.0, duration);
    };
    const double secondsPerPixel = view.span() / std::max(1.0f, x1 - x0);
    ui::recordRect("timeline view", "timeline view", "view", {x0, min.y}, {x1, max.y},
                   {{"start", view.start},
                    {"end", view.end},
                    {"fitted", timelineView_.fitted()},
                    {"seconds_per_pixel", secondsPerPixel}});
    // A timeline that grew under a drag runs past the canvas: clip it there.
    dl->PushClipRect(min, max, true);
    const float segTop = min.y + 4.0f * s;
    const float segBottom = min.y + std::min(42.0f * s, (max.y - min.y) * 0.45f);

    const auto& sounds = playback_.timeline->sounds();
    const std::size_t current = playback_.timeline->soundAt(playback_.playhead);
    int hoveredEnd = -1;
    for (std::size_t k = 0; k < sounds.size(); ++k) {
        const TimedSound& t = sounds[k];
        const ImVec2 a{xOf(t.start), segTop}, b{xOf(t.end), segBottom};
        dl->AddRectFilled(a, b, segmentColour(t, k == current));
        dl->AddLine({b.x, segTop}, {b.x, segBottom}, IM_COL32(20, 20, 24, 255), 1.0f);
        const std::string label = segmentLabel(t.sound, b.x - a.x);
        const ImVec2 ts = ImGui::CalcTextSize(label.c_str());
        if (!label.empty())
            dl->AddText({(a.x + b.x - ts.x) * 0.5f, (segTop + segBottom - ts.y) * 0.5f},
                        IM_COL32(240, 240, 240, 255), label.c_str());
        ui::recordRect("segment " + std::to_string(k),
                       t.sound.text.empty() ? t.sound.key : t.sound.text, "segment", a, b,
                       {{"key", t.sound.key},
                        {"phoneme", t.sound.phoneme},
                        {"shown", label},
                        {"start", t.start},
                        {"end", t.end},
                        {"current", k == current}});
        // The end of every sound but the last can be dragged (the rest padding cannot).
        if (k + 1 < sounds.size() && t.sound.kind != Sound::Kind::Rest &&
            playback_.cueFile.empty() && !take_.take) {
            const float r = kHandleRadius * s;
            ui::recordRect("end " + std::to_string(k), "end of " + t.sound.text, "handle",
                           {b.x - r, segTop}, {b.x + r, segBottom}, t.end);
            if (hovered && std::abs(mouse.x - b.x) <= r && mouse.y >= segTop &&
                mouse.y <= segBottom)
                hoveredEnd = int(k);
        }
    }
    if (hoveredEnd >= 0 || timelineDrag_.retime.sound >= 0)
        ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeEW);

    // The waveform band (where the phrase has a sound) and, for an aligned take, its
    // boundaries: a drag there moves a boundary instead of scrubbing.
    float curvesTop = segBottom + 6.0f * s;
    // An aligned take's word row (its words' boxes, their edges to drag) over the waveform.
    const bool wordRow = take_.take && take_.take->alignment && playbackSound();
    const ImVec2 wordMin{x0, curvesTop}, wordMax{x1, curvesTop + (wordRow ? 18.0f * s : 0.0f)};
    if (wordRow) curvesTop = wordMax.y + 2.0f * s;
    ImVec2 waveMin{x0, curvesTop}, waveMax{x1, curvesTop};
    if (playbackSound()) {
        waveMax.y =
            curvesTop + std::min((take_.take ? 80.0f : 48.0f) * s, (max.y - curvesTop) * 0.5f);
        curvesTop = waveMax.y + 4.0f * s;
    }
    if (playbackSound()) drawWaveform(waveMin, waveMax, view.start, view.end);
    if (wordRow)
        drawTakeWords(wordMin, wordMax, xOf, secondsPerPixel, activated, active, deactivated,
                      hovered);
    if (take_.take && take_.take->alignment)
        drawLowConfidenceMarkers(*take_.take->alignment, waveMin, waveMax, xOf, s);
    drawTakeBoundaries(waveMin, waveMax, xOf, secondsPerPixel, activated, active, deactivated,
                       hovered);
    const bool boundaryDrag = take_.drag.active();

    TimelineDrag::Retime& drag = timelineDrag_.retime;
    if (activated && take_.drag.active()) {
        // A boundary drag (drawTakeBoundaries) took the click.
    } else if (activated) {
        if (hoveredEnd >= 0) {
            const TimedSound& t = sounds[hoveredEnd];
            drag = {};
            drag.sound = hoveredEnd;
            drag.mouseX = mouse.x;
            drag.canvasDuration = duration;
            drag.secondsPerPixel = secondsPerPixel;
            drag.startDuration = t.end - t.start;
            if (doc_.inGroup()) doc_.endGroup();
            // A letter by its text; a pause by its kind (its text is ", " or " ").
            const PauseKind pause = pauseKindOf(t.sound.text);
            doc_.beginGroup(t.sound.kind != Sound::Kind::Pause ? "Retime " + t.sound.text
                            : pause == PauseKind::Sentence     ? "Retime the sentence pause"
                            : pause == PauseKind::Comma        ? "Retime the comma pause"
                                                               : "Retime the word pause");
        } else {
            timelineDrag_.scrubbing = true;
            timelineDrag_.scrubStart = playback_.playhead;
        }
    }
    if (active && drag.sound >= 0 && drag.sound < int(sounds.size())) {
        // The duration the mouse asks for, at the drag's own scale: the sound's start may move
        // (an earlier occurrence of the same letter), its length follows the mouse.
        const double wanted =
            drag.startDuration + double(mouse.x - drag.mouseX) * drag.secondsPerPixel;
        if (wanted != drag.asked) {
            drag.asked = wanted;
            const TimedSound& t = sounds[drag.sound];
            Retime r = retimeSound(doc_.library(), *playback_.timeline, std::size_t(drag.sound),
                                   t.start + wanted);
            if (!r.command)
                setStatus(r.whyNot);
            else if (std::abs(r.seconds - (t.end - t.start)) > 1e-9)
                push(std::move(r.command));
        }
    }
    if (active && timelineDrag_.scrubbing && !boundaryDrag) {
        const double t = tOf(mouse.x);
        // Scrubbing with sound: a short grain of the sound at each new place (a device only).
        if (t != playback_.playhead || activated)
            if (const std::optional<PlaybackSound> sound = playbackSound();
                sound && t >= sound->span.start && t < sound->span.end)
                audio_->play(sound->clip, t - sound->span.start, 1.0, kScrubGrainSeconds);
        playback_.playhead = t;
        playback_.playing = false;
        view_.source = FaceSource::Timeline;
    }
    if (deactivated) {
        if (timelineDrag_.retime.sound >= 0 && doc_.inGroup()) doc_.endGroup();
        timelineDrag_.retime = {};
        timelineDrag_.scrubbing = false;
    }

    // The curves of the selected muscle under the waveform.
    drawCurves({x0, curvesTop}, {x1, max.y - 4.0f * s}, view.start, view.end);

    const float px = xOf(playback_.playhead);
    dl->AddLine({px, min.y}, {px, max.y}, IM_COL32(255, 80, 70, 255), 2.0f * s);
    dl->AddTriangleFilled({px - 5 * s, min.y}, {px + 5 * s, min.y}, {px, min.y + 7 * s},
                          IM_COL32(255, 80, 70, 255));
    ui::recordRect("playhead", "playhead", "playhead", {px - 3 * s, min.y}, {px + 3 * s, max.y},
                   playback_.playhead);
    dl->PopClipRect();
}

void Editor::zoomAndPanTimeline(bool hovered, float x0, float x1, double duration) {
    const ImGuiIO& io = ImGui::GetIO();
    const TimelineView::Window view = timelineView_.window(duration);
    const double secondsPerPixel = view.span() / std::max(1.0f, x1 - x0);
    const double atCursor = view.start + double(io.MousePos.x - x0) * secondsPerPixel;
    // Not during a drag of an end or a boundary: their time scale is the one they began with.
    const bool dragging = timelineDrag_.retime.sound >= 0 || take_.drag.active();
    if (hovered && !dragging) {
        // The wheel (and Ctrl+wheel) zooms about the time under the cursor; Shift+wheel and a
        // horizontal wheel pan (a notch: a tenth of the view), as in Audacity and Blender.
        const float panNotches = io.MouseWheelH != 0.0f ? io.MouseWheelH
                                 : io.KeyShift          ? io.MouseWheel
                                                        : 0.0f;
        if (panNotches != 0.0f)
            timelineView_.pan(-double(panNotches) * TimelineView::kPanPerNotch * view.span(),
                              duration);
        else if (io.MouseWheel != 0.0f)
            timelineView_.zoom(std::pow(TimelineView::kWheelFactor, double(io.MouseWheel)),
                               atCursor, duration);
        if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
            timelineDrag_.panning = true;
            timelineDrag_.panX = io.MousePos.x;
        }
    }
    if (timelineDrag_.panning) {
        // A middle-button drag: the time under the pointer stays under it.
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
            timelineDrag_.panning = false;
        } else if (io.MousePos.x != timelineDrag_.panX) {
            timelineView_.pan(-double(io.MousePos.x - timelineDrag_.panX) * secondsPerPixel,
                              duration);
            timelineDrag_.panX = io.MousePos.x;
        }
    }
    // Playing, the view pages along with the playhead.
    if (playback_.playing) timelineView_.reveal(playback_.playhead, duration);
}

// Zooms the timeline by `factor` about the playhead where it shows, else the view's middle.
void Editor::zoomTimeline(double factor) {
    if (!playback_.timeline) return;
    const double duration = std::max(playback_.timeline->duration(), 1e-6);
    const TimelineView::Window view = timelineView_.window(duration);
    const double at = playback_.playhead >= view.start && playback_.playhead <= view.end
                          ? playback_.playhead
                          : 0.5 * (view.start + view.end);
    timelineView_.zoom(factor, at, duration);
}

void Editor::drawWaveform(ImVec2 min, ImVec2 max, double t0, double t1) {
    const std::optional<PlaybackSound> sound = playbackSound();
    if (!sound || max.x - min.x < 2 || max.y - min.y < 4) return;
    const auto begin = std::chrono::steady_clock::now();
    const AudioClip* clip = sound->clip.get();
    const WaveformSummary& summary =
        waveSummary_.get({clip}, [&] { return WaveformSummary(sound->clip); });
    // One column a pixel; the clip's own time is the timeline's less where the clip starts.
    const int width = int(max.x - min.x);
    const std::vector<WaveColumn>& cols = waveColumns_.get(
        {clip, t0 - sound->span.start, t1 - sound->span.start, width},
        [&] { return summary.columns(t0 - sound->span.start, t1 - sound->span.start, width); });
    ImDrawList* dl = ImGui::GetWindowDrawList();
    const float mid = (min.y + max.y) * 0.5f, half = (max.y - min.y) * 0.5f;
    dl->AddLine({min.x, mid}, {max.x, mid}, IM_COL32(70, 90, 80, 255));
    // One axis-aligned quad per column (no anti-aliasing to set up on llvmpipe).
    const ImU32 colour = IM_COL32(120, 200, 150, 255);
    for (int c = 0; c < width; ++c) {
        const WaveColumn& w = cols[std::size_t(c)];
        if (w.high <= w.low && w.high == 0.0f) continue;
        const float top = mid - std::clamp(w.high, -1.0f, 1.0f) * half;
        const float bottom = mid - std::clamp(w.low, -1.0f, 1.0f) * half;
        dl->AddRectFilled({min.x + float(c), top},
                          {min.x + float(c) + 1.0f, std::max(bottom, top + 1.0f)}, colour);
    }
    ui::recordRect("waveform", "waveform", "waveform", min, max,
                   {{"seconds", sound->clip->duration()},
                    {"rate", sound->clip->sampleRate},
                    {"columns", width}});
    waveDrawMs_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
}

void Editor::drawCurves(ImVec2 min, ImVec2 max, double t0, double t1) {
    const PoseLibrary& lib = doc_.library();
    ImDrawList* dl = ImGui::GetWindowDrawList();
    if (max.y - min.y < 12) return;
    if (muscles_.selected < 0 || muscles_.selected >= int(lib.muscles.size())) {
        dl->AddText(min, IM_COL32(150, 150, 150, 255),
                    "Select a muscle to see its amplitude curves");
        return;
    }
    ensureField();
    if (!field_) return;
    // One sample every 6 px, drawn as 1 px lines: every segment of a polyline is triangles
    // llvmpipe sets up one by one (1.5 px lines at 2 px steps cost ~2 ms a frame).
    const int samples = std::clamp(int((max.x - min.x) / 6), 2, 300);
    // Per timeline (the text, the blend and the library's revision make it), muscle and canvas:
    // playback redraws the cached polylines, with no sampling or layout a frame.
    const CurvePolylines& curve = curve_.get(
        {documentSerial_, doc_.revision(), playback_.spokenText, playback_.blend, muscles_.selected,
         samples, playback_.timeline->duration(), t0, t1, min.x, min.y, max.x, max.y},
        [&] {
            // The engine's frame recipe, amplitudes only (no net, no landmarks).
            SamplerOptions amplitudesOnly;
            amplitudesOnly.landmarks = false;
            FrameSampler sampler(*playback_.timeline, *field_, amplitudesOnly);
            std::vector<MuscleActivation> values(samples);
            for (int k = 0; k < samples; ++k) {
                sampler.sample(t0 + (t1 - t0) * k / (samples - 1));
                values[k] = sampler.amplitudes()[muscles_.selected];
            }
            CurvePolylines out;
            for (const MuscleActivation& a : values)
                out.peak =
                    std::max({out.peak, std::abs(a.alpha0), std::abs(a.beta0), std::abs(a.r0)});
            const float mid = (min.y + max.y) * 0.5f, half = (max.y - min.y) * 0.5f - 2.0f;
            out.points.resize(3 * std::size_t(samples));
            for (int c = 0; c < 3; ++c)
                for (int k = 0; k < samples; ++k) {
                    const MuscleActivation& a = values[k];
                    const double v = c == 0 ? a.alpha0 : c == 1 ? a.beta0 : a.r0;
                    out.points[std::size_t(c) * samples + k] = {
                        min.x + (max.x - min.x) * float(k) / float(samples - 1),
                        mid - float(v / out.peak) * half};
                }
            return out;
        });
    const double peak = curve.peak;
    const float mid = (min.y + max.y) * 0.5f;
    dl->AddLine({min.x, mid}, {max.x, mid}, IM_COL32(80, 80, 90, 255));
    const ImU32 colours[] = {IM_COL32(240, 110, 100, 255), IM_COL32(120, 220, 120, 255),
                             IM_COL32(110, 160, 255, 255)};
    for (int c = 0; c < 3; ++c)
        dl->AddPolyline(&curve.points[std::size_t(c) * samples], samples, colours[c], 0,
                        float(scale_));
    char legend[160];
    std::snprintf(legend, sizeof legend, "%s:  α0  β0  r0   (peak %.3f)",
                  lib.muscles[muscles_.selected].name.c_str(), peak);
    dl->AddText({min.x + 2, min.y}, IM_COL32(200, 200, 200, 255), legend);
}

}  // namespace articula::editor
