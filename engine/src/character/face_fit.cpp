// The fit (docs/CHARACTER.md, "Fit"). Everything is solved in the head's own space (the
// template's units), so the fitted library obeys the library's rules and its muscles' radial
// amplitudes keep their meaning; the similarity carries it to the character's scale.
#include "articula/character/face_fit.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "articula/character/fit_distance.hpp"
#include "articula/surface/bspline_basis.hpp"
#include "skin_graph.hpp"
#include "surface_projection.hpp"

namespace articula::character {

glm::dvec3 Similarity::toMesh(const glm::dvec3& h) const {
    return scale * (rotation * h) + translation;
}
glm::dvec3 Similarity::toHead(const glm::dvec3& m) const {
    return glm::transpose(rotation) * (m - translation) / scale;
}
glm::dvec3 Similarity::deltaToMesh(const glm::dvec3& d) const {
    return scale * (rotation * d);
}

namespace {

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

// The seam's height and depth at x (linear between samples, flat beyond the corners).
struct SeamAt {
    double y, z;
};
SeamAt seamAt(const FaceLandmarks& l, double x) {
    const auto& up = l.seamUpper;
    const auto& lo = l.seamLower;
    const std::size_t n = up.size();
    auto at = [&](std::size_t k) {
        return SeamAt{0.5 * (up[k].y + lo[k].y), std::max(up[k].z, lo[k].z)};
    };
    if (x <= up[0].x) return at(0);
    if (x >= up[n - 1].x) return at(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k)
        if (x <= up[k + 1].x) {
            const double t = (x - up[k].x) / std::max(1e-12, up[k + 1].x - up[k].x);
            const SeamAt a = at(k), b = at(k + 1);
            return {a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
        }
    return at(n - 1);
}

// Umeyama's least-squares similarity dst = s R src + t.
Similarity similarityFrom(const std::vector<glm::dvec3>& src, const std::vector<glm::dvec3>& dst) {
    const std::size_t n = src.size();
    Eigen::Vector3d ms = Eigen::Vector3d::Zero(), md = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < n; ++k) {
        ms += Eigen::Vector3d(src[k].x, src[k].y, src[k].z);
        md += Eigen::Vector3d(dst[k].x, dst[k].y, dst[k].z);
    }
    ms /= double(n);
    md /= double(n);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    double var = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector3d a = Eigen::Vector3d(src[k].x, src[k].y, src[k].z) - ms;
        const Eigen::Vector3d b = Eigen::Vector3d(dst[k].x, dst[k].y, dst[k].z) - md;
        cov += b * a.transpose();
        var += a.squaredNorm();
    }
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
    if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;
    const Eigen::Matrix3d R = svd.matrixU() * S * svd.matrixV().transpose();
    const double scale = (svd.singularValues().asDiagonal() * S).trace() / var;
    const Eigen::Vector3d t = md - scale * R * ms;
    Similarity out;
    out.scale = scale;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.rotation[c][r] = R(r, c);
    out.translation = {t.x(), t.y(), t.z()};
    return out;
}

glm::dvec3 templatePoint(const BSplineSurface& s, const HeadModel& head, const char* name) {
    const Landmark* l = head.findLandmark(name);
    if (!l) throw CharacterError(std::string("the library's head has no landmark ") + name);
    return s.evaluate(l->u, l->v).position;
}

}  // namespace

// How much taller the falloff's ellipse is below its middle than the face's (1: the same).
constexpr double kBelowChinReach = 1.5;

