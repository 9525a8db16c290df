// Undo and edits: every change is a Command on the document (or the take); one continuous edit
// (a slider drag) is one step; Esc cancels a drag in progress.
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>  // GetActiveID, ClearActiveID: Esc ends a drag

#include "session/editor.hpp"

namespace articula::editor {

// ---- Esc --------------------------------------------------------------------------------------

void Editor::cancelDragOnEscape() {
    const ImGuiIO& io = ImGui::GetIO();
    // A text field (a slider typed into with Ctrl+click too) reverts on Esc by itself.
    if (!ImGui::IsKeyPressed(GLFW_KEY_ESCAPE, false) || io.WantTextInput) return;
    if (ImGui::GetActiveID() == 0 || !ImGui::IsAnyMouseDown()) return;
    if (doc_.inGroup()) doc_.cancelGroup();
    cancelTakeDrag();
    if (view_.gesture.kind == ViewportGesture::Kind::Orbit ||
        view_.gesture.kind == ViewportGesture::Kind::Pan)
        view_.camera = view_.gesture.camera;
    if (timelineDrag_.scrubbing) playback_.playhead = timelineDrag_.scrubStart;
    view_.gesture.kind = ViewportGesture::Kind::None;
    timelineDrag_.retime = {};
    timelineDrag_.scrubbing = false;
    ImGui::ClearActiveID();
    setStatus("Drag cancelled");
}

// ---- Undo and edits --------------------------------------------------------------------------

bool Editor::push(std::unique_ptr<Command> command) {
    std::string why;
    if (doc_.push(std::move(command), &why)) {
        take_.lastEdited = false;  // Undo undoes the library's step first
        return true;
    }
    setStatus(why);
    return false;
}

void Editor::continuousEdit(const std::string& name, bool changed,
                            const std::function<std::unique_ptr<Command>()>& make) {
    if (ImGui::IsItemActivated()) {
        if (doc_.inGroup()) doc_.endGroup();
        doc_.beginGroup(name);
    }
    if (changed) push(make());
    if (ImGui::IsItemDeactivated() && doc_.inGroup()) doc_.endGroup();
}

bool Editor::undoesTake() const {
    return take_.take && take_.lastEdited && take_.history.canUndo();
}

bool Editor::redoesTake() const {
    return take_.take && take_.lastEdited && take_.history.canRedo();
}

void Editor::undo() {
    if (doc_.inGroup() || take_.history.inGroup()) return;
    if (undoesTake()) {
        const std::string name = take_.history.undoName();
        if (take_.history.undo(*take_.take)) {
            ++take_.revision;
            setUndoStatus("Undid " + name);
        }
        return;
    }
    const std::string name = doc_.undoName();
    if (doc_.undo()) setUndoStatus("Undid " + name);
}

void Editor::redo() {
    if (doc_.inGroup() || take_.history.inGroup()) return;
    if (redoesTake()) {
        const std::string name = take_.history.redoName();
        if (take_.history.redo(*take_.take)) {
            ++take_.revision;
            setUndoStatus("Redid " + name);
        }
        return;
    }
    const std::string name = doc_.redoName();
    if (doc_.redo()) setUndoStatus("Redid " + name);
}

}  // namespace articula::editor
