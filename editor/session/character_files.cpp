// The character as the editor's document: opening a character file (its library is edited, its
// mesh shown), a mesh that moved or changed (asked for, never a silent failure), saving it.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "articula/character/character.hpp"
#include "session/editor.hpp"

namespace articula::editor {

bool Editor::openCharacter(const std::string& path, const std::string& meshPath) {
    const std::string name = std::filesystem::path(path).filename().string();
    try {
        if (meshPath.empty()) {
            const character::CharacterFile file = character::readCharacterFile(path);
            if (auto problem = checkCharacterMesh(file, path)) {
                findMesh_ = {};
                findMesh_.problem = std::move(problem);
                findMesh_.path = findMesh_.problem->meshPath;
                findMesh_.opening = true;
                setStatus(findMesh_.problem->message);
                return false;
            }
        }
        std::unique_ptr<CharacterDocument> opened = CharacterDocument::open(path, meshPath);
        Document doc(opened->file().library, path);
        adoptDocument(std::move(doc));  // closes the character shown before
        character_ = std::move(opened);
        if (character_->meshMoved()) doc_.markUnsaved();  // the new mesh path is to be saved
        settings_.addRecentFile(path);
        saveSettings();
        setStatus("Opened the character " + path + " (its mesh: " + character_->meshPath() + ")");
        return true;
    } catch (const std::exception& e) {
        if (!meshPath.empty()) {
            findMesh_.error = e.what();  // the question stays open: another path may be given
            return false;
        }
        showError("Cannot open " + name, e.what());
    }
    return false;
}

std::string Editor::saveCharacterAs(const std::string& path) {
    if (doc_.inGroup()) doc_.endGroup();
    const std::string before = doc_.path();
    const std::string err =
        doc_.saveWith(path, [this](const PoseLibrary& library, const std::string& where) {
            return character_->save(library, where);
        });
    if (err.empty()) {
        characterHeat_.reset();  // the saved landmarks and roles are measured again
        afterSave(before);
    }
    return err;
}

void Editor::attachCharacterOfDocument() {
    closeCharacter();
    if (doc_.isUntitled() || !character::isCharacterFile(doc_.path())) return;
    try {
        character_ = CharacterDocument::open(doc_.path());
        documentChanged();  // the face follows the character
    } catch (const std::exception& e) {
        showError("The restored library's character cannot be shown", e.what());
    }
}

void Editor::restoreCharacterSetup(const std::string& setup) {
    if (setup.empty()) return;
    if (!character_) {
        // A character not fitted yet has no file: it is made again from its mesh.
        const nlohmann::json j = nlohmann::json::parse(setup, nullptr, false);
        if (!j.is_object() || !j.value("mesh", nlohmann::json()).is_string() ||
            j.value("fitted", true))
            return;
        try {
            character_ = CharacterDocument::fromMesh(j["mesh"].get<std::string>(), doc_.library(),
                                                     doc_.path());
            documentChanged();
        } catch (const std::exception& e) {
            setStatus(std::string("Restored the autosaved library; its character's mesh "
                                  "cannot be read: ") +
                      e.what());
            return;
        }
    }
    const std::string why = character_->restoreSetup(setup);
    setStatus(why.empty()
                  ? "Restored the autosaved character: library, parts and landmarks "
                    "(not saved yet)"
                  : "Restored the autosaved library; its parts and landmarks are not: " + why);
}

void Editor::closeCharacter() {
    clearVisemeStrip();
    character_.reset();
    characterRenderer_.reset();
    characterTint_.reset();
    characterHeat_.reset();
    characterDamage_.reset();
    characterHeatFor_ = ~std::uint64_t(0);
    characterTintFor_ = ~std::uint64_t(0);
    characterDrawn_ = ~std::uint64_t(0);
    characterFitDrawn_ = ~std::uint64_t(0);
    landmarksSeenFor_.reset();
}

}  // namespace articula::editor