FaceRegions faceRegions(const CharacterMesh& mesh, const FaceLandmarks& l) {
    FaceRegions out;
    const double eyeY =
        0.25 * (l.eyeOuterLeft.y + l.eyeInnerLeft.y + l.eyeInnerRight.y + l.eyeOuterRight.y);
    const double mouthY = 0.5 * (l.mouthCornerLeft.y + l.mouthCornerRight.y);
    const double W = glm::length(l.eyeOuterLeft - l.eyeOuterRight);
    const double browY = eyeY + 0.45 * (eyeY - mouthY);
    const double cx = 0.5 * (l.mouthCornerLeft.x + l.mouthCornerRight.x);
    const double cy = 0.5 * (browY + l.chin.y), ry = 0.5 * (browY - l.chin.y) * 1.25, rx = 0.85 * W;
    const double front = l.noseTip.z;
    const double mouthW = glm::length(l.mouthCornerLeft - l.mouthCornerRight);
    const glm::dvec3 eyes[2] = {0.5 * (l.eyeOuterLeft + l.eyeInnerLeft),
                                0.5 * (l.eyeOuterRight + l.eyeInnerRight)};
    const double eyeW = 0.5 * (glm::length(l.eyeOuterLeft - l.eyeInnerLeft) +
                               glm::length(l.eyeOuterRight - l.eyeInnerRight));
    const double xL = l.mouthCornerLeft.x + 0.3 * mouthW, xR = l.mouthCornerRight.x - 0.3 * mouthW;
    for (const auto& p : mesh.primitives) {
        auto& region = out.of.emplace_back(p.positions.size(), FaceRegion::Outside);
        auto& fall = out.falloff.emplace_back(p.positions.size(), 0.0f);
        if (p.role != PartRole::Skin) continue;
        for (std::size_t k = 0; k < p.positions.size(); ++k) {
            const glm::dvec3 v(p.positions[k]);
            const double d = std::hypot((v.x - cx) / rx, (v.y - cy) / ry);
            // The falloff reaches further below the chin than the face does: the jaw's motion
            // fades over the throat instead of folding the skin in a crease under the chin.
            const double fy = v.y < cy ? ry * kBelowChinReach : ry;
            const double dFall = std::hypot((v.x - cx) / rx, (v.y - cy) / fy);
            const double depth = front - v.z;
            const double w =
                (1 - smoothstep(0.8, 1.0, dFall)) * (1 - smoothstep(0.45 * W, 0.7 * W, depth));
            if (!(w > 0)) continue;
            fall[k] = float(w);
            FaceRegion r = d <= 0.85 && depth < 0.5 * W ? FaceRegion::Face : FaceRegion::Outside;
            if (r == FaceRegion::Outside) {
                region[k] = r;
                continue;
            }
            if (v.x > xR && v.x < xL && v.y < l.noseTip.y && v.y > l.chin.y) {
                const SeamAt s = seamAt(l, v.x);
                r = v.y >= s.y ? FaceRegion::UpperLip : FaceRegion::LowerLip;
                const bool inLips = v.x > l.mouthCornerRight.x && v.x < l.mouthCornerLeft.x &&
                                    v.y < l.upperLip.y && v.y > l.lowerLip.y;
                if (inLips && s.z - v.z > 0.12 * mouthW) r = FaceRegion::MouthInterior;
            }
            for (const auto& e : eyes)
                if (glm::length(glm::dvec2(v.x - e.x, v.y - e.y)) < 0.6 * eyeW &&
                    e.z - v.z > 0.15 * eyeW)
                    r = FaceRegion::Eye;
            region[k] = r;
        }
    }
    // The lips by the mesh, not by height (touching lips overlap the seam line): walking
    // the skin from the upper lip's middle and from the lower lip's, through the lips and
    // around the corners but not through the mouth's inside, each lip vertex belongs to the
    // seed it reaches first.
    const SkinGraph graph(mesh);
    std::vector<char> allowed(graph.size(), 0);
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        if (mesh.primitives[pi].role != PartRole::Skin) continue;
        for (std::size_t k = 0; k < mesh.primitives[pi].positions.size(); ++k) {
            const FaceRegion r = out.of[pi][k];
            if (r == FaceRegion::UpperLip || r == FaceRegion::LowerLip)
                allowed[graph.id(pi, k)] = 1;
        }
    }
    auto seedNear = [&](const glm::dvec3& q) {
        std::size_t best = 0;
        double bestD = 1e300;
        for (std::size_t w = 0; w < graph.size(); ++w)
            if (allowed[w] && glm::length(graph.point(w) - q) < bestD)
                bestD = glm::length(graph.point(w) - q), best = w;
        return best;
    };
    const std::vector<int> label =
        graph.nearestSeed({seedNear(l.upperLip), seedNear(l.lowerLip)}, allowed);
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        if (mesh.primitives[pi].role != PartRole::Skin) continue;
        for (std::size_t k = 0; k < mesh.primitives[pi].positions.size(); ++k) {
            FaceRegion& r = out.of[pi][k];
            if (r != FaceRegion::UpperLip && r != FaceRegion::LowerLip) continue;
            const int s = label[graph.id(pi, k)];
            if (s >= 0) r = s == 0 ? FaceRegion::UpperLip : FaceRegion::LowerLip;
        }
    }
    return out;
}

