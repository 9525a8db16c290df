#pragma once
// Where a muscle acts, for the editor's influence heat map: its Gaussian bell on the control
// grid (muscle_field.hpp: F(dist_u(i, i_c), sigma) * F(j - j_c, sigma), masks and mirrors
// applied) normalised so that a point at the centre has weight 1, and the same carried onto
// the surface through the B-spline basis.
#include <optional>
#include <vector>

#include "articula/head/pose_library.hpp"
#include "articula/surface/tessellator.hpp"

namespace articula {

// nu*nv weights in [0, 1], index i + nu*j: the muscle's displacement of each control point
// for a unit amplitude, divided by the peak factor F(0)^2 = 1/(2 pi). A mirror twin gets its
// resolved geometry. sigmaOverride replaces the muscle's sigma (a pose's override). Throws
// std::out_of_range for a muscle index outside [0, muscles.size()) and std::invalid_argument
// as poseDisplacement does (a bad net size or sigma).
std::vector<double> muscleControlWeights(const PoseLibrary& library, int muscle,
                                         std::optional<double> sigmaOverride = {});

// The weights carried onto the tessellator's samples: w(u, v) = sum_ij N_i(u) M_j(v) w_ij,
// one float per vertex (a + su*b), in [0, 1]. The sampling's spec must be the library head's
// (std::invalid_argument otherwise).
std::vector<float> muscleSurfaceInfluence(const PoseLibrary& library, int muscle,
                                          const Tessellator& sampling,
                                          std::optional<double> sigmaOverride = {});

}  // namespace articula
