// The viseme strip (a character open): the 15 Oculus visemes as thumbnails of the character's
// mouth, rendered on a worker thread (jobs/viseme_thumbnails_job) whenever the library changed
// and no edit is under way; a click shows that viseme's library pose (the cue map's).
#include <imgui.h>

#include <algorithm>

#include "articula/render/gl.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {
namespace {
constexpr int kThumbWidth = 96, kThumbHeight = 72;
}

void Editor::clearVisemeStrip() {
    for (const auto& e : visemeStrip_)
        if (e.texture) glDeleteTextures(1, &e.texture);
    visemeStrip_.clear();
    visemeStripFor_.reset();
}

void Editor::updateVisemeStrip() {
    if (visemeJob_ && visemeJob_->finished()) {
        const std::unique_ptr<VisemeThumbnailsJob> job = std::move(visemeJob_);
        if (!job->error().empty()) {
            visemeStripError_ = job->error();
        } else if (character_) {
            visemeStripError_.clear();
            for (const auto& e : visemeStrip_)
                if (e.texture) glDeleteTextures(1, &e.texture);
            visemeStrip_.clear();
            for (VisemeThumbnail& t : job->take()) {
                VisemeStripEntry e{t.name, t.poseKey, 0};
                glGenTextures(1, &e.texture);
                glBindTexture(GL_TEXTURE_2D, e.texture);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
                glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
                glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, t.image.width, t.image.height, 0, GL_RGB,
                             GL_UNSIGNED_BYTE, t.image.rgb.data());
                visemeStrip_.push_back(std::move(e));
            }
            glBindTexture(GL_TEXTURE_2D, 0);
        }
    }
    if (!character_ || !character_->fitted() || visemeJob_ || doc_.inGroup()) return;
    const auto key = std::make_tuple(documentSerial_, doc_.revision());
    if (visemeStripFor_ == key) return;
    visemeStripFor_ = key;
    character::CharacterFile file = character_->file();
    file.library = doc_.library();  // the poses as they are now
    visemeJob_ =
        std::make_unique<VisemeThumbnailsJob>(std::move(file), *character_->scene().mesh,
                                              character_->meshPath(), kThumbWidth, kThumbHeight);
}

void Editor::drawVisemeStrip() {
    if (!character_ || !character_->fitted()) return;
    const float s = float(scale_);
    const ImVec2 size{kThumbWidth * 0.6f * s, kThumbHeight * 0.6f * s};
    // As many a row as the viewport is wide (all 15 in one row from about 1000 pixels).
    const ImGuiStyle& style = ImGui::GetStyle();
    const float cell = size.x + 2 * (2 * s) + style.ItemSpacing.x;
    const int perRow =
        std::max(1, int((ImGui::GetContentRegionAvail().x + style.ItemSpacing.x) / cell));
    const int count = std::max<int>(1, int(visemeStrip_.size()));
    const int rows = (count + perRow - 1) / perRow;
    const float rowH = size.y + 2 * (2 * s) + style.ItemSpacing.y;
    ui::beginChild("visemes", {0, rows * rowH}, false, ImGuiWindowFlags_NoScrollbar);
    if (visemeStrip_.empty()) {
        ImGui::TextDisabled("%s", visemeStripError_.empty()
                                      ? "Rendering the visemes…"
                                      : ("Visemes: " + visemeStripError_).c_str());
    }
    const Pose* shown = shownPose();
    for (std::size_t k = 0; k < visemeStrip_.size(); ++k) {
        const VisemeStripEntry& e = visemeStrip_[k];
        if (k % std::size_t(perRow)) ImGui::SameLine();
        ImGui::PushID(int(k));
        const bool current = shown && shown->key == e.poseKey && view_.source == FaceSource::Pose;
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.9f, 0.75f, 0.2f, 1.0f));
        const bool clicked =
            ImGui::ImageButton(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(e.texture)),
                               size, {0, 0}, {1, 1}, int(2 * s));
        if (current) ImGui::PopStyleColor();
        ui::recordRect(e.name, e.name, "button", ImGui::GetItemRectMin(), ImGui::GetItemRectMax(),
                       e.poseKey);
        if (ImGui::IsItemHovered()) ui::tooltip((e.name + ": pose " + e.poseKey).c_str());
        if (clicked && doc_.library().findPose(e.poseKey)) selectPose(e.poseKey);
        ImGui::PopID();
    }
    ui::endChild();
}

}  // namespace articula::editor
