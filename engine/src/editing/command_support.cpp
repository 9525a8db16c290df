#include "command_support.hpp"

#include <cmath>
#include <cstdio>

#include "articula/head/muscle_field.hpp"

namespace articula::detail {

std::string quoted(const std::string& s) {
    return "\"" + s + "\"";
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
}

bool checkName(const std::string& what, const std::string& name, std::string* why) {
    if (name.empty()) return cannotRun(why, what + " must not be empty.");
    for (unsigned char c : name)
        if (c < 0x20 || c == 0x7f)
            return cannotRun(why, what + " must not contain control characters.");
    if (name.front() == ' ' || name.back() == ' ')
        return cannotRun(why, what + " must not start or end with a space: " + quoted(name) + ".");
    return true;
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

bool checkFinite(const std::string& what, double x, std::string* why) {
    if (!std::isfinite(x)) return cannotRun(why, what + " must be a finite number.");
    return true;
}

bool checkSeconds(const std::string& what, double s, bool zeroAllowed, std::string* why) {
    if (!std::isfinite(s) || (zeroAllowed ? s < 0 : !(s > 0)) || s > kMaxSeconds)
        return cannotRun(why, what + " must be a number of seconds " +
                                  (zeroAllowed ? ">= 0" : "> 0") + " and at most " +
                                  number(kMaxSeconds) + ", got " + number(s) + ".");
    return true;
}

bool checkActivation(const MuscleActivation& a, std::string* why) {
    if (!checkFinite("alpha0", a.alpha0, why) || !checkFinite("beta0", a.beta0, why) ||
        !checkFinite("r0", a.r0, why))
        return false;
    if (a.sigma && !(std::isfinite(*a.sigma) && *a.sigma > 0))
        return cannotRun(
            why, "The sigma override must be a finite number > 0, got " + number(*a.sigma) + ".");
    return true;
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
    if (!(std::isfinite(i) && i >= 0 && i < nu))
        return cannotRun(why, "The centre column must be in [0, " + std::to_string(nu) + "), got " +
                                  number(i) + ".");
    if (!(std::isfinite(j) && j >= 0 && j <= nv - 1))
        return cannotRun(why, "The centre row must be in [0, " + std::to_string(nv - 1) +
                                  "], got " + number(j) + ".");
    return true;
}

bool checkSigma(double sigma, std::string* why) {
    if (!(std::isfinite(sigma) && sigma > 0))
        return cannotRun(why, "Sigma must be a finite number > 0, got " + number(sigma) + ".");
    return true;
}

bool checkMask(const HeadModel& head, const MuscleMask& mask, std::string* why) {
    const int nu = head.spec.nu, nv = head.spec.nv;
    if (mask.rows) {
        const auto [a, b] = *mask.rows;
        if (a < 0 || b > nv - 1 || a > b)
            return cannotRun(
                why, "The mask rows must satisfy 0 <= first <= last <= " + std::to_string(nv - 1) +
                         ", got [" + std::to_string(a) + ", " + std::to_string(b) + "].");
    }
    if (mask.columns) {
        const auto [a, b] = *mask.columns;
        if (a < 0 || a > nu - 1 || b < 0 || b > nu - 1)
            return cannotRun(why, "The mask columns must lie in [0, " + std::to_string(nu - 1) +
                                      "], got [" + std::to_string(a) + ", " + std::to_string(b) +
                                      "].");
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
