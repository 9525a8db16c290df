#include "articula/head/head_material.hpp"

#include <algorithm>
#include <cmath>

#include "articula/surface/bspline_surface.hpp"

namespace articula {
namespace {

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

double wrappedDu(double a, double b) {
    double d = std::abs(a - b);
    return std::min(d, 1.0 - d);
}

}  // namespace

std::vector<float> headAlbedo(const HeadModel& head, const Tessellator& sampling,
                              const HeadColours& c) {
    std::vector<float> rgb(static_cast<std::size_t>(3) * sampling.vertexCount());
    const Landmark* up = head.findLandmark(landmark::kUpperLip);
    const Landmark* lo = head.findLandmark(landmark::kLowerLip);
    const Landmark* upIn = head.findLandmark(landmark::kUpperLipInner);
    const Landmark* loIn = head.findLandmark(landmark::kLowerLipInner);
    const Landmark* left = head.findLandmark(landmark::kMouthCornerLeft);
    const Landmark* right = head.findLandmark(landmark::kMouthCornerRight);
    const bool mouth = up && lo && upIn && loIn && left && right;
    const double mid = mouth ? 0.5 * (left->u + right->u) : 0.5;
    const double halfWidth = mouth ? 0.5 * wrappedDu(left->u, right->u) : 0.0;
    // Eyes are painted by distance on the rest surface, so they stay round whatever the
    // parametrisation's stretch.
    const std::vector<float> restVertices = sampling.evaluate(toCartesian(head.rest));
    const BSplineSurface restSurface(head.spec, toCartesian(head.rest));
    std::vector<glm::dvec3> eyes;
    for (const char* name : {landmark::kEyeLeft, landmark::kEyeRight})
        if (const Landmark* e = head.findLandmark(name))
            eyes.push_back(restSurface.evaluate(e->u, e->v).position);
    for (int b = 0; b < sampling.sv(); ++b)
        for (int a = 0; a < sampling.su(); ++a) {
            const double u = sampling.sampleU(a), v = sampling.sampleV(b);
            double lip = 0.0, cavity = 0.0;
            if (mouth) {
                const double du = wrappedDu(u, mid);
                // Lips reach a little past the corners; the cavity stops inside them.
                const double across = 1.0 - smoothstep(0.75 * halfWidth, 1.15 * halfWidth, du);
                const double lipBand = smoothstep(lo->v - 0.012, lo->v + 0.004, v) *
                                       (1.0 - smoothstep(up->v - 0.004, up->v + 0.012, v));
                lip = across * lipBand;
                const double inner = smoothstep(loIn->v - 0.002, loIn->v + 0.010, v) *
                                     (1.0 - smoothstep(upIn->v - 0.010, upIn->v + 0.002, v));
                cavity = inner * (1.0 - smoothstep(0.55 * halfWidth, 1.0 * halfWidth, du));
            }
            const std::size_t vertex = static_cast<std::size_t>(a) + sampling.su() * b;
            float* o = &rgb[3 * vertex];
            for (int k = 0; k < 3; ++k) {
                const double skinLip = c.skin[k] + lip * (c.lip[k] - c.skin[k]);
                o[k] = static_cast<float>(skinLip + cavity * (c.cavity[k] - skinLip));
            }
            const float* p = &restVertices[kFloatsPerVertex * vertex];
            if (p[5] < 0.2f) continue;  // only front-facing skin carries eyes and brows
            for (const glm::dvec3& e : eyes) {
                const double dx = p[0] - e.x, dy = p[1] - e.y;
                // An almond of white, an iris, a pupil; a brow above.
                const double almond = std::hypot(dx / 0.085, dy / 0.042);
                const double d = std::hypot(dx, dy);
                const double brow = std::exp(-std::pow((dy - 0.105 + 3.0 * dx * dx) / 0.022, 2)) *
                                    (1.0 - smoothstep(0.07, 0.10, std::abs(dx)));
                for (int k = 0; k < 3; ++k) {
                    double col = o[k];
                    col += 0.75 * brow * (c.brow[k] - col);
                    const double white = 1.0 - smoothstep(0.85, 1.0, almond);
                    col += white * (c.sclera[k] - col);
                    const double iris = white * (1.0 - smoothstep(0.026, 0.031, d));
                    col += iris * (c.iris[k] - col);
                    const double pupil = 1.0 - smoothstep(0.010, 0.014, d);
                    col += pupil * white * (0.03 - col);
                    o[k] = static_cast<float>(col);
                }
            }
        }
    return rgb;
}

}  // namespace articula
