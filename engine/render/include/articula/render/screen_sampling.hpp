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
// (its u:v proportion kept), never finer than `finest` and never below `minSamplesPerSpan`
// samples per span of the net.
Sampling samplingForScreen(const SurfaceSpec& spec, std::span<const glm::dvec3> net,
                           const Camera& camera, int width, int height, Sampling finest,
                           double pixelsPerSample = 6.0, int minSamplesPerSpan = 3);

// The editor's viewport, which has no multisampling (the video has 4x): samples 9 px apart and
// 2 a span draw the same face as 320x240 (tests/render/viewport_quality_test.cpp) with about
// a third of the triangles of 6 px and 3 a span; llvmpipe's setup of each triangle is what
// the viewport pays for during playback.
inline constexpr double kViewportPixelsPerSample = 9.0;
inline constexpr int kViewportMinSamplesPerSpan = 2;

}  // namespace articula::render
