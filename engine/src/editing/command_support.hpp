#pragma once
// Shared pieces of the library commands (library_commands.hpp): the checks behind canRun()
// with their user-facing messages, a generic "set one field" command and a snapshot of the
// parts of a library that structural edits touch. Private to engine/src.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "articula/editing/command.hpp"
#include "articula/head/pose_library.hpp"

namespace articula::detail {

// "\"name\"", for messages.
std::string quoted(const std::string& s);
// A number as a user reads it (as the loader's messages show it: up to 9 digits).
std::string number(double x);

// Each check applies a rule of library_rules.hpp, the loader's, and on a refusal sets *why to
// a sentence naming `what`, e.g. checkName("A muscle name", "", why): "A muscle name must not
// be empty."
bool checkRule(const std::string& what, const std::string& problem, std::string* why);
bool checkName(const std::string& what, const std::string& name, std::string* whyNot);
bool checkText(const std::string& what, const std::string& text, std::string* whyNot);

const Muscle* findMuscle(const PoseLibrary& lib, const std::string& name);
Muscle* findMuscle(PoseLibrary& lib, const std::string& name);

// The muscle, or null with "There is no muscle "x" in the library."
const Muscle* requireMuscle(const PoseLibrary& lib, const std::string& name, std::string* why);
// As requireMuscle, and refuses a mirror twin: "Muscle "x_R" mirrors "x_L": edit "x_L"
// instead (its alpha0 is negated for "x_R")." `what` names the edit ("its amplitudes").
const Muscle* requireSourceMuscle(const PoseLibrary& lib, const std::string& name,
                                  const std::string& what, std::string* why);
const Pose* requirePose(const PoseLibrary& lib, const std::string& key, std::string* why);
// As requirePose, and refuses a pose that keeps the previous shape (its muscles are ignored).
const Pose* requireShapedPose(const PoseLibrary& lib, const std::string& key, std::string* why);

// A key no pose and no alias uses yet (and a valid name).
bool checkNewPoseKey(const PoseLibrary& lib, const std::string& key, std::string* why);
bool checkNewMuscleName(const PoseLibrary& lib, const std::string& name, std::string* why);

// Room for one more muscle / pose (library_rules.hpp's counts).
bool checkRoomForMuscle(const PoseLibrary& lib, std::string* why);
bool checkRoomForPose(const PoseLibrary& lib, std::string* why);

// Times (rules::checkDuration, > 0, or rules::checkHoldOrPause, >= 0 when zeroAllowed).
// `what` is e.g. "The duration".
bool checkSeconds(const std::string& what, double s, bool zeroAllowed, std::string* why);
// alpha0, beta0, r0 and the sigma override.
bool checkActivation(const MuscleActivation& a, std::string* why);
// Every entry names an existing non-twin muscle and has valid values.
bool checkActivations(const PoseLibrary& lib,
                      const std::map<std::string, MuscleActivation>& activations, std::string* why);
bool checkCentre(const HeadModel& head, double i, double j, std::string* why);
bool checkSigma(double sigma, std::string* why);
bool checkMask(const HeadModel& head, const MuscleMask& mask, std::string* why);

// The twin activation of a source activation: alpha0 negated.
MuscleActivation mirrored(MuscleActivation a);
// Makes muscles[twinIndex] an independent muscle that deforms every pose exactly as it did as
// a twin: resolved geometry stored, the source's activations (alpha0 negated) copied into
// every pose, mirrorOf cleared. No-op for a muscle that is not a resolvable twin.
void bakeTwin(PoseLibrary& lib, std::size_t twinIndex);

// The muscles, poses, aliases and fallback pose of a library: what structural edits change.
struct LibraryParts {
    std::vector<Muscle> muscles;
    std::vector<Pose> poses;
    std::map<std::string, std::string> aliases;
    std::string fallbackPose;

    static LibraryParts of(const PoseLibrary& lib) {
        return {lib.muscles, lib.poses, lib.aliases, lib.fallbackPose};
    }
    void restore(PoseLibrary& lib) const {
        lib.muscles = muscles;
        lib.poses = poses;
        lib.aliases = aliases;
        lib.fallbackPose = fallbackPose;
    }
};

// A structural edit undone by restoring a snapshot of LibraryParts taken before it.
class StructuralCommand : public Command {
  public:
    void apply(PoseLibrary& lib) final {
        before_ = LibraryParts::of(lib);
        change(lib);
    }
    void revert(PoseLibrary& lib) final { before_.restore(lib); }

  protected:
    virtual void change(PoseLibrary& lib) = 0;

  private:
    LibraryParts before_;
};

// Sets one field that `locate` finds (canRun's `check` has made sure it exists). Commands with
// the same non-empty mergeKey coalesce: the merged command keeps the first old value and
// takes the latest new value.
template <class T>
class SetFieldCommand final : public Command {
  public:
    using Locate = std::function<T&(PoseLibrary&)>;
    using Check = std::function<bool(const PoseLibrary&, const T&, std::string*)>;

    SetFieldCommand(std::string name, std::string mergeKey, Locate locate, Check check, T value)
        : name_(std::move(name)),
          mergeKey_(std::move(mergeKey)),
          locate_(std::move(locate)),
          check_(std::move(check)),
          value_(std::move(value)) {}

    std::string name() const override { return name_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        return check_(lib, value_, why);
    }
    void apply(PoseLibrary& lib) override {
        T& field = locate_(lib);
        before_ = field;
        field = value_;
    }
    void revert(PoseLibrary& lib) override { locate_(lib) = before_; }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const SetFieldCommand*>(&next);
        if (!n || mergeKey_.empty() || n->mergeKey_ != mergeKey_) return false;
        value_ = n->value_;
        return true;
    }

  private:
    std::string name_, mergeKey_;
    Locate locate_;
    Check check_;
    T value_;
    T before_{};
};

template <class T>
std::unique_ptr<Command> makeSetField(std::string name, std::string mergeKey,
                                      typename SetFieldCommand<T>::Locate locate,
                                      typename SetFieldCommand<T>::Check check, T value) {
    return std::make_unique<SetFieldCommand<T>>(std::move(name), std::move(mergeKey),
                                                std::move(locate), std::move(check),
                                                std::move(value));
}

}  // namespace articula::detail
