#include "session/fit_character_command.hpp"

#include <utility>

namespace articula::editor {
namespace {

// Apply and revert are the same swap: the state held here is always the one not shown.
class FitCharacter final : public Command {
  public:
    FitCharacter(CharacterDocument& character, std::string name, PoseLibrary library,
                 CharacterDocument::Fit fit)
        : character_(character),
          name_(std::move(name)),
          library_(std::move(library)),
          fit_(std::move(fit)) {}
    std::string name() const override { return name_; }
    bool canRun(const PoseLibrary&, std::string* why) const override {
        if (!fit_.scene.deformer) return cannotRun(why, "The fit has no bound character.");
        return true;
    }
    void apply(PoseLibrary& library) override { swap(library); }
    void revert(PoseLibrary& library) override { swap(library); }

  private:
    void swap(PoseLibrary& library) {
        std::swap(library, library_);
        character_.swapFit(fit_);
    }
    CharacterDocument& character_;
    std::string name_;
    PoseLibrary library_;
    CharacterDocument::Fit fit_;
};

}  // namespace

std::unique_ptr<Command> makeFitCharacter(CharacterDocument& character, std::string name,
                                          PoseLibrary fittedLibrary, CharacterDocument::Fit fit) {
    return std::make_unique<FitCharacter>(character, std::move(name), std::move(fittedLibrary),
                                          std::move(fit));
}

}  // namespace articula::editor
