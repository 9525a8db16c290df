// Commands that change the muscle activations of a pose (library_commands.hpp).
#include <stdexcept>

#include "articula/editing/library_commands.hpp"
#include "command_support.hpp"

namespace articula {
namespace {

using detail::quoted;

class SetActivation final : public Command {
  public:
    SetActivation(std::string key, std::string muscle, MuscleActivation value)
        : key_(std::move(key)), muscle_(std::move(muscle)), value_(value) {}

    std::string name() const override { return "Set " + muscle_ + " in " + key_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        return detail::requireShapedPose(lib, key_, why) &&
               detail::requireSourceMuscle(lib, muscle_, "its amplitudes", why) &&
               detail::checkActivation(value_, why);
    }
    void apply(PoseLibrary& lib) override {
        auto& muscles = lib.findPose(key_)->muscles;
        const auto it = muscles.find(muscle_);
        before_ = it == muscles.end() ? std::nullopt : std::optional(it->second);
        muscles[muscle_] = value_;
    }
    void revert(PoseLibrary& lib) override {
        auto& muscles = lib.findPose(key_)->muscles;
        if (before_)
            muscles[muscle_] = *before_;
        else
            muscles.erase(muscle_);
    }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const SetActivation*>(&next);
        if (!n || n->key_ != key_ || n->muscle_ != muscle_) return false;
        value_ = n->value_;
        return true;
    }

  private:
    std::string key_, muscle_;
    MuscleActivation value_;
    std::optional<MuscleActivation> before_;
};

class ResetMuscle final : public Command {
  public:
    ResetMuscle(std::string key, std::string muscle)
        : key_(std::move(key)), muscle_(std::move(muscle)) {}

    std::string name() const override { return "Reset " + muscle_ + " in " + key_; }
    // The muscle itself need not exist: this also clears an entry left for an unknown name.
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        const Pose* pose = detail::requirePose(lib, key_, why);
        if (!pose) return false;
        if (!pose->muscles.count(muscle_))
            return cannotRun(why, "Muscle " + quoted(muscle_) + " is already at rest in pose " +
                                      quoted(key_) + ".");
        return true;
    }
    void apply(PoseLibrary& lib) override {
        auto& muscles = lib.findPose(key_)->muscles;
        before_ = muscles.at(muscle_);
        muscles.erase(muscle_);
    }
    void revert(PoseLibrary& lib) override { lib.findPose(key_)->muscles[muscle_] = before_; }

  private:
    std::string key_, muscle_;
    MuscleActivation before_;
};

class PastePose final : public Command {
  public:
    PastePose(std::string key, std::map<std::string, MuscleActivation> activations)
        : key_(std::move(key)), value_(std::move(activations)) {}

    std::string name() const override { return "Paste pose " + key_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        return detail::requireShapedPose(lib, key_, why) &&
               detail::checkActivations(lib, value_, why);
    }
    void apply(PoseLibrary& lib) override {
        auto& muscles = lib.findPose(key_)->muscles;
        before_ = muscles;
        muscles = value_;
    }
    void revert(PoseLibrary& lib) override { lib.findPose(key_)->muscles = before_; }

  private:
    std::string key_;
    std::map<std::string, MuscleActivation> value_, before_;
};

bool atRest(const MuscleActivation& a) {
    return a.alpha0 == 0 && a.beta0 == 0 && a.r0 == 0 && !a.sigma;
}

class RecordFaceAsPose final : public Command {
  public:
    RecordFaceAsPose(std::string key, std::map<std::string, MuscleActivation> amplitudes)
        : key_(std::move(key)), amplitudes_(std::move(amplitudes)) {}

    std::string name() const override { return "Record face as " + key_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        if (lib.findPose(key_)) {
            if (!detail::requireShapedPose(lib, key_, why)) return false;
        } else {
            if (!detail::checkNewPoseKey(lib, key_, why) || !detail::checkRoomForPose(lib, why))
                return false;
        }
        for (const auto& [name, a] : amplitudes_) {
            if (!detail::requireMuscle(lib, name, why)) return false;
            std::string reason;
            if (!detail::checkActivation(a, &reason))
                return cannotRun(why, "Muscle " + quoted(name) + ": " + reason);
        }
        return true;
    }
    void apply(PoseLibrary& lib) override {
        std::map<std::string, MuscleActivation> recorded;
        for (const auto& [name, a] : amplitudes_)
            if (detail::findMuscle(lib, name)->mirrorOf.empty() && !atRest(a)) recorded[name] = a;
        created_ = !lib.findPose(key_);
        if (created_) {
            Pose pose;
            pose.key = key_;
            pose.muscles = std::move(recorded);
            lib.poses.push_back(std::move(pose));
        } else {
            auto& muscles = lib.findPose(key_)->muscles;
            before_ = std::move(muscles);
            muscles = std::move(recorded);
        }
    }
    void revert(PoseLibrary& lib) override {
        if (created_)
            lib.poses.erase(lib.poses.begin() + lib.poseIndex(key_));
        else
            lib.findPose(key_)->muscles = before_;
    }

  private:
    std::string key_;
    std::map<std::string, MuscleActivation> amplitudes_, before_;
    bool created_ = false;
};

}  // namespace

std::unique_ptr<Command> makeSetActivation(std::string poseKey, std::string muscle,
                                           MuscleActivation value) {
    return std::make_unique<SetActivation>(std::move(poseKey), std::move(muscle), value);
}

std::unique_ptr<Command> makeResetMuscle(std::string poseKey, std::string muscle) {
    return std::make_unique<ResetMuscle>(std::move(poseKey), std::move(muscle));
}

std::unique_ptr<Command> makePastePose(std::string poseKey,
                                       std::map<std::string, MuscleActivation> activations) {
    return std::make_unique<PastePose>(std::move(poseKey), std::move(activations));
}

std::unique_ptr<Command> makeRecordFaceAsPose(std::string poseKey,
                                              std::map<std::string, MuscleActivation> amplitudes) {
    return std::make_unique<RecordFaceAsPose>(std::move(poseKey), std::move(amplitudes));
}

std::unique_ptr<Command> makeRecordFaceAsPose(const PoseLibrary& library, std::string poseKey,
                                              const std::vector<MuscleActivation>& perMuscle) {
    if (perMuscle.size() != library.muscles.size())
        throw std::invalid_argument("makeRecordFaceAsPose: " + std::to_string(perMuscle.size()) +
                                    " amplitudes for " + std::to_string(library.muscles.size()) +
                                    " muscles");
    std::map<std::string, MuscleActivation> byName;
    for (std::size_t i = 0; i < perMuscle.size(); ++i)
        byName[library.muscles[i].name] = perMuscle[i];
    return makeRecordFaceAsPose(std::move(poseKey), std::move(byName));
}

}  // namespace articula
