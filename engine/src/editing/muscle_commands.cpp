// Commands that add, remove, rename, mirror and shape muscles (library_commands.hpp).
#include <array>
#include <cmath>
#include <utility>

#include "articula/editing/library_commands.hpp"
#include "articula/head/muscle_field.hpp"
#include "command_support.hpp"

namespace articula {
namespace {

using detail::quoted;

using detail::checkRoomForMuscle;

const Muscle* findTwinOf(const PoseLibrary& lib, const std::string& source) {
    for (const Muscle& m : lib.muscles)
        if (m.mirrorOf == source) return &m;
    return nullptr;
}

// A column that is its own mirror (the midline, or the seam): a twin would coincide.
bool onSelfMirroredColumn(const PoseLibrary& lib, const Muscle& m) {
    const int nu = lib.head.spec.nu;
    return nu > 0 && wrappedDistance(m.centerI, nu - m.centerI, nu) < 1e-9;
}

// Can `source` get a twin (other than `exceptTwin`)?
bool checkMirrorSource(const PoseLibrary& lib, const std::string& source,
                       const std::string& exceptTwin, std::string* why) {
    const Muscle* s = detail::requireMuscle(lib, source, why);
    if (!s) return false;
    if (!s->mirrorOf.empty())
        return cannotRun(why, "Muscle " + quoted(source) + " is itself the mirror of " +
                                  quoted(s->mirrorOf) + "; mirror " + quoted(s->mirrorOf) +
                                  " instead.");
    if (const Muscle* t = findTwinOf(lib, source); t && t->name != exceptTwin)
        return cannotRun(why, "Muscle " + quoted(source) + " already has a mirror twin, " +
                                  quoted(t->name) + ".");
    if (onSelfMirroredColumn(lib, *s))
        return cannotRun(why, "Muscle " + quoted(source) + " is centred on column " +
                                  detail::number(s->centerI) +
                                  ", which is its own mirror: its twin would coincide with it.");
    return true;
}

class AddMuscle final : public Command {
  public:
    explicit AddMuscle(Muscle m) : muscle_(std::move(m)) {}
    std::string name() const override { return "Add muscle " + muscle_.name; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        if (!detail::checkNewMuscleName(lib, muscle_.name, why) || !checkRoomForMuscle(lib, why) ||
            !detail::checkCentre(lib.head, muscle_.centerI, muscle_.centerJ, why) ||
            !detail::checkSigma(muscle_.sigma, why) ||
            !detail::checkMask(lib.head, muscle_.mask, why) ||
            !detail::checkText("The description", muscle_.description, why))
            return false;
        return muscle_.mirrorOf.empty() || checkMirrorSource(lib, muscle_.mirrorOf, {}, why);
    }
    void apply(PoseLibrary& lib) override { lib.muscles.push_back(muscle_); }
    void revert(PoseLibrary& lib) override { lib.muscles.pop_back(); }

  private:
    Muscle muscle_;
};

class DeleteMuscle final : public detail::StructuralCommand {
  public:
    explicit DeleteMuscle(std::string n) : name_(std::move(n)) {}
    std::string name() const override { return "Delete muscle " + name_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        return detail::requireMuscle(lib, name_, why) != nullptr;
    }

  protected:
    void change(PoseLibrary& lib) override {
        for (std::size_t i = 0; i < lib.muscles.size(); ++i)
            if (lib.muscles[i].mirrorOf == name_) detail::bakeTwin(lib, i);
        lib.muscles.erase(lib.muscles.begin() + lib.muscleIndex(name_));
        for (Pose& pose : lib.poses) pose.muscles.erase(name_);
    }

  private:
    std::string name_;
};

class RenameMuscle final : public detail::StructuralCommand {
  public:
    RenameMuscle(std::string from, std::string to) : from_(std::move(from)), to_(std::move(to)) {}
    std::string name() const override { return "Rename muscle " + from_ + " to " + to_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        if (!detail::requireMuscle(lib, from_, why)) return false;
        if (to_ == from_) return cannotRun(why, "The muscle is already named " + quoted(to_) + ".");
        return detail::checkNewMuscleName(lib, to_, why);
    }

  protected:
    void change(PoseLibrary& lib) override {
        detail::findMuscle(lib, from_)->name = to_;
        for (Muscle& m : lib.muscles)
            if (m.mirrorOf == from_) m.mirrorOf = to_;
        for (Pose& pose : lib.poses) {
            auto node = pose.muscles.extract(from_);
            if (node) {
                node.key() = to_;
                pose.muscles.insert(std::move(node));
            }
        }
    }