FitResult fitHead(const CharacterMesh& mesh, const FaceLandmarks& l, const FaceRegions& regions,
                  const HeadModel& templateHead) {
    const SurfaceSpec spec = templateHead.spec;
    const int nu = spec.nu, nv = spec.nv;
    const BSplineSurface templ(spec, toCartesian(templateHead.rest));
    // 1. Similarity on the landmarks.
    const std::vector<glm::dvec3> src = {
        templatePoint(templ, templateHead, landmark::kUpperLip),
        templatePoint(templ, templateHead, landmark::kLowerLip),
        templatePoint(templ, templateHead, landmark::kMouthCornerLeft),
        templatePoint(templ, templateHead, landmark::kMouthCornerRight),
        templatePoint(templ, templateHead, landmark::kChin),
        templatePoint(templ, templateHead, landmark::kNoseTip),
        templatePoint(templ, templateHead, landmark::kEyeLeft),
        templatePoint(templ, templateHead, landmark::kEyeRight)};
    const std::vector<glm::dvec3> dst = {l.upperLip,
                                         l.lowerLip,
                                         l.mouthCornerLeft,
                                         l.mouthCornerRight,
                                         l.chin,
                                         l.noseTip,
                                         0.5 * (l.eyeOuterLeft + l.eyeInnerLeft),
                                         0.5 * (l.eyeOuterRight + l.eyeInnerRight)};
    FitResult result;
    result.headToMesh = similarityFrom(src, dst);
    const Similarity& sim = result.headToMesh;
    if (!(sim.scale > 0) || !std::isfinite(sim.scale))
        throw CharacterError(mesh.path + ": the landmarks are degenerate (all in one place?)");
    // 2. Warp the net so its landmarks land on the face's (Gaussian radial basis functions).
    std::vector<glm::dvec3> target(dst.size()), residual(dst.size());
    for (std::size_t k = 0; k < dst.size(); ++k) {
        target[k] = sim.toHead(dst[k]);
        residual[k] = target[k] - src[k];
    }
    const double sigma = 0.18;
    const auto phi = [&](const glm::dvec3& a, const glm::dvec3& b) {
        const double d = glm::length(a - b) / sigma;
        return std::exp(-d * d);
    };
    const int m = int(src.size());
    Eigen::MatrixXd K(m, m);
    Eigen::MatrixXd rhs(m, 3);
    for (int a = 0; a < m; ++a) {
        for (int b = 0; b < m; ++b) K(a, b) = phi(src[a], src[b]) + (a == b ? 1e-6 : 0.0);
        rhs.row(a) << residual[a].x, residual[a].y, residual[a].z;
    }
    const Eigen::MatrixXd coef = K.ldlt().solve(rhs);
    std::vector<glm::dvec3> warped = toCartesian(templateHead.rest);
    for (auto& p : warped) {
        glm::dvec3 d{0.0};
        for (int a = 0; a < m; ++a)
            d += phi(p, src[a]) * glm::dvec3(coef(a, 0), coef(a, 1), coef(a, 2));
        p += d;
    }
    // 3. The data: face vertices in head space, lips kept on their side of the line.
    const Landmark* upperInner = templateHead.findLandmark(landmark::kUpperLipInner);
    const Landmark* lowerInner = templateHead.findLandmark(landmark::kLowerLipInner);
    const Landmark* cornerL = templateHead.findLandmark(landmark::kMouthCornerLeft);
    const Landmark* cornerR = templateHead.findLandmark(landmark::kMouthCornerRight);
    if (!upperInner || !lowerInner || !cornerL || !cornerR)
        throw CharacterError("the library's head lacks the lip landmarks the fit needs");
    const double vLine = 0.5 * (cornerL->v + cornerR->v);
    struct Datum {
        glm::dvec3 p;
        FaceRegion region;
    };
    std::vector<Datum> data;
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const auto& p = mesh.primitives[pi];
        for (std::size_t k = 0; k < p.positions.size(); ++k) {
            const FaceRegion r = regions.of[pi][k];
            if (r == FaceRegion::Face || r == FaceRegion::UpperLip || r == FaceRegion::LowerLip)
                data.push_back({sim.toHead(glm::dvec3(p.positions[k])), r});
        }
    }
    if (data.size() < 50)
        throw CharacterError(mesh.path + ": fewer than 50 face vertices to fit to");
    // The seam: fixed (u, v) on the surface's lip contact rows, corners at the corners.
    struct Pin {
        glm::dvec3 p;
        double u, v;
    };
    std::vector<Pin> pins;
    const std::size_t ns = l.seamUpper.size();
    const double xR = l.seamUpper.front().x, xL = l.seamUpper.back().x;
    for (std::size_t k = 0; k < ns; ++k) {
        const double t = (l.seamUpper[k].x - xR) / std::max(1e-12, xL - xR);
        const double u = cornerR->u + t * (cornerL->u - cornerR->u);
        if (k == 0 || k + 1 == ns) {
            const Landmark* c = k == 0 ? cornerR : cornerL;
            pins.push_back({sim.toHead(l.seamUpper[k]), c->u, c->v});
            continue;
        }
        pins.push_back({sim.toHead(l.seamUpper[k]), u, upperInner->v});
        pins.push_back({sim.toHead(l.seamLower[k]), u, lowerInner->v});
    }
    // 4. Least squares of the control points, a few rounds of project-and-solve.
    const PeriodicBasis bu(nu, spec.orderU);
    const ClampedBasis bv(nv, spec.orderV);
    const int nc = nu * nv;
    std::vector<glm::dvec3> net = warped;
    const double dataWeight = 1.0 / double(data.size());
    const double pinWeight = 0.3 / double(pins.size());
    const double smooth = 2e-6, anchor = 2e-6;
    std::vector<Projection> proj(data.size());
    // Project, solve, again: each round moves the closest points a little further; stop when
    // the mean distance gains less than 1 % a round (at most kMaxRounds).
    constexpr int kMaxRounds = 30;
    double lastMean = 1e300;
    for (int round = 0; round < kMaxRounds; ++round) {
        const BSplineSurface surface(spec, net);
        const SurfaceProjector projector(surface);
        for (std::size_t k = 0; k < data.size(); ++k) {
            const double vmin = data[k].region == FaceRegion::UpperLip ? vLine : 0.0;
            const double vmax = data[k].region == FaceRegion::LowerLip ? vLine : 1.0;
            proj[k] = projector.project(data[k].p, vmin, vmax);
        }
        double mean = 0;
        for (const auto& pr : proj) mean += pr.distance;
        mean /= double(proj.size());
        if (mean > 0.995 * lastMean) break;
        lastMean = mean;
        std::vector<Eigen::Triplet<double>> rows;
        std::vector<glm::dvec3> b;
        int row = 0;
        auto addPoint = [&](double u, double v, const glm::dvec3& p, double w) {
            const BasisSpan su = bu.evaluate(u), sv = bv.evaluate(v);
            const double sw = std::sqrt(w);
            for (int a = 0; a < su.order; ++a)
                for (int c = 0; c < sv.order; ++c) {
                    const int i = (su.first + a) % nu, j = sv.first + c;
                    rows.emplace_back(row, i + nu * j, sw * su.value[a] * sv.value[c]);
                }
            b.push_back(sw * p);
            ++row;
        };
        for (std::size_t k = 0; k < data.size(); ++k)
            addPoint(proj[k].u, proj[k].v, data[k].p, dataWeight);
        for (const auto& pin : pins) addPoint(pin.u, pin.v, pin.p, pinWeight);
        // Smoothness of the change from the warped net (second differences, wrapped in u),
        // and a weak anchor for control points the face does not reach.
        const double ss = std::sqrt(smooth), sa = std::sqrt(anchor);
        for (int j = 0; j < nv; ++j)
            for (int i = 0; i < nu; ++i) {
                const int c = i + nu * j;
                const int l0 = (i + nu - 1) % nu + nu * j, r0 = (i + 1) % nu + nu * j;
                rows.emplace_back(row, l0, ss);
                rows.emplace_back(row, c, -2 * ss);
                rows.emplace_back(row, r0, ss);
                b.push_back(ss * (warped[l0] - 2.0 * warped[c] + warped[r0]));
                ++row;
                if (j > 0 && j + 1 < nv) {
                    rows.emplace_back(row, c - nu, ss);
                    rows.emplace_back(row, c, -2 * ss);
                    rows.emplace_back(row, c + nu, ss);
                    b.push_back(ss * (warped[c - nu] - 2.0 * warped[c] + warped[c + nu]));
                    ++row;
                }
                rows.emplace_back(row, c, sa);
                b.push_back(sa * warped[c]);
                ++row;
            }
        Eigen::SparseMatrix<double> A(row, nc);
        A.setFromTriplets(rows.begin(), rows.end());
        Eigen::MatrixXd B(row, 3);
        for (int r = 0; r < row; ++r) B.row(r) << b[r].x, b[r].y, b[r].z;
        const Eigen::SparseMatrix<double> AtA = A.transpose() * A;
        const Eigen::MatrixXd AtB = A.transpose() * B;
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(AtA);
        if (solver.info() != Eigen::Success)
            throw CharacterError(mesh.path + ": the fit's system is singular");
        const Eigen::MatrixXd X = solver.solve(AtB);
        for (int c = 0; c < nc; ++c) net[c] = {X(c, 0), X(c, 1), X(c, 2)};
        // The crown stays a pole (one point), as the model wants.
        glm::dvec3 pole{0.0};
        for (int i = 0; i < nu; ++i) pole += net[i + nu * (nv - 1)];
        for (int i = 0; i < nu; ++i) net[i + nu * (nv - 1)] = pole / double(nu);
    }
    // 5. The figures, over every face vertex, in the mesh's units: the one measure the
    // editor's heat map takes too.
    result.figures = measureFit(mesh, regions, l, BSplineSurface(spec, net), sim).figures;
    // 6. Back to the model's spherical control points.
    result.head = templateHead;
    for (int c = 0; c < nc; ++c) {
        result.head.rest[c] = toSpherical(net[c]);
        if (!(result.head.rest[c].r > 1e-3))
            throw CharacterError(mesh.path +
                                 ": the fitted net passes through the head's centre (control " +
                                 std::to_string(c) + "); the landmarks may be wrong");
    }
    return result;
}

}  // namespace articula::character
