#include "articula/head/muscle_field.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace articula {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Per muscle, the index of the twin it mirrors, or -1 when it is not a (resolvable) mirror.
std::vector<int> twinIndices(const PoseLibrary& lib) {
    std::map<std::string, int> byName;
    for (std::size_t k = 0; k < lib.muscles.size(); ++k)
        byName.emplace(lib.muscles[k].name, static_cast<int>(k));  // the first of a name
    std::vector<int> twins(lib.muscles.size(), -1);
    for (std::size_t k = 0; k < lib.muscles.size(); ++k) {
        const Muscle& m = lib.muscles[k];
        if (m.mirrorOf.empty()) continue;
        const auto it = byName.find(m.mirrorOf);
        if (it != byName.end() && lib.muscles[it->second].mirrorOf.empty()) twins[k] = it->second;
    }
    return twins;
}

bool inColumns(int i, const std::pair<int, int>& c) {
    return c.first <= c.second ? (i >= c.first && i <= c.second) : (i >= c.first || i <= c.second);
}

// The activation muscle k has in `pose`: its own entry, or for a mirror its twin's with
// alpha0 negated. Returns false when the pose leaves the muscle at rest.
bool activationOf(const PoseLibrary& lib, const std::vector<int>& twins, const Pose& pose,
                  std::size_t k, MuscleActivation& out) {
    const Muscle& m = lib.muscles[k];
    const int twin = twins[k];
    if (!m.mirrorOf.empty() && twin < 0) return false;
    const std::string& name = twin < 0 ? m.name : lib.muscles[twin].name;
    const auto it = pose.muscles.find(name);
    if (it == pose.muscles.end()) return false;
    out = it->second;
    if (twin >= 0) out.alpha0 = -out.alpha0;
    return true;
}

void checkNetSize(const HeadModel& head) {
    const auto& s = head.spec;
    if (s.nu <= 0 || s.nv <= 0 ||
        head.rest.size() != static_cast<std::size_t>(s.nu) * static_cast<std::size_t>(s.nv))
        throw std::invalid_argument("the head's rest net has " + std::to_string(head.rest.size()) +
                                    " points, expected nu*nv = " + std::to_string(s.nu) + "*" +
                                    std::to_string(s.nv));
}

// Adds one muscle's bell to `out` (separable: the row and column factors are tabulated).
void addMuscle(const HeadModel& head, const Muscle& m, const MuscleActivation& a,
               std::vector<double>& fu, std::vector<double>& fv, std::vector<Spherical>& out) {
    const int nu = head.spec.nu, nv = head.spec.nv;
    const double sigma = a.sigma.value_or(m.sigma);
    if (!(sigma > 0.0) || !std::isfinite(sigma))
        throw std::invalid_argument("muscle \"" + m.name + "\": sigma must be > 0, got " +
                                    std::to_string(sigma));
    fu.assign(nu, 0.0);
    fv.assign(nv, 0.0);
    for (int i = 0; i < nu; ++i)
        if (!m.mask.columns || inColumns(i, *m.mask.columns))
            fu[i] = gaussian(wrappedDistance(i, m.centerI, nu), sigma);
    for (int j = 0; j < nv; ++j)
        if (!m.mask.rows || (j >= m.mask.rows->first && j <= m.mask.rows->second))
            fv[j] = gaussian(j - m.centerJ, sigma);
    for (int j = 0; j < nv; ++j) {
        if (fv[j] == 0.0) continue;
        for (int i = 0; i < nu; ++i) {
            const double f = fu[i] * fv[j];
            Spherical& d = out[i + nu * j];
            d.alpha += a.alpha0 * f;
            d.beta += a.beta0 * f;
            d.r += a.r0 * f;
        }
    }
}

// poseDisplacement on muscles already resolved (mirror centres filled in).
std::vector<Spherical> displacementResolved(const PoseLibrary& lib,
                                            const std::vector<Muscle>& resolved,
                                            const std::vector<int>& twins, const Pose& pose) {
    checkNetSize(lib.head);
    std::vector<Spherical> out(lib.head.rest.size());
    if (pose.keepsPrevious) return out;
    std::vector<double> fu, fv;
    for (std::size_t k = 0; k < resolved.size(); ++k) {
        MuscleActivation a;
        if (!activationOf(lib, twins, pose, k, a)) continue;
        addMuscle(lib.head, resolved[k], a, fu, fv, out);
    }
    return out;
}

}  // namespace

double gaussian(double d, double sigma) {
    return std::exp(-(d * d) / (2.0 * sigma * sigma)) / std::sqrt(2.0 * kPi);
}

double wrappedDistance(double i, double ic, int nu) {
    const double d = std::fmod(std::fabs(i - ic), static_cast<double>(nu));
    return std::min(d, nu - d);
}

double peakDisplacement(double amplitude) {
    return amplitude / (2.0 * kPi);
}

