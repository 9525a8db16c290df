// The editor's modal questions and messages: errors, unsaved work, replacing a file.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "articula/io/terminal_text.hpp"
#include "session/editor.hpp"
#include "ui/widgets.hpp"

namespace articula::editor {

// ---- Modals ----------------------------------------------------------------------------------

void Editor::drawModals() {
    const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();
    const float s = float(scale_);
    drawRecordPopup();

    // One modal at a time: a request waits while any popup is open (opening one at the same
    // level would close the other).
    const bool popupOpen = ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId);
    if (modals_.recoveryOpening && !popupOpen) {
        ImGui::OpenPopup("Recover unsaved work?");
        modals_.recoveryOpening = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    if (ui::beginPopupModal("Recover unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        openModal_ = "Recover unsaved work?";
        if (modals_.recovery) {
            const std::time_t t = std::time_t(modals_.recovery->writtenAtMs / 1000);
            char when[64];
            std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
            ImGui::Text("The editor did not close cleanly last time. Autosaved work of");
            ImGui::Text("  %s", modals_.recovery->originalPath.empty()
                                    ? "an untitled library"
                                    : printable(modals_.recovery->originalPath).c_str());
            ImGui::Text("from %s can be restored.", when);
        }
        if (ui::button("Restore", {120 * s, 0})) {
            try {
                adoptDocument(restoreRecovery(*modals_.recovery));
                attachCharacterOfDocument();  // autosaved work on a character stays one
                setStatus("Restored the autosaved library (not saved yet)");
                restoreCharacterSetup(recoveredCharacterSetup(*modals_.recovery));
            } catch (const std::exception& e) {
                showError("Cannot restore the autosaved library", e.what());
            }
            ImGui::CloseCurrentPopup();
        }
        ImGui::SameLine();
        if (ui::button("Discard", {120 * s, 0})) {
            try {
                discardRecoveryFile(*modals_.recovery);
            } catch (const std::exception& e) {
                setStatus(e.what());
            }
            modals_.recovery.reset();
            ImGui::CloseCurrentPopup();
        }
        ui::endPopup();
    }

    if (modals_.confirmOpening && !modals_.recoveryOpening &&
        !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Unsaved changes");
        modals_.confirmOpening = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    if (ui::beginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        openModal_ = "Unsaved changes";
        ImGui::Text("%s has unsaved changes.", doc_.displayName().c_str());
        ImGui::Text("Save them before %s?", modals_.pendingWhat.c_str());
        if (ui::button("Save", {120 * s, 0})) {
            ImGui::CloseCurrentPopup();
            if (doc_.isUntitled()) {
                modals_.runPendingAfterSave = true;
                openFileDialog(FileDialogMode::SaveAs);
            } else if (saveDocument() && modals_.pendingAction) {
                auto action = std::move(modals_.pendingAction);
                modals_.pendingAction = nullptr;
                action();
            }
        }
        ImGui::SameLine();
        if (ui::button("Don't save", {120 * s, 0})) {
            ImGui::CloseCurrentPopup();
            try {
                discardRecovery(doc_);
            } catch (const std::exception&) {
            }
            autosave_.revision.reset();
            if (doc_.inGroup()) doc_.cancelGroup();
            autosave_.givenUp = doc_.revision();
            auto action = std::move(modals_.pendingAction);
            modals_.pendingAction = nullptr;
            if (action) action();
        }
        ImGui::SameLine();
        if (ui::button("Cancel", {120 * s, 0}) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
            modals_.pendingAction = nullptr;
            ImGui::CloseCurrentPopup();
        }
        ui::endPopup();
    }

    drawUnsavedTakeModal();
    drawTakeRecoveryModal();

    if (modals_.errorOpening && !modals_.recoveryOpening && !modals_.confirmOpening &&
        !modals_.takeConfirmOpening && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        ImGui::OpenPopup("Error");
        modals_.errorOpening = false;
    }
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, {0.5f, 0.5f});
    ImGui::SetNextWindowSizeConstraints({300 * s, 0}, {900 * s, 600 * s});
    if (ui::beginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        openModal_ = "Error";
        ImGui::TextUnformatted(modals_.errorTitle.c_str());
        ImGui::Separator();
        ImGui::PushTextWrapPos(860 * s);
        ImGui::TextUnformatted(modals_.errorMessage.c_str());
        ImGui::PopTextWrapPos();
        ui::record("message", "text", modals_.errorMessage);
        if (ui::button("OK", {120 * s, 0}) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE) ||
            ImGui::IsKeyPressed(GLFW_KEY_ENTER))
            ImGui::CloseCurrentPopup();
        ui::endPopup();
    }
    drawFindMeshModal();
}

}  // namespace articula::editor
