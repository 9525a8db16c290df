#pragma once
// The whole of `articula export --character` as one call, for the CLI and the editor's Export
// (one path): the character's mesh read (its sha256 checked), the viseme sets' targets made
// by the deformer and faded to their sides, the speech animation of their weights when a
// timeline is given, and the user's file written back with them (character_export.hpp).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/character_export.hpp"
#include "articula/character/speech_animation.hpp"
#include "articula/character/viseme_sets.hpp"
#include "articula/speech/timeline.hpp"

namespace articula::character {

struct CharacterFileExportOptions {
    std::vector<VisemeSet> sets;  // none: oculus
    bool replace = false;
    GltfCompression compress = GltfCompression::None;
    double fps = 30.0;                   // the weights' samples for --blend dominance
    const Timeline* timeline = nullptr;  // the phrase to animate, or none
    std::string animationName = "speech";
    // Called between the steps with the fraction done; false cancels (ExportCancelled).
    std::function<bool(double fraction)> progress;
};

struct CharacterFileExportResult {
    CharacterExportSummary summary;
    std::string meshPath;    // the character's mesh (resolved)
    bool meshIsGltf = true;  // false: OBJ/FBX/DAE in, a new glTF with its geometry out
    std::optional<SpeechAnimation> speech;  // with a timeline
};

struct ExportCancelled : CharacterError {
    ExportCancelled() : CharacterError("the export was cancelled") {}
};
// A timeline was given but no set can carry speech (arkit-mouth alone).
struct NoSpeakingSet : CharacterError {
    NoSpeakingSet()
        : CharacterError(
              "no viseme set can carry speech (arkit-mouth cannot): add oculus, vrchat or "
              "poses, or export without the phrase") {}
};

// Throws CharacterError: the output is the character's own mesh file ("... write the export to
// another file"), a target name already in the file without replace ("... already has a morph
// target X: use --replace to replace it"), NoSpeakingSet, ExportCancelled, or what reading,
// binding and writing throw (character_export.hpp); std::invalid_argument for a library
// without what a set needs; std::runtime_error when the file cannot be written.
CharacterFileExportResult exportCharacterFile(const CharacterFile& character,
                                              const std::string& characterPath,
                                              const CharacterFileExportOptions& options,
                                              const std::filesystem::path& output);

}  // namespace articula::character
