#include "articula/editing/character_commands.hpp"

#include <cmath>
#include <optional>
#include <utility>

namespace articula {
namespace {

using character::FaceLandmarks;
using character::PartRole;

std::string quoted(const std::string& s) {
    return "\"" + s + "\"";
}

int landmarkSlot(const std::string& name) {
    const auto names = character::namedLandmarks(FaceLandmarks{});
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k].first == name) return int(k);
    return -1;
}

bool finite(const glm::dvec3& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// Restores a whole FaceLandmarks: the landmark commands keep the one they found.
class LandmarksEdit : public Command {
  public:
    explicit LandmarksEdit(CharacterSetup& setup) : setup_(setup) {}
    void apply(PoseLibrary&) override {
        before_ = setup_.landmarks;
        change(setup_.landmarks);
        ++setup_.revision;
    }
    void revert(PoseLibrary&) override {
        setup_.landmarks = before_;
        ++setup_.revision;
    }

  protected:
    virtual void change(FaceLandmarks& l) const = 0;
    CharacterSetup& setup_;
    FaceLandmarks before_;
};

class SetSeam final : public LandmarksEdit {
  public:
    SetSeam(CharacterSetup& setup, std::vector<glm::dvec3> upper, std::vector<glm::dvec3> lower)
        : LandmarksEdit(setup), upper(std::move(upper)), lower(std::move(lower)) {}
    std::string name() const override { return "Set the lip seam"; }
    bool canRun(const PoseLibrary&, std::string* why) const override {
        if (upper.size() != lower.size() || upper.size() < 3)
            return cannotRun(why,
                             "The lip seam needs two rows of the same length, at least 3 "
                             "points each.");
        for (std::size_t k = 0; k < upper.size(); ++k)
            if (!finite(upper[k]) || !finite(lower[k]))
                return cannotRun(why, "The lip seam's points must be finite.");
        return true;
    }

  protected:
    void change(FaceLandmarks& l) const override {
        l.seamUpper = upper;
        l.seamLower = lower;
    }

  public:
    std::vector<glm::dvec3> upper, lower;
};

class MoveLandmark final : public LandmarksEdit {
  public:
    MoveLandmark(CharacterSetup& setup, std::string name, glm::dvec3 point)
        : LandmarksEdit(setup), name_(std::move(name)), point_(point) {}
    std::string name() const override { return "Move landmark " + name_; }
    bool canRun(const PoseLibrary&, std::string* why) const override {
        const int slot = landmarkSlot(name_);
        if (slot < 0) return cannotRun(why, "There is no landmark " + quoted(name_) + ".");
        if (!finite(point_))
            return cannotRun(why, "Landmark " + quoted(name_) + " must be a finite point.");
        FaceLandmarks l = setup_.landmarks;
        change(l);
        if (l.mouthCornerLeft.x <= l.mouthCornerRight.x)
            return cannotRun(why,
                             "The left mouth corner must lie at larger x than the right one "
                             "(the head's own left is +x).");
        if (!(l.headHeight() > 0)) return cannotRun(why, "The crown must lie above the chin.");
        return true;
    }
    bool mergeWith(const Command& next) override {
        if (auto* move = dynamic_cast<const MoveLandmark*>(&next); move && move->name_ == name_) {
            point_ = move->point_;
            return true;
        }
        // The seam traced again when the drag ends joins the move.
        if (auto* seam = dynamic_cast<const SetSeam*>(&next)) {
            seam_.emplace(seam->upper, seam->lower);
            return true;
        }
        return false;
    }

  protected:
    void change(FaceLandmarks& l) const override {
        *character::landmarkPoints(l)[std::size_t(landmarkSlot(name_))] = point_;
        if (seam_) l.seamUpper = seam_->first, l.seamLower = seam_->second;
    }

  private:
    std::string name_;
    glm::dvec3 point_;
    std::optional<std::pair<std::vector<glm::dvec3>, std::vector<glm::dvec3>>> seam_;
};

class Redetect final : public LandmarksEdit {
  public:
    Redetect(CharacterSetup& setup, FaceLandmarks detected)
        : LandmarksEdit(setup), detected_(std::move(detected)) {}
    std::string name() const override { return "Re-detect landmarks"; }
    bool canRun(const PoseLibrary&, std::string* why) const override {
        if (!(detected_.headHeight() > 0))
            return cannotRun(why, "The detected landmarks have no head height.");
        return true;
    }

  protected:
    void change(FaceLandmarks& l) const override { l = detected_; }

  private:
    FaceLandmarks detected_;
};

class SetPartRole final : public Command {
  public:
    SetPartRole(CharacterSetup& setup, int primitive, PartRole role)
        : setup_(setup), primitive_(primitive), role_(role) {}
    std::string name() const override {
        const std::string part =
            primitive_ >= 0 && std::size_t(primitive_) < setup_.partNames.size()
                ? setup_.partNames[primitive_]
                : std::to_string(primitive_);
        return "Set role of " + part + " to " + std::string(character::partRoleName(role_));
    }
    bool canRun(const PoseLibrary&, std::string* why) const override {
        if (primitive_ < 0 || std::size_t(primitive_) >= setup_.roles.size())
            return cannotRun(why, "There is no part " + std::to_string(primitive_) +
                                      " (the mesh has " + std::to_string(setup_.roles.size()) +
                                      ").");
        if (setup_.roles[primitive_] == role_)
            return cannotRun(
                why, "The part is " + std::string(character::partRoleName(role_)) + " already.");
        return true;
    }
    void apply(PoseLibrary&) override {
        before_ = setup_.roles[primitive_];
        setup_.roles[primitive_] = role_;
        ++setup_.revision;
    }
    void revert(PoseLibrary&) override {
        setup_.roles[primitive_] = before_;
        ++setup_.revision;
    }

  private:
    CharacterSetup& setup_;
    int primitive_;
    PartRole role_, before_ = PartRole::Other;
};

}  // namespace

std::unique_ptr<Command> makeSetPartRole(CharacterSetup& setup, int primitive, PartRole role) {
    return std::make_unique<SetPartRole>(setup, primitive, role);
}

std::unique_ptr<Command> makeMoveLandmark(CharacterSetup& setup, std::string name,
                                          glm::dvec3 point) {
    return std::make_unique<MoveLandmark>(setup, std::move(name), point);
}

std::unique_ptr<Command> makeSetSeam(CharacterSetup& setup, std::vector<glm::dvec3> upper,
                                     std::vector<glm::dvec3> lower) {
    return std::make_unique<SetSeam>(setup, std::move(upper), std::move(lower));
}

std::unique_ptr<Command> makeRedetectLandmarks(CharacterSetup& setup, FaceLandmarks detected) {
    return std::make_unique<Redetect>(setup, std::move(detected));
}

}  // namespace articula
