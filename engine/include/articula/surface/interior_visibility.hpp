#pragma once
// Whether an eye can see the inside of the head surface, which decides if back faces may be
// culled when drawing it (culling halves the triangles the rasterizer sets up).
//
// The surface is closed around (periodic in u); its only openings are the boundary curves
// v = 0 and v = 1, which lie in the convex hulls of the first and last control rows. A row
// collapsed to a point (the crown's pole) is closed. Through an open row the inside is seen
// only from the row's outer side: the eye must not lie on the interior side (where the rest
// of the net is) beyond the slab the row's points span along the row's plane normal. An eye
// inside the net's bounding box is treated as seeing the inside. The test is conservative:
// "false" is exact for planar rims, "true" may be returned where nothing inside shows.
#include <glm/vec3.hpp>
#include <span>

#include "articula/surface/bspline_surface.hpp"

namespace articula {

// net: nu*nv points (index i + nu*j) fitting spec; an empty or mis-sized net returns true.
bool interiorVisibleFrom(const SurfaceSpec& spec, std::span<const glm::dvec3> net,
                         const glm::dvec3& eye);

}  // namespace articula
