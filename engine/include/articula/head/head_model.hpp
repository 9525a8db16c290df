#pragma once
// A head model: the rest control net in spherical coordinates, the surface orders, and named
// landmarks (surface points by (u, v)) that measurements and shading refer to.
//
// Conventions (MODEL.md §1-2): column i is centred at u = i/nu; the face's midline is column
// nu/2 (alpha = 0), the u = 0 seam is at the back (alpha = pi); row j goes from the neck
// (j = 0) to the crown (j = nv - 1). Net index i + nu*j.
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "articula/surface/bspline_surface.hpp"
#include "articula/surface/spherical.hpp"

namespace articula {

struct Landmark {
    std::string name;
    double u = 0.0;  // [0, 1)
    double v = 0.0;  // [0, 1]
};

// Landmark names every head carries (the default head defines them; libraries must too).
namespace landmark {
inline constexpr const char* kUpperLip = "upper_lip";                   // upper lip, outer middle
inline constexpr const char* kLowerLip = "lower_lip";                   // lower lip, outer middle
inline constexpr const char* kUpperLipInner = "upper_lip_inner";        // upper lip's contact edge
inline constexpr const char* kLowerLipInner = "lower_lip_inner";        // lower lip's contact edge
inline constexpr const char* kMouthCornerLeft = "mouth_corner_left";    // head's left (+x)
inline constexpr const char* kMouthCornerRight = "mouth_corner_right";  // head's right (-x)
inline constexpr const char* kChin = "chin";
inline constexpr const char* kNoseTip = "nose_tip";
// Optional: centres of the eyes, for painting them.
inline constexpr const char* kEyeLeft = "eye_left";
inline constexpr const char* kEyeRight = "eye_right";
}  // namespace landmark

struct HeadModel {
    SurfaceSpec spec;                 // nu, nv, orders
    std::vector<Spherical> rest;      // nu*nv, index i + nu*j
    std::vector<Landmark> landmarks;  // see namespace landmark

    const Spherical& at(int i, int j) const { return rest[i + spec.nu * j]; }
    Spherical& at(int i, int j) { return rest[i + spec.nu * j]; }
    const Landmark* findLandmark(const std::string& name) const;
    int midlineColumn() const { return spec.nu / 2; }
    // Control column that mirrors column i about the midline (i -> nu - i, wrapped).
    int mirrorColumn(int i) const { return (spec.nu - i) % spec.nu; }
};

// The rest net converted to x, y, z.
std::vector<glm::dvec3> toCartesian(const std::vector<Spherical>& net);

// The head the engine ships (40 x 30 net, bicubic). See head_model.cpp for its anatomy.
HeadModel makeDefaultHead();

// The row indices of the default head's anatomy (for authoring muscles on it).
namespace default_head {
inline constexpr int kColumns = 40;
inline constexpr int kRows = 30;
}  // namespace default_head

}  // namespace articula
