#pragma once
// Muscles deform the control net (MODEL.md §3). A muscle is a Gaussian bell on the control
// grid; in a pose it displaces every control point (i, j) in spherical coordinates by
//
//   (d_alpha, d_beta, d_r) = (alpha0, beta0, r0) * F(dist_u(i, i_c), sigma) * F(j - j_c, sigma)
//   F(d, sigma) = 1/sqrt(2 pi) * exp(-d^2 / (2 sigma^2))
//
// where dist_u is the wrapped distance around the closed u direction. Displacements of all
// muscles add. Distances are topological (grid steps), so a pose does not depend on the
// head's size or the display resolution.
//
// Masks: a point outside a muscle's rows (or columns) range gets nothing from that muscle.
// Mirrors: a muscle with mirrorOf takes its twin's centre reflected about the midline
// (i -> nu - i), its sigma and rows mask, the columns mask reflected, and in every pose the
// twin's amplitudes (and sigma override) with alpha0 negated.
//
// Net layout everywhere: nu*nv entries, index i + nu*j (head_model.hpp).
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "articula/head/pose_library.hpp"
#include "articula/surface/spherical.hpp"

namespace articula {

// 1/sqrt(2 pi) * exp(-d^2 / (2 sigma^2)). sigma > 0 (not checked here).
double gaussian(double d, double sigma);

// Distance between columns i and ic around a closed direction of nu columns:
// min(|i - ic| mod nu, nu - |i - ic| mod nu), in [0, nu/2]. nu > 0.
double wrappedDistance(double i, double ic, int nu);

// The largest displacement one muscle gives for an amplitude: amplitude * F(0)^2 =
// amplitude / (2 pi). Editors show this figure next to the amplitude.
double peakDisplacement(double amplitude);

// The library's muscles with every mirror resolved: a muscle whose mirrorOf names another
// (non-mirror) muscle gets centerI = (nu - twin.centerI) wrapped into [0, nu), the twin's
// centerJ, sigma and rows mask, and the twin's columns mask reflected ([a, b] ->
// [mirror(b), mirror(a)], mirror(x) = (nu - x) mod nu). Its name, description and mirrorOf
// are kept. A mirrorOf that names no muscle (or another mirror) leaves the muscle unchanged;
// validation (library_io.hpp) rejects such libraries.
std::vector<Muscle> resolveMirrors(const PoseLibrary& library);

// The displacement of `pose` on the library's net: nu*nv (d_alpha, d_beta, d_r), index
// i + nu*j, summed over all muscles (masks, mirrors and the pose's sigma overrides applied).
// A pose with keepsPrevious gets all zeros (the timeline holds the previous shape). Muscles
// the library does not define, or mirrors set directly, are ignored (validation rejects
// them). Throws std::invalid_argument when the head's rest net does not have nu*nv points or
// a used sigma is not > 0.
std::vector<Spherical> poseDisplacement(const PoseLibrary& library, const Pose& pose);

// The deformed net of one pose in x, y, z: toCartesian(rest + poseDisplacement).
std::vector<glm::dvec3> deformedNet(const PoseLibrary& library, const Pose& pose);

// One term of a blend of poses: pose index into library.poses and its weight (any real).
struct PoseWeight {
    int pose = 0;
    double weight = 0.0;
};

// Every pose's displacement precomputed once, so that a blend of poses (a frame of an
// animation) costs O(|mix| * nu * nv) and no allocation when `out` already has the size.
// Holds its own copy of the library; rebuild it when the library changes.
class PoseField {
  public:
    // Throws std::invalid_argument as poseDisplacement does.
    explicit PoseField(const PoseLibrary& library);

    // out = rest + sum_k w_k * D(pose_k), nu*nv entries. Throws std::out_of_range for a pose
    // index outside [0, poses.size()).
    void sphericalNet(std::span<const PoseWeight> mix, std::vector<Spherical>& out) const;
    // The same net converted to x, y, z (spherical.hpp's toCartesian per point).
    void net(std::span<const PoseWeight> mix, std::vector<glm::dvec3>& out) const;
    std::vector<glm::dvec3> net(std::span<const PoseWeight> mix) const;

    // Per muscle (index into library().muscles): sum_k w_k * amplitudes of pose_k, mirrors
    // resolved (alpha0 negated from the twin), keepsPrevious poses contributing zero. Sigma
    // overrides are not blended (left empty): displacements use each pose's own.
    std::vector<MuscleActivation> amplitudes(std::span<const PoseWeight> mix) const;
    // The same into `out` (resized to the muscle count; no allocation once it has that size).
    void amplitudes(std::span<const PoseWeight> mix, std::vector<MuscleActivation>& out) const;

    // The displacement of one pose (as poseDisplacement), precomputed.
    const std::vector<Spherical>& displacement(int pose) const;

    const PoseLibrary& library() const { return library_; }

  private:
    void check(std::span<const PoseWeight> mix) const;

    PoseLibrary library_;
    std::vector<std::vector<Spherical>> displacements_;      // per pose, nu*nv
    std::vector<std::vector<MuscleActivation>> amplitudes_;  // per pose, per muscle
};

}  // namespace articula
