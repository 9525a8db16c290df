#include "jobs/fit_job.hpp"

#include "articula/character/character.hpp"
#include "articula/character/character_fit.hpp"

namespace articula::editor {

namespace {

character::FitFigures fit(const FitJobInput& input, JobControl& control) {
    character::FitOptions o;
    o.characterPath = input.characterPath;
    o.progress = [&control](double fraction, std::string_view step) {
        control.setProgress(fraction);
        control.setStep(step);
        return !control.cancelRequested();
    };
    const character::FittedCharacter fitted =
        input.mesh ? character::fitCharacterFrom(*input.mesh, input.landmarks, input.library, o)
                   : character::fitCharacter(input.meshPath, input.library, o);
    character::saveCharacterFile(fitted.file, input.characterPath);
    return fitted.file.figures;
}

}  // namespace

FitJob::FitJob(FitJobInput input) : BackgroundJob(std::move(input), &fit) {}

}  // namespace articula::editor
