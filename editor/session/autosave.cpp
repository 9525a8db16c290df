// Autosave (recovery files for the library and the take) and saving the settings.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "session/editor.hpp"

namespace articula::editor {

// ---- Autosave and settings -------------------------------------------------------------------

void Editor::autosave(double now) {
    if (autosave_.givenUp == doc_.revision()) return;  // answered Don't save
    if (!doc_.isDirty()) {
        // Undone back to the saved state: the recovery file holds nothing worth offering.
        if (autosave_.revision) {
            try {
                discardRecovery(doc_);
            } catch (const std::exception&) {
            }
            autosave_.revision.reset();
        }
        return;
    }
    if (autosave_.revision == doc_.revision() ||
        now - autosave_.lastWrite < AutosaveState::kSeconds)
        return;
    autosave_.lastWrite = now;
    try {
        // A character's parts and landmarks are edits too: kept with the library.
        writeRecovery(doc_, character_ ? character_->setupJson() : "");
        autosave_.revision = doc_.revision();
    } catch (const std::exception& e) {
        setStatus(std::string("autosave failed: ") + e.what());
    }
}

void Editor::saveSettings() {
    if (settingsPath_.empty()) return;
    WindowPlacement& w = settings_.window;
    w.maximized = glfwGetWindowAttrib(window_, GLFW_MAXIMIZED) != 0;
    if (!w.maximized) {
        glfwGetWindowSize(window_, &w.width, &w.height);
        glfwGetWindowPos(window_, &w.x, &w.y);
        w.positioned = true;
    }
    w.width = std::max(1, w.width);
    w.height = std::max(1, w.height);
    settings_.lastLibrary = doc_.path();
    std::size_t size = 0;
    const char* ini = ImGui::SaveIniSettingsToMemory(&size);
    settings_.imguiLayout.assign(ini, size);
    try {
        saveEditorSettings(settings_, settingsPath_);
    } catch (const std::exception& e) {
        setStatus(e.what());
    }
}

}  // namespace articula::editor