  private:
    std::string from_, to_;
};

class DuplicateMuscle final : public detail::StructuralCommand {
  public:
    DuplicateMuscle(std::string source, std::string copy)
        : source_(std::move(source)), copy_(std::move(copy)) {}
    std::string name() const override { return "Duplicate muscle " + source_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        const Muscle* s = detail::requireMuscle(lib, source_, why);
        if (!s || !detail::checkNewMuscleName(lib, copy_, why) || !checkRoomForMuscle(lib, why))
            return false;
        // A second twin of the same source would break "one twin per muscle".
        if (!s->mirrorOf.empty())
            return cannotRun(why, "Muscle " + quoted(source_) + " is the mirror of " +
                                      quoted(s->mirrorOf) + "; duplicate " + quoted(s->mirrorOf) +
                                      " instead.");
        return true;
    }

  protected:
    void change(PoseLibrary& lib) override {
        const int i = lib.muscleIndex(source_);
        Muscle copy = lib.muscles[i];
        copy.name = copy_;
        lib.muscles.insert(lib.muscles.begin() + i + 1, std::move(copy));
        for (Pose& pose : lib.poses)
            if (auto it = pose.muscles.find(source_); it != pose.muscles.end())
                pose.muscles[copy_] = it->second;
    }

  private:
    std::string source_, copy_;
};

class CreateMirror final : public detail::StructuralCommand {
  public:
    CreateMirror(std::string source, std::string twin)
        : source_(std::move(source)), twin_(std::move(twin)) {}
    std::string name() const override { return "Mirror muscle " + source_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        return checkMirrorSource(lib, source_, {}, why) &&
               detail::checkNewMuscleName(lib, twin_, why) && checkRoomForMuscle(lib, why);
    }

  protected:
    void change(PoseLibrary& lib) override {
        const int i = lib.muscleIndex(source_);
        Muscle twin;
        twin.name = twin_;
        twin.description = lib.muscles[i].description;
        twin.mirrorOf = source_;
        lib.muscles.insert(lib.muscles.begin() + i + 1, std::move(twin));
    }

  private:
    std::string source_, twin_;
};

class SetMirrorOf final : public detail::StructuralCommand {
  public:
    SetMirrorOf(std::string n, std::string source)
        : name_(std::move(n)), source_(std::move(source)) {}
    std::string name() const override {
        return source_.empty() ? "Unlink mirror " + name_
                               : "Link " + name_ + " as mirror of " + source_;
    }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        const Muscle* m = detail::requireMuscle(lib, name_, why);
        if (!m) return false;
        if (source_.empty()) {
            if (m->mirrorOf.empty())
                return cannotRun(why, "Muscle " + quoted(name_) + " is not a mirror twin.");
            return true;
        }
        if (source_ == name_) return cannotRun(why, "A muscle cannot be the mirror of itself.");
        if (m->mirrorOf == source_)
            return cannotRun(
                why, "Muscle " + quoted(name_) + " already mirrors " + quoted(source_) + ".");
        if (const Muscle* t = findTwinOf(lib, name_))
            return cannotRun(why, "Muscle " + quoted(name_) + " has its own mirror twin, " +
                                      quoted(t->name) + "; a twin cannot have a twin.");
        return checkMirrorSource(lib, source_, name_, why);
    }

  protected:
    void change(PoseLibrary& lib) override {
        const std::size_t i = lib.muscleIndex(name_);
        if (source_.empty()) {
            detail::bakeTwin(lib, i);
            return;
        }
        lib.muscles[i].mirrorOf = source_;
        for (Pose& pose : lib.poses) pose.muscles.erase(name_);  // a twin's come from its source
    }

  private:
    std::string name_, source_;
};

class SetMuscleCentre final : public Command {
  public:
    SetMuscleCentre(std::string n, double i, double j) : name_(std::move(n)), i_(i), j_(j) {}
    std::string name() const override { return "Move muscle " + name_; }
    bool canRun(const PoseLibrary& lib, std::string* why) const override {
        return detail::requireSourceMuscle(lib, name_, "its centre", why) &&
               detail::checkCentre(lib.head, i_, j_, why);
    }
    void apply(PoseLibrary& lib) override {
        Muscle& m = *detail::findMuscle(lib, name_);
        before_ = {m.centerI, m.centerJ};
        m.centerI = i_;
        m.centerJ = j_;
    }
    void revert(PoseLibrary& lib) override {
        Muscle& m = *detail::findMuscle(lib, name_);
        m.centerI = before_.first;
        m.centerJ = before_.second;
    }
    bool mergeWith(const Command& next) override {
        const auto* n = dynamic_cast<const SetMuscleCentre*>(&next);
        if (!n || n->name_ != name_) return false;
        i_ = n->i_;
        j_ = n->j_;
        return true;
    }

