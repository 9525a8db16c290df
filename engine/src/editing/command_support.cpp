#include "command_support.hpp"

#include "articula/head/muscle_field.hpp"
#include "articula/io/json_reader.hpp"
#include "articula/library/library_rules.hpp"

namespace articula::detail {

std::string quoted(const std::string& s) {
    return "\"" + s + "\"";
}

std::string number(double x) {
    return jsonNumberText(x);
}

bool checkRule(const std::string& what, const std::string& problem, std::string* why) {
    if (problem.empty()) return true;
    return cannotRun(why, rules::sentence(what, problem));
}

bool checkName(const std::string& what, const std::string& name, std::string* why) {
    return checkRule(what, rules::checkName(name), why);
}

bool checkText(const std::string& what, const std::string& text, std::string* why) {
    return checkRule(what, rules::checkText(text), why);
}

const Muscle* findMuscle(const PoseLibrary& lib, const std::string& name) {
    const int i = lib.muscleIndex(name);
    return i < 0 ? nullptr : &lib.muscles[i];
}

Muscle* findMuscle(PoseLibrary& lib, const std::string& name) {
    const int i = lib.muscleIndex(name);
    return i < 0 ? nullptr : &lib.muscles[i];
}

const Muscle* requireMuscle(const PoseLibrary& lib, const std::string& name, std::string* why) {
    const Muscle* m = findMuscle(lib, name);
    if (!m) cannotRun(why, "There is no muscle " + quoted(name) + " in the library.");
    return m;
}

const Muscle* requireSourceMuscle(const PoseLibrary& lib, const std::string& name,
                                  const std::string& what, std::string* why) {
    const Muscle* m = requireMuscle(lib, name, why);
    if (m && !m->mirrorOf.empty()) {
        cannotRun(why, "Muscle " + quoted(name) + " mirrors " + quoted(m->mirrorOf) +
                           ", which defines " + what + ": edit " + quoted(m->mirrorOf) +
                           " instead.");
        return nullptr;
    }
    return m;
}

const Pose* requirePose(const PoseLibrary& lib, const std::string& key, std::string* why) {
    const Pose* p = lib.findPose(key);
    if (!p) cannotRun(why, "There is no pose " + quoted(key) + " in the library.");
    return p;
}

const Pose* requireShapedPose(const PoseLibrary& lib, const std::string& key, std::string* why) {
    const Pose* p = requirePose(lib, key, why);
    if (p && p->keepsPrevious) {
        cannotRun(why, "Pose " + quoted(key) +
                           " keeps the previous sound's shape, so it has no muscles of its own; "
                           "turn off \"keeps previous\" first.");
        return nullptr;
    }
    return p;
}

bool checkNewPoseKey(const PoseLibrary& lib, const std::string& key, std::string* why) {
    if (!checkName("A pose key", key, why)) return false;
    if (lib.findPose(key)) return cannotRun(why, "A pose " + quoted(key) + " already exists.");
    if (auto a = lib.aliases.find(key); a != lib.aliases.end())
        return cannotRun(why, quoted(key) + " is an alias of pose " + quoted(a->second) +
                                  "; remove the alias first.");
    return true;
}

bool checkNewMuscleName(const PoseLibrary& lib, const std::string& name, std::string* why) {
    if (!checkName("A muscle name", name, why)) return false;
    if (findMuscle(lib, name))
        return cannotRun(why, "A muscle named " + quoted(name) + " already exists.");
    return true;
}

bool checkRoomForMuscle(const PoseLibrary& lib, std::string* why) {
    if (!rules::checkMuscleCount(lib.muscles.size() + 1).empty())
        return cannotRun(why, "The library already has the maximum of " +
                                  std::to_string(rules::kMaxMuscles) + " muscles.");
    return true;
}

bool checkRoomForPose(const PoseLibrary& lib, std::string* why) {
    if (!rules::checkPoseCount(lib.poses.size() + 1).empty())
        return cannotRun(why, "The library already has the maximum of " +
                                  std::to_string(rules::kMaxPoses) + " poses.");
    return true;
}

bool checkSeconds(const std::string& what, double s, bool zeroAllowed, std::string* why) {
    return checkRule(what, zeroAllowed ? rules::checkHoldOrPause(s) : rules::checkDuration(s), why);
}

bool checkActivation(const MuscleActivation& a, std::string* why) {
    return checkRule("alpha0", rules::checkAngularAmplitude(a.alpha0), why) &&
           checkRule("beta0", rules::checkAngularAmplitude(a.beta0), why) &&
           checkRule("r0", rules::checkRadialAmplitude(a.r0), why) &&
           (!a.sigma || checkRule("The sigma override", rules::checkSigma(*a.sigma), why));
}

bool checkActivations(const PoseLibrary& lib,
                      const std::map<std::string, MuscleActivation>& activations,
                      std::string* why) {
    for (const auto& [name, a] : activations) {
        if (!requireSourceMuscle(lib, name, "its amplitudes", why)) return false;
        std::string reason;
        if (!checkActivation(a, &reason))
            return cannotRun(why, "Muscle " + quoted(name) + ": " + reason);
    }
    return true;
}

bool checkCentre(const HeadModel& head, double i, double j, std::string* why) {
    const int nu = head.spec.nu, nv = head.spec.nv;
    if (nu <= 0 || nv <= 0) return cannotRun(why, "The head has no control net.");
    return checkRule("The centre column", rules::checkCentreColumn(i, nu), why) &&
           checkRule("The centre row", rules::checkCentreRow(j, nv), why);
}

bool checkSigma(double sigma, std::string* why) {
    return checkRule("Sigma", rules::checkSigma(sigma), why);
}

bool checkMask(const HeadModel& head, const MuscleMask& mask, std::string* why) {
    const int nu = head.spec.nu, nv = head.spec.nv;
    if (mask.rows) {
        const auto [a, b] = *mask.rows;
        if (!checkRule("The mask's first row", rules::checkMaskIndex(a, nv), why) ||
            !checkRule("The mask's last row", rules::checkMaskIndex(b, nv), why) ||
            !checkRule("The mask's", rules::checkMaskRowOrder(a, b), why))
            return false;
    }
    if (mask.columns) {  // first > last wraps around the seam
        const auto [a, b] = *mask.columns;
        if (!checkRule("The mask's first column", rules::checkMaskIndex(a, nu), why) ||
            !checkRule("The mask's last column", rules::checkMaskIndex(b, nu), why))
            return false;
    }
    return true;
}

MuscleActivation mirrored(MuscleActivation a) {
    a.alpha0 = -a.alpha0;
    return a;
}

void bakeTwin(PoseLibrary& lib, std::size_t twinIndex) {
    Muscle& twin = lib.muscles.at(twinIndex);
    if (twin.mirrorOf.empty()) return;
    const int source = lib.muscleIndex(twin.mirrorOf);
    if (source < 0 || !lib.muscles[source].mirrorOf.empty()) return;
    const std::string sourceName = twin.mirrorOf;
    const Muscle resolved = resolveMirrors(lib).at(twinIndex);
    twin.centerI = resolved.centerI;
    twin.centerJ = resolved.centerJ;
    twin.sigma = resolved.sigma;
    twin.mask = resolved.mask;
    twin.mirrorOf.clear();
    for (Pose& pose : lib.poses) {
        if (auto it = pose.muscles.find(sourceName); it != pose.muscles.end())
            pose.muscles[twin.name] = mirrored(it->second);
        else
            pose.muscles.erase(twin.name);
    }
}

}  // namespace articula::detail
