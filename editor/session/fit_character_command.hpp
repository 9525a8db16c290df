#pragma once
// A fit (or refit) of the open character as one undo step: it replaces the library with the
// fitted one and the character's fit (its file, bind and deformer) with the new one; undo
// puts both back. The user's roles and landmarks (CharacterSetup) are not touched, so their
// own undo steps before and after the fit stay valid.
#include <memory>
#include <string>

#include "articula/editing/command.hpp"
#include "session/character_document.hpp"

namespace articula::editor {

// `character` must outlive the command (the editor clears the history when it closes it).
std::unique_ptr<Command> makeFitCharacter(CharacterDocument& character, std::string name,
                                          PoseLibrary fittedLibrary, CharacterDocument::Fit fit);

}  // namespace articula::editor
