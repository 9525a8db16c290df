#pragma once
// The tessellation a head needs for the size it has on screen. A fixed 320x240 sampling puts
// more triangles on a 640x480 frame than the face has pixels, and llvmpipe pays for every
// triangle it sets up; samples a few pixels apart already draw the same image (the surface is
// smooth: a span's silhouette chord is far below a pixel; shading is per pixel).
#include <glm/vec3.hpp>
#include <span>

#include "articula/render/camera.hpp"
#include "articula/surface/bspline_surface.hpp"

namespace articula::render {

struct Sampling {
    int su = 0, sv = 0;
    bool operator==(const Sampling&) const = default;
};

// The sampling that spaces samples about `pixelsPerSample` apart where the face is seen
// (from the net's extent projected into a width x height image), as a fraction of `finest`
// (its u:v proportion kept), never finer than `finest` and never below 3 samples per span
// of the net.
Sampling samplingForScreen(const SurfaceSpec& spec, std::span<const glm::dvec3> net,
                           const Camera& camera, int width, int height, Sampling finest,
                           double pixelsPerSample = 6.0);

}  // namespace articula::render