  private:
    std::string name_;
    double i_, j_;
    std::pair<double, double> before_;
};

// Locates a field of the named muscle (canRun has checked that it exists).
template <class T>
typename detail::SetFieldCommand<T>::Locate muscleField(std::string name, T Muscle::*field) {
    return [name = std::move(name), field](PoseLibrary& lib) -> T& {
        return detail::findMuscle(lib, name)->*field;
    };
}

}  // namespace

std::unique_ptr<Command> makeAddMuscle(Muscle muscle) {
    return std::make_unique<AddMuscle>(std::move(muscle));
}

std::unique_ptr<Command> makeDeleteMuscle(std::string name) {
    return std::make_unique<DeleteMuscle>(std::move(name));
}

std::unique_ptr<Command> makeRenameMuscle(std::string from, std::string to) {
    return std::make_unique<RenameMuscle>(std::move(from), std::move(to));
}

std::unique_ptr<Command> makeDuplicateMuscle(std::string name, std::string newName) {
    return std::make_unique<DuplicateMuscle>(std::move(name), std::move(newName));
}

std::unique_ptr<Command> makeCreateMirror(std::string name, std::string twinName) {
    return std::make_unique<CreateMirror>(std::move(name), std::move(twinName));
}

std::unique_ptr<Command> makeSetMirrorOf(std::string name, std::string source) {
    return std::make_unique<SetMirrorOf>(std::move(name), std::move(source));
}

std::unique_ptr<Command> makeSetMuscleCentre(std::string name, double centerI, double centerJ) {
    return std::make_unique<SetMuscleCentre>(std::move(name), centerI, centerJ);
}

std::unique_ptr<Command> makeSetMuscleSigma(std::string name, double sigma) {
    auto check = [name](const PoseLibrary& lib, const double& s, std::string* why) {
        return detail::requireSourceMuscle(lib, name, "its sigma", why) &&
               detail::checkSigma(s, why);
    };
    return detail::makeSetField<double>("Set sigma of " + name, "muscle-sigma:" + name,
                                        muscleField(name, &Muscle::sigma), check, sigma);
}

std::unique_ptr<Command> makeSetMuscleMask(std::string name, MuscleMask mask) {
    auto check = [name](const PoseLibrary& lib, const MuscleMask& m, std::string* why) {
        return detail::requireSourceMuscle(lib, name, "its mask", why) &&
               detail::checkMask(lib.head, m, why);
    };
    return detail::makeSetField<MuscleMask>(
        "Set mask of " + name, {}, muscleField(name, &Muscle::mask), check, std::move(mask));
}

std::unique_ptr<Command> makeSetMuscleDescription(std::string name, std::string description) {
    auto check = [name](const PoseLibrary& lib, const std::string& text, std::string* why) {
        return detail::requireMuscle(lib, name, why) != nullptr &&
               detail::checkText("The description", text, why);
    };
    return detail::makeSetField<std::string>(
        "Set description of " + name, "muscle-description:" + name,
        muscleField(name, &Muscle::description), check, std::move(description));
}

std::string mirrorMuscleName(const std::string& name) {
    static const std::array<std::pair<const char*, const char*>, 8> kSides = {{
        {"_left", "_right"},
        {"_Left", "_Right"},
        {"left", "right"},
        {"Left", "Right"},
        {"_L", "_R"},
        {"_l", "_r"},
        {".L", ".R"},
        {".l", ".r"},
    }};
    auto endsWith = [&](const std::string& suffix) {
        return name.size() > suffix.size() &&
               name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    for (const auto& [a, b] : kSides) {
        for (const auto& [from, to] : {std::pair{a, b}, std::pair{b, a}}) {
            const std::string f = from;
            if (endsWith(f)) return name.substr(0, name.size() - f.size()) + to;
        }
    }
    return name + ".mirror";
}

std::string uniqueMuscleName(const PoseLibrary& library, const std::string& base) {
    if (library.muscleIndex(base) < 0) return base;
    for (int k = 2;; ++k) {
        std::string candidate = base + "." + std::to_string(k);
        if (library.muscleIndex(candidate) < 0) return candidate;
    }
}

}  // namespace articula
