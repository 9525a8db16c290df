#include "jobs/fit_job.hpp"

#include "articula/character/character.hpp"
#include "articula/character/character_fit.hpp"

namespace articula::editor {

FitJob::FitJob(FitJobInput input) : input_(std::move(input)) {
    thread_ = std::thread([this] { run(); });
}

FitJob::~FitJob() {
    cancel_ = true;
    thread_.join();
}

std::string FitJob::step() const {
    std::lock_guard lock(mutex_);
    return step_;
}

std::string FitJob::error() const {
    std::lock_guard lock(mutex_);
    return error_;
}

void FitJob::run() {
    character::FitOptions o;
    o.characterPath = input_.characterPath;
    o.progress = [this](double fraction, std::string_view step) {
        progress_ = fraction;
        std::lock_guard lock(mutex_);
        step_ = std::string(step);
        return !cancel_;
    };
    try {
        character::FittedCharacter fitted =
            input_.mesh
                ? character::fitCharacterFrom(*input_.mesh, input_.landmarks, input_.library, o)
                : character::fitCharacter(input_.meshPath, input_.library, o);
        // A mesh given: the editor takes the result as an undo step and saves it itself.
        if (!input_.mesh) character::saveCharacterFile(fitted.file, input_.characterPath);
        figures_ = fitted.file.figures;  // read by the editor only after finished_
        if (input_.mesh) fitted_ = std::move(fitted);
    } catch (const character::FitCancelled&) {
        cancelled_ = true;
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
    }
    finished_ = true;
}

}  // namespace articula::editor
