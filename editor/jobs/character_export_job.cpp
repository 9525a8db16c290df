#include "jobs/character_export_job.hpp"

#include "articula/character/character_file_export.hpp"
#include "articula/exchange/gltf_export.hpp"
#include "articula/speech/pipeline.hpp"

namespace articula::editor {

namespace {

std::string exportCharacter(const CharacterExportInput& input, JobControl& control) {
    using namespace character;
    const CharacterExportSettings& s = input.settings;
    CharacterFileExportOptions o;
    if (s.oculus) o.sets.push_back(VisemeSet::Oculus);
    if (s.vrchat) o.sets.push_back(VisemeSet::VRChat);
    if (s.poses) o.sets.push_back(VisemeSet::Poses);
    if (s.arkitMouth) o.sets.push_back(VisemeSet::ArkitMouth);
    o.replace = s.replace;
    o.compress = s.meshopt ? GltfCompression::Meshopt : GltfCompression::None;
    o.progress = [&control](double fraction) {
        control.setProgress(fraction);
        return !control.cancelRequested();
    };
    std::optional<Speech> speech;
    if (s.animation && input.phrase) {
        speech.emplace(speakExportPhrase(*input.phrase, input.character.library));
        o.timeline = &speech->timeline;
        o.animationName = gltfAnimationName(input.phrase->text);
    }
    const CharacterFileExportResult r =
        exportCharacterFile(input.character, input.characterPath, o, input.output);
    std::string text = std::to_string(r.summary.targets) + " morph targets on " +
                       std::to_string(r.summary.primitives.size()) + " primitives";
    if (r.summary.keys) text += ", " + std::to_string(r.summary.keys) + " keys";
    return text;
}

}  // namespace

CharacterExportJob::CharacterExportJob(CharacterExportInput input)
    : BackgroundJob(std::move(input), &exportCharacter) {}

}  // namespace articula::editor