std::vector<Muscle> resolveMirrors(const PoseLibrary& lib) {
    std::vector<Muscle> out = lib.muscles;
    const int nu = lib.head.spec.nu;
    if (nu <= 0) return out;
    auto mirrorColumn = [nu](int x) { return ((nu - x) % nu + nu) % nu; };
    const std::vector<int> twins = twinIndices(lib);
    for (std::size_t k = 0; k < out.size(); ++k) {
        Muscle& m = out[k];
        const int t = twins[k];
        if (t < 0) continue;
        const Muscle& twin = lib.muscles[t];
        double ci = std::fmod(nu - twin.centerI, static_cast<double>(nu));
        if (ci < 0) ci += nu;
        if (ci >= nu) ci -= nu;
        m.centerI = ci;
        m.centerJ = twin.centerJ;
        m.sigma = twin.sigma;
        m.mask.rows = twin.mask.rows;
        m.mask.columns.reset();
        if (twin.mask.columns)
            m.mask.columns = std::make_pair(mirrorColumn(twin.mask.columns->second),
                                            mirrorColumn(twin.mask.columns->first));
    }
    return out;
}

std::vector<Spherical> poseDisplacement(const PoseLibrary& lib, const Pose& pose) {
    return displacementResolved(lib, resolveMirrors(lib), twinIndices(lib), pose);
}

std::vector<glm::dvec3> deformedNet(const PoseLibrary& lib, const Pose& pose) {
    const std::vector<Spherical> d = poseDisplacement(lib, pose);
    std::vector<glm::dvec3> out(d.size());
    for (std::size_t k = 0; k < d.size(); ++k) {
        const Spherical& r = lib.head.rest[k];
        out[k] = toCartesian(Spherical{r.alpha + d[k].alpha, r.beta + d[k].beta, r.r + d[k].r});
    }
    return out;
}

PoseField::PoseField(const PoseLibrary& library) : library_(library) {
    checkNetSize(library_.head);
    const std::vector<Muscle> resolved = resolveMirrors(library_);
    const std::vector<int> twins = twinIndices(library_);
    displacements_.reserve(library_.poses.size());
    amplitudes_.reserve(library_.poses.size());
    for (const Pose& pose : library_.poses) {
        displacements_.push_back(displacementResolved(library_, resolved, twins, pose));
        std::vector<MuscleActivation> amps(library_.muscles.size());
        if (!pose.keepsPrevious)
            for (std::size_t k = 0; k < amps.size(); ++k)
                if (activationOf(library_, twins, pose, k, amps[k])) amps[k].sigma.reset();
        amplitudes_.push_back(std::move(amps));
    }
}

void PoseField::check(std::span<const PoseWeight> mix) const {
    for (const PoseWeight& w : mix)
        if (w.pose < 0 || static_cast<std::size_t>(w.pose) >= displacements_.size())
            throw std::out_of_range("pose index " + std::to_string(w.pose) +
                                    " is outside the library's " +
                                    std::to_string(displacements_.size()) + " poses");
}

const std::vector<Spherical>& PoseField::displacement(int pose) const {
    const PoseWeight w{pose, 1.0};
    check(std::span<const PoseWeight>(&w, 1));
    return displacements_[pose];
}

void PoseField::sphericalNet(std::span<const PoseWeight> mix, std::vector<Spherical>& out) const {
    check(mix);
    out.assign(library_.head.rest.begin(), library_.head.rest.end());
    for (const PoseWeight& w : mix) {
        if (w.weight == 0.0) continue;
        const std::vector<Spherical>& d = displacements_[w.pose];
        for (std::size_t k = 0; k < out.size(); ++k) {
            out[k].alpha += w.weight * d[k].alpha;
            out[k].beta += w.weight * d[k].beta;
            out[k].r += w.weight * d[k].r;
        }
    }
}

void PoseField::net(std::span<const PoseWeight> mix, std::vector<glm::dvec3>& out) const {
    check(mix);
    const std::vector<Spherical>& rest = library_.head.rest;
    out.resize(rest.size());
    for (std::size_t k = 0; k < rest.size(); ++k) {
        Spherical s = rest[k];
        for (const PoseWeight& w : mix) {
            const Spherical& d = displacements_[w.pose][k];
            s.alpha += w.weight * d.alpha;
            s.beta += w.weight * d.beta;
            s.r += w.weight * d.r;
        }
        out[k] = toCartesian(s);
    }
}

std::vector<glm::dvec3> PoseField::net(std::span<const PoseWeight> mix) const {
    std::vector<glm::dvec3> out;
    net(mix, out);
    return out;
}

std::vector<MuscleActivation> PoseField::amplitudes(std::span<const PoseWeight> mix) const {
    std::vector<MuscleActivation> out;
    amplitudes(mix, out);
    return out;
}

void PoseField::amplitudes(std::span<const PoseWeight> mix,
                           std::vector<MuscleActivation>& out) const {
    check(mix);
    out.assign(library_.muscles.size(), MuscleActivation{});
    for (const PoseWeight& w : mix) {
        const std::vector<MuscleActivation>& a = amplitudes_[w.pose];
        for (std::size_t k = 0; k < out.size(); ++k) {
            out[k].alpha0 += w.weight * a[k].alpha0;
            out[k].beta0 += w.weight * a[k].beta0;
            out[k].r0 += w.weight * a[k].r0;
        }
    }
}

}  // namespace articula
