#include "articula/render/screen_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <numbers>

namespace articula::render {

Sampling samplingForScreen(const SurfaceSpec& spec, std::span<const glm::dvec3> net,
                           const Camera& camera, int width, int height, Sampling finest,
                           double pixelsPerSample, int minSamplesPerSpan) {
    if (net.empty() || width < 1 || height < 1) return finest;
    const glm::mat4 pv = camera.projection(float(width) / float(height)) * camera.view();
    double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
    for (const glm::dvec3& p : net) {
        const glm::vec4 c = pv * glm::vec4(glm::vec3(p), 1.0f);
        if (c.w <= 1e-6f) return finest;  // the camera is inside the net: no estimate
        const double x = (c.x / c.w + 1.0) * 0.5 * width, y = (c.y / c.w + 1.0) * 0.5 * height;
        x0 = std::min(x0, x), x1 = std::max(x1, x);
        y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    // Around the head (u) the visible half of the circumference is about pi/2 times the
    // projected width, over su/2 samples; up the head (v) the profile is about pi/2 times the
    // projected height (neck to crown over the front), over sv samples. Clipped to the image.
    const double w = std::clamp(x1 - x0, 0.0, double(width));
    const double h = std::clamp(y1 - y0, 0.0, double(height));
    const double su = std::numbers::pi * w / pixelsPerSample;
    const double sv = std::numbers::pi / 2 * h / pixelsPerSample;
    const double f = std::clamp(std::max(su / finest.su, sv / finest.sv), 0.0, 1.0);
    Sampling s;
    const int k = std::max(1, minSamplesPerSpan);
    s.su = std::clamp(int(std::ceil(finest.su * f)), std::min(finest.su, k * spec.nu), finest.su);
    s.sv = std::clamp(int(std::ceil(finest.sv * f)), std::min(finest.sv, k * spec.nv), finest.sv);
    return s;
}

}  // namespace articula::render
