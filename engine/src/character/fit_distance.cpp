#include "articula/character/fit_distance.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <optional>

#include "articula/head/head_model.hpp"
#include "surface_projection.hpp"

namespace articula::character {

FitDistances measureFit(const CharacterMesh& mesh, const FaceRegions& regions,
                        const FaceLandmarks& landmarks, const BSplineSurface& fitted,
                        const Similarity& headToMesh) {
    const double height = landmarks.headHeight();
    if (!(height > 0) || !std::isfinite(height))
        throw CharacterError(mesh.path +
                             ": the landmarks give no head height (crown on the chin?)");
    const SurfaceProjector projector(fitted);
    FitDistances out;
    out.percent.resize(mesh.primitives.size());
    std::vector<double> dist;  // in the mesh's units
    double worst = -1;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const auto& p = mesh.primitives[pi];
        out.percent[pi].assign(p.positions.size(), -1.0f);
        for (std::size_t k = 0; k < p.positions.size(); ++k) {
            const FaceRegion r = regions.of[pi][k];
            if (r != FaceRegion::Face && r != FaceRegion::UpperLip && r != FaceRegion::LowerLip)
                continue;
            const glm::dvec3 h = headToMesh.toHead(glm::dvec3(p.positions[k]));
            const double d = projector.project(h).distance * headToMesh.scale;
            dist.push_back(d);
            out.percent[pi][k] = float(100.0 * d / height);
            if (d > worst) worst = d, out.worst = glm::dvec3(p.positions[k]);
        }
    }
    FitFigures& f = out.figures;
    f.headHeight = height;
    f.samples = int(dist.size());
    if (!dist.empty()) {
        std::sort(dist.begin(), dist.end());
        double sum = 0;
        for (double d : dist) sum += d;
        f.meanPercent = 100.0 * sum / double(dist.size()) / height;
        f.p95Percent = 100.0 *
                       dist[std::min(dist.size() - 1, std::size_t(0.95 * double(dist.size())))] /
                       height;
        f.maxPercent = 100.0 * dist.back() / height;
    }
    out.maxPercent = f.maxPercent;
    // The worst region: its bad vertices near the worst one.
    const double half = 0.5 * f.maxPercent;
    glm::dvec3 sum{0.0};
    int n = 0;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi)
        for (std::size_t k = 0; k < out.percent[pi].size(); ++k) {
            const glm::dvec3 q(mesh.primitives[pi].positions[k]);
            if (out.percent[pi][k] > half && glm::length(q - out.worst) < 0.1 * height)
                sum += q, ++n;
        }
    out.worstCentre = n ? sum / double(n) : out.worst;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi)
        for (std::size_t k = 0; k < out.percent[pi].size(); ++k) {
            const glm::dvec3 q(mesh.primitives[pi].positions[k]);
            if (out.percent[pi][k] > half && glm::length(q - out.worst) < 0.1 * height)
                out.worstRadius = std::max(out.worstRadius, glm::length(q - out.worstCentre));
        }
    out.worstRadius = std::max(out.worstRadius, 0.02 * height);
    return out;
}

namespace {

// `mesh` with the roles the file gives its parts: a copy when a role differs (changed in the
// editor's Parts step since the mesh was read), else `mesh` itself.
const CharacterMesh& withFileRoles(const CharacterFile& c, const CharacterMesh& mesh,
                                   std::optional<CharacterMesh>& copy) {
    for (const auto& part : c.parts)
        for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
            const auto& p = mesh.primitives[k];
            if (p.mesh != part.mesh || p.primitive != part.primitive || p.role == part.role)
                continue;
            if (!copy) copy = mesh;
            copy->primitives[k].role = part.role;
        }
    return copy ? *copy : mesh;
}

}  // namespace

FitDistances fitDistances(const CharacterFile& c, const CharacterMesh& mesh) {
    std::optional<CharacterMesh> copy;
    const CharacterMesh& m = withFileRoles(c, mesh, copy);
    const HeadModel& head = c.library.head;
    return measureFit(m, faceRegions(m, c.landmarks), c.landmarks,
                      BSplineSurface(head.spec, toCartesian(head.rest)), c.headToMesh);
}

void remeasureFit(CharacterFile& c, const CharacterMesh& mesh) {
    c.figures = fitDistances(c, mesh).figures;
}

}  // namespace articula::character
