// Export: a PNG of the view (rendered offscreen at the viewport's size), the parameter track of
// the phrase (JSON or CSV, sampled by the engine's writeTrack, as `articula say` writes it), and
// a video of the phrase, rendered in this process on a worker thread (video_job.hpp) with a
// progress window and Cancel.
#include <imgui_internal.h>  // BringWindowToDisplayFront

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "articula/align/take.hpp"
#include "articula/io/atomic_file.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/framebuffer.hpp"
#include "articula/render/gl.hpp"
#include "articula/render/image.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/speech/track_export.hpp"
#include "articula/speech/track_writer.hpp"
#include "jobs/video_job.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {

constexpr double kTrackFps = 30.0;

}  // namespace

std::optional<ExportPhrase> Editor::exportPhrase(std::string* whyNot) const {
    ExportPhrase phrase;
    phrase.speech = speechOptions();
    if (!take_.take) {
        phrase.text = playback_.spokenText.empty() ? playback_.text : playback_.spokenText;
        return phrase;
    }
    if (!take_.take->alignment) {
        if (whyNot)
            *whyNot =
                "The take is not aligned yet: Playback > Align it first (the export follows "
                "the take: its timing and its recording).";
        return std::nullopt;
    }
    phrase.text = take_.take->transcript;
    phrase.speech.source = SoundSourceKind::Recording;  // as takeTimeline() and the CLI's --audio
    phrase.speech.restPadding = 0.0;
    phrase.alignment = take_.take->alignment;
    phrase.recording = take_.recording;
    phrase.recordingPath =
        take_.path.empty() ? take_.take->recording : recordingPath(take_.path, *take_.take);
    return phrase;
}

bool Editor::exportPng(const std::string& path) {
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    const int w = std::max(16, int((view_.canvasMax.x - view_.canvasMin.x) * scale.x));
    const int h = std::max(16, int((view_.canvasMax.y - view_.canvasMin.y) * scale.y));
    try {
        render::Framebuffer fb(w, h);
        fb.bind();
        updateMarkers();
        render::DrawOptions o;
        o.controlNet = view_.showNet || view_.tool == Tool::Grid;
        o.overlay = view_.showHeat && muscles_.selected >= 0;
        o.markers = view_.showMarkers;
        scene_->draw(view_.camera, w, h, o);
        const render::Image image = fb.read();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        render::writePng(path, image);
    } catch (const std::exception& e) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        dialog_.error = e.what();
        return false;
    }
    setStatus("Wrote " + path + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    return true;
}

bool Editor::exportTrack(const std::string& path, bool csv) {
    try {
        const PoseLibrary& lib = doc_.library();
        const std::optional<ExportPhrase> phrase = exportPhrase(&dialog_.error);
        if (!phrase) return false;
        const Speech speech = speakExportPhrase(*phrase, lib);
        const PoseField field(lib);
        const TrackHeader header =
            makeTrackHeader(lib, speech.timeline, kTrackFps, doc_.displayName());
        std::ostringstream out;
        const auto writer = makeTrackWriter(csv ? TrackFormat::Csv : TrackFormat::Json, out);
        const std::size_t frames = writeTrack(speech.timeline, field, header, *writer);
        writeFileAtomically(path, out.str());
        setStatus("Wrote " + path + " (" + std::to_string(frames) + " frames)");
        return true;
    } catch (const std::exception& e) {
        dialog_.error = e.what();
        return false;
    }
}

bool Editor::exportVideo(const std::string& path) {
    if (videoJob_) {
        dialog_.error = "A video is being exported already: wait for it or cancel it.";
        return false;
    }
    if (render::frameSinkKind(path) != render::FrameSinkKind::Video) {
        dialog_.error = "'" + path + "' is not a video: use .mp4, .mkv or .mov";
        return false;
    }
    std::optional<ExportPhrase> phrase = exportPhrase(&dialog_.error);
    if (!phrase) return false;
    VideoJobInput input;
    input.library = doc_.library();  // the library as it is now, unsaved edits included
    input.phrase = std::move(*phrase);
    input.output = path;
    videoJob_ = std::make_unique<VideoJob>(std::move(input));
    setStatus("Rendering " + path + "…");
    return true;
}

void Editor::pollVideoJob() {
    if (!videoJob_ || !videoJob_->finished()) return;
    const std::unique_ptr<VideoJob> job = std::move(videoJob_);
    if (!job->error().empty())
        showError("Export of the video " + job->output() + " failed", job->error());
    else if (job->cancelled())
        setStatus("Cancelled the video " + job->output() + " (nothing written)");
    else {
        setStatus("Wrote " + job->output() + " (" + std::to_string(job->framesTotal()) + " frames" +
                  (job->withSound() ? ", with sound" : "") + ")");
        rememberExportDirectory(job->output());
    }
}

void Editor::drawVideoProgress() {
    if (!videoJob_) return;
    const float s = float(scale_);
    const ImGuiViewport* view = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos({view->Pos.x + view->Size.x * 0.5f, view->Pos.y + 60.0f * s},
                            ImGuiCond_Always, {0.5f, 0.0f});
    ImGui::SetNextWindowSize({420.0f * s, 0.0f});
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoSavedSettings;
    if (ui::begin("Export video", nullptr, flags)) {
        ImGui::BringWindowToDisplayFront(ImGui::GetCurrentWindow());  // over the tiles
        const std::size_t done = videoJob_->framesDone(), total = videoJob_->framesTotal();
        const float fraction = total ? float(done) / float(total) : 0.0f;
        ImGui::TextUnformatted(videoJob_->output().c_str());
        char overlay[64];
        std::snprintf(overlay, sizeof overlay, "frame %zu / %zu", done, total);
        ImGui::ProgressBar(fraction, {-1.0f, 0.0f}, overlay);
        ui::record("progress", "progress", {{"done", done}, {"total", total}});
        if (ui::button("Cancel")) videoJob_->cancel();
    }
    ui::end();
}

}  // namespace articula::editor
