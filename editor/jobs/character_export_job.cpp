#include "jobs/character_export_job.hpp"

#include "articula/character/character_file_export.hpp"
#include "articula/exchange/gltf_export.hpp"
#include "articula/speech/pipeline.hpp"

namespace articula::editor {

CharacterExportJob::CharacterExportJob(CharacterExportInput input) : input_(std::move(input)) {
    thread_ = std::thread([this] { run(); });
}

CharacterExportJob::~CharacterExportJob() {
    cancel_ = true;
    thread_.join();
}

std::string CharacterExportJob::error() const {
    std::lock_guard lock(mutex_);
    return error_;
}

std::string CharacterExportJob::summary() const {
    std::lock_guard lock(mutex_);
    return summary_;
}

void CharacterExportJob::run() {
    using namespace character;
    const CharacterExportSettings& s = input_.settings;
    CharacterFileExportOptions o;
    if (s.oculus) o.sets.push_back(VisemeSet::Oculus);
    if (s.vrchat) o.sets.push_back(VisemeSet::VRChat);
    if (s.poses) o.sets.push_back(VisemeSet::Poses);
    if (s.arkitMouth) o.sets.push_back(VisemeSet::ArkitMouth);
    o.replace = s.replace;
    o.compress = s.meshopt ? GltfCompression::Meshopt : GltfCompression::None;
    o.progress = [this](double fraction) {
        progress_ = fraction;
        return !cancel_;
    };
    try {
        std::optional<Speech> speech;
        if (s.animation && input_.phrase) {
            speech.emplace(speakExportPhrase(*input_.phrase, input_.character.library));
            o.timeline = &speech->timeline;
            o.animationName = gltfAnimationName(input_.phrase->text);
        }
        const CharacterFileExportResult r =
            exportCharacterFile(input_.character, input_.characterPath, o, input_.output);
        std::string text = std::to_string(r.summary.targets) + " morph targets on " +
                           std::to_string(r.summary.primitives.size()) + " primitives";
        if (r.summary.keys) text += ", " + std::to_string(r.summary.keys) + " keys";
        std::lock_guard lock(mutex_);
        summary_ = text;
    } catch (const ExportCancelled&) {
        cancelled_ = true;
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
    }
    finished_ = true;
}

}  // namespace articula::editor
