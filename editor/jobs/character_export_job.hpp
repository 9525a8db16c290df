#pragma once
// Export the character to the user's own file (Export > Character with visemes…) on a worker
// thread: `articula export --character`'s options and its one engine call
// (character/character_file_export.hpp), from copies of the character file (with the library
// as it is now, unsaved edits included) and of the phrase taken when it starts. The file is
// written atomically once complete: a cancelled or failed export leaves the old file (or none).
#include <optional>
#include <string>

#include "articula/character/character.hpp"
#include "articula/character/character_export.hpp"
#include "jobs/background_job.hpp"
#include "jobs/video_job.hpp"  // ExportPhrase

namespace articula::editor {

// What the dialog asks (defaults as `articula export --character`).
struct CharacterExportSettings {
    bool oculus = true, vrchat = false, poses = false, arkitMouth = false;
    bool animation = false;  // the phrase's animation of the weights
    bool replace = false;    // names already in the file are replaced instead of refused
    bool meshopt = false;    // --compress meshopt
};

struct CharacterExportInput {
    character::CharacterFile character;  // a copy, its library the document's
    std::string characterPath;           // where the mesh is resolved from
    std::optional<ExportPhrase> phrase;  // with settings.animation
    std::string output;
    CharacterExportSettings settings;
};

// Its result is the summary ("15 morph targets on 2 primitives, 38 keys").
class CharacterExportJob : public BackgroundJob<CharacterExportInput, std::string> {
  public:
    explicit CharacterExportJob(CharacterExportInput input);  // starts the thread
    const std::string& summary() const { return result(); }   // after success
    const std::string& output() const { return input().output; }
};

}  // namespace articula::editor
