#include "articula/character/fit_distance.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "articula/character/face_fit.hpp"
#include "articula/head/head_model.hpp"
#include "articula/surface/bspline_surface.hpp"
#include "surface_projection.hpp"

namespace articula::character {

FitDistances fitDistances(const CharacterFile& c, const CharacterMesh& mesh) {
    const double height = c.landmarks.headHeight();
    if (!(height > 0) || !std::isfinite(height))
        throw CharacterError(mesh.path +
                             ": the landmarks give no head height (crown on the chin?)");
    const HeadModel& head = c.library.head;
    const BSplineSurface fitted(head.spec, toCartesian(head.rest));
    const SurfaceProjector projector(fitted);
    const FaceRegions regions = faceRegions(mesh, c.landmarks);
    FitDistances out;
    out.percent.resize(mesh.primitives.size());
    double worst = -1;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const auto& p = mesh.primitives[pi];
        out.percent[pi].assign(p.positions.size(), -1.0f);
        if (p.role != PartRole::Skin) continue;
        for (std::size_t k = 0; k < p.positions.size(); ++k) {
            const FaceRegion r = regions.of[pi][k];
            if (r != FaceRegion::Face && r != FaceRegion::UpperLip && r != FaceRegion::LowerLip)
                continue;
            const glm::dvec3 h = c.headToMesh.toHead(glm::dvec3(p.positions[k]));
            const double d = 100.0 * projector.project(h).distance * c.headToMesh.scale / height;
            out.percent[pi][k] = float(d);
            if (d > worst) worst = d, out.worst = glm::dvec3(p.positions[k]);
        }
    }
    out.maxPercent = std::max(0.0, worst);
    // The worst region: its bad vertices near the worst one.
    glm::dvec3 sum{0.0};
    int n = 0;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi)
        for (std::size_t k = 0; k < out.percent[pi].size(); ++k) {
            const glm::dvec3 q(mesh.primitives[pi].positions[k]);
            if (out.percent[pi][k] > 0.5 * worst && glm::length(q - out.worst) < 0.1 * height)
                sum += q, ++n;
        }
    out.worstCentre = n ? sum / double(n) : out.worst;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi)
        for (std::size_t k = 0; k < out.percent[pi].size(); ++k) {
            const glm::dvec3 q(mesh.primitives[pi].positions[k]);
            if (out.percent[pi][k] > 0.5 * worst && glm::length(q - out.worst) < 0.1 * height)
                out.worstRadius = std::max(out.worstRadius, glm::length(q - out.worstCentre));
        }
    out.worstRadius = std::max(out.worstRadius, 0.02 * height);
    return out;
}

}  // namespace articula::character
