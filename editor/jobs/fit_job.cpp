#include "jobs/fit_job.hpp"

#include "articula/character/character.hpp"
#include "articula/character/character_fit.hpp"

namespace articula::editor {

namespace {

FitJobResult fit(const FitJobInput& input, JobControl& control) {
    character::FitOptions o;
    o.characterPath = input.characterPath;
    o.progress = [&control](double fraction, std::string_view step) {
        control.setProgress(fraction);
        control.setStep(step);
        return !control.cancelRequested();
    };
    character::FittedCharacter fitted =
        input.mesh ? character::fitCharacterFrom(*input.mesh, input.landmarks, input.library, o)
                   : character::fitCharacter(input.meshPath, input.library, o);
    FitJobResult result;
    result.figures = fitted.file.figures;
    // A mesh given: the editor takes the result as an undo step and saves it itself.
    if (input.mesh)
        result.fitted = std::move(fitted);
    else
        character::saveCharacterFile(fitted.file, input.characterPath);
    return result;
}

}  // namespace

FitJob::FitJob(FitJobInput input) : BackgroundJob(std::move(input), &fit) {}

}  // namespace articula::editor
