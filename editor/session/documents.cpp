// The open library: new, open, save, save as, the title, the question before unsaved work is
// dropped, errors and the status line.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <filesystem>

#include "articula/character/character.hpp"
#include "articula/io/terminal_text.hpp"
#include "session/editor.hpp"

namespace {

std::string fileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

}  // namespace

namespace articula::editor {

// ---- Documents -------------------------------------------------------------------------------

void Editor::updateTitle() {
    const std::string t = doc_.title();
    if (t != title_) {
        title_ = t;
        glfwSetWindowTitle(window_, title_.c_str());
    }
}

void Editor::newDocument() {
    closeCharacter();
    adoptDocument(Document());
    setStatus("New library");
}

bool Editor::openDocument(const std::string& path) {
    if (character::isCharacterFile(path)) return openCharacter(path);
    try {
        Document opened = Document::open(path);
        const std::size_t warnings = opened.loadWarnings().size();
        closeCharacter();
        adoptDocument(std::move(opened));
        settings_.addRecentFile(path);
        saveSettings();
        setStatus("Opened " + path +
                  (warnings ? " (" + std::to_string(warnings) + " warnings)" : std::string()));
        return true;
    } catch (const LibraryLoadError& e) {
        showError("Cannot open " + fileName(path), e.what());
    } catch (const std::exception& e) {
        showError("Cannot open " + fileName(path), e.what());
    }
    return false;
}

void Editor::adoptDocument(Document doc) {
    closeCharacter();  // another document: openCharacter sets its character after this
    doc_ = std::move(doc);
    autosave_.givenUp.reset();  // another document's revisions
    documentChanged();
}

void Editor::documentChanged() {
    ++documentSerial_;
    const PoseLibrary& lib = doc_.library();
    poses_.selected =
        lib.findPose(kRestPoseKey) || lib.poses.empty() ? kRestPoseKey : lib.poses.front().key;
    for (const Pose& p : lib.poses)
        if (p.key != kRestPoseKey) {
            poses_.selected = p.key;
            break;
        }
    muscles_.selected = lib.muscles.empty() ? -1 : 0;
    grid_.selected.clear();
    compare_.key.clear();
    compare_.mode = CompareMode::Off;
    view_.source = FaceSource::Pose;
    playback_.timeline.reset();
    playback_.audio.reset();
    // The library's own sound source (its "sound_source"), where this build can use it.
    playback_.source = preferredSoundSource(lib);
    if (playback_.source == SoundSourceKind::Espeak && !espeakUsable())
        playback_.source = SoundSourceKind::LetterRules;
    field_.reset();
    playback_.playing = false;
    playback_.playhead = 0.0;
    autosave_.revision.reset();
    // The derived data is keyed by documentSerial_ too: it follows without resets.
    if (!playback_.spokenText.empty()) rebuildTimeline();
}

bool Editor::saveDocument() {
    if (doc_.isUntitled()) {
        openFileDialog(FileDialogMode::SaveAs);
        return false;
    }
    if (doc_.inGroup()) doc_.endGroup();
    if (!character_ && character::isCharacterFile(doc_.path())) {
        // A bare library written over a character file would lose its mesh, parts and fit.
        showError("Cannot save " + doc_.displayName(),
                  doc_.path() +
                      " is a character file, but its character is not open (its mesh could not "
                      "be read): save the library under another name with Save As.");
        return false;
    }
    const std::string err = character_ ? saveCharacterAs(doc_.path()) : doc_.save();
    if (character_ && err.empty()) return true;
    if (!err.empty()) {
        showError("Cannot save " + doc_.displayName(), err);
        return false;
    }
    afterSave(doc_.path());
    return true;
}

void Editor::afterSave(const std::string& previousPath) {
    // The saved file holds the work now: its recovery files (under the old name too) go.
    try {
        discardRecovery(previousPath);
        if (previousPath != doc_.path()) discardRecovery(doc_);
    } catch (const std::exception& e) {
        setStatus(e.what());
    }
    autosave_.revision.reset();
    settings_.addRecentFile(doc_.path());
    saveSettings();
    setStatus("Saved " + doc_.path());
}

bool Editor::saveDocumentAs(const std::string& path) {
    if (doc_.inGroup()) doc_.endGroup();
    const std::string before = doc_.path();
    if (character_) {
        const std::string err = saveCharacterAs(path);
        if (!err.empty()) dialog_.error = err;
        return err.empty();
    }
    const std::string err = doc_.saveAs(path);
    if (!err.empty()) {
        dialog_.error = err;
        return false;
    }
    afterSave(before);
    return true;
}

void Editor::guardUnsaved(const std::string& what, std::function<void()> action) {
    if (!doc_.isDirty()) {
        action();
        return;
    }
    modals_.pendingWhat = what;
    modals_.pendingAction = std::move(action);
    modals_.confirmOpening = true;
}

void Editor::showError(const std::string& title, const std::string& message) {
    modals_.errorTitle = title;
    modals_.errorMessage = printable(message, Newlines::Keep);  // may quote the file's text
    modals_.errorOpening = true;
    setStatus(title);
}

void Editor::setStatus(const std::string& message) {
    status_.message = printable(message, Newlines::Keep);  // may quote the file's text
    status_.time = glfwGetTime();
    status_.describes.reset();
}

void Editor::setUndoStatus(const std::string& message) {
    setStatus(message);
    status_.describes = std::make_tuple(documentSerial_, doc_.revision(), take_.revision);
}

std::string Editor::statusShown() const {
    if (status_.describes &&
        *status_.describes != std::make_tuple(documentSerial_, doc_.revision(), take_.revision))
        return "";
    return status_.message;
}

}  // namespace articula::editor
