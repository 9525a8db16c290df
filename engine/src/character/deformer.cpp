// The bind and the deformer (docs/CHARACTER.md, "Bind"). A bound vertex keeps its surface
// parameters and the basis values there, so a frame costs one small sum per vertex; the rest
// position is computed by the very same code from the rest net, so at rest the difference is
// exactly zero.
#include "articula/character/deformer.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <tuple>

#include "mesh_topology.hpp"
#include "surface_projection.hpp"

namespace articula::character {
namespace {

double smoothstep(double e0, double e1, double x) {
    const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3 - 2 * t);
}

}  // namespace

Deformer::Stencil Deformer::stencil(double u, double v) const {
    const BasisSpan su = basisU_.evaluate(u), sv = basisV_.evaluate(v);
    Stencil s;
    s.iu = su.first;
    s.jv = sv.first;
    for (int k = 0; k < kMaxOrder; ++k) {
        s.nu[k] = float(su.value[k]);
        s.dnu[k] = float(su.d1[k]);
        s.mv[k] = float(sv.value[k]);
        s.dmv[k] = float(sv.d1[k]);
    }
    return s;
}

glm::dvec3 Deformer::place(const Stencil& s, const glm::dvec3& offset,
                           const std::vector<glm::dvec3>& net) const {
    const int nu = spec_.nu, ou = spec_.orderU, ov = spec_.orderV;
    glm::dvec3 p{0.0}, du{0.0}, dv{0.0};
    for (int b = 0; b < ov; ++b) {
        const int row = (s.jv + b) * nu;
        glm::dvec3 cp{0.0}, cd{0.0};
        for (int a = 0; a < ou; ++a) {
            int i = s.iu + a;
            if (i >= nu) i -= nu;
            const glm::dvec3& P = net[row + i];
            cp += double(s.nu[a]) * P;
            cd += double(s.dnu[a]) * P;
        }
        p += double(s.mv[b]) * cp;
        du += double(s.mv[b]) * cd;
        dv += double(s.dmv[b]) * cp;
    }
    if (offset == glm::dvec3(0.0)) return p;
    glm::dvec3 n = glm::cross(du, dv);
    const double ln = glm::length(n);
    n = ln > 1e-300 ? n / ln : glm::dvec3(0, 0, 1);
    glm::dvec3 e1 = du - glm::dot(du, n) * n;
    const double l1 = glm::length(e1);
    e1 = l1 > 1e-300 ? e1 / l1 : glm::dvec3(1, 0, 0);
    const glm::dvec3 e2 = glm::cross(n, e1);
    return p + offset.x * e1 + offset.y * e2 + offset.z * n;
}

void Deformer::addStencil(std::vector<std::pair<int, float>>& out, double u, double v,
                          double share) const {
    if (!(share > 0)) return;
    const BasisSpan su = basisU_.evaluate(u), sv = basisV_.evaluate(v);
    for (int b = 0; b < sv.order; ++b)
        for (int a = 0; a < su.order; ++a) {
            const double w = share * su.value[a] * sv.value[b];
            if (w == 0) continue;
            const int c = (su.first + a) % spec_.nu + spec_.nu * (sv.first + b);
            auto it =
                std::find_if(out.begin(), out.end(), [c](const auto& e) { return e.first == c; });
            if (it == out.end())
                out.push_back({c, float(w)});
            else
                it->second += float(w);
        }
}

void Deformer::smoothWeights(const CharacterPrimitive& p,
                             const std::vector<std::uint32_t>& vertices,
                             const std::vector<FaceRegion>& regions, double mouthMidX,
                             double mouthHalfWidth,
                             std::vector<std::vector<std::pair<int, float>>>& weights) const {
    // Neighbours among the bound vertices (by edges, and by equal positions across UV seams).
    std::vector<int> slot(p.positions.size(), -1);
    for (std::size_t k = 0; k < vertices.size(); ++k) slot[vertices[k]] = int(k);
    std::vector<std::vector<int>> next(vertices.size());
    auto link = [&](std::uint32_t a, std::uint32_t b) {
        const int sa = slot[a], sb = slot[b];
        if (sa < 0 || sb < 0 || sa == sb) return;
        // Never across the lip line: the upper lip's motion stays off the lower lip's, also
        // through the mouth's inside, whose own blend already parts them.
        // Near the corners, where the lips join, the two lips' motions blend (no tear).
        const FaceRegion ra = regions[std::size_t(sa)], rb = regions[std::size_t(sb)];
        const bool acrossLips = (ra == FaceRegion::UpperLip && rb == FaceRegion::LowerLip) ||
                                (ra == FaceRegion::LowerLip && rb == FaceRegion::UpperLip);
        const bool nearCorner = std::abs(p.positions[a].x - mouthMidX) > 0.75 * mouthHalfWidth;
        if (ra != rb && (ra == FaceRegion::MouthInterior || rb == FaceRegion::MouthInterior ||
                         (acrossLips && !nearCorner)))
            return;
        next[sa].push_back(sb);
        next[sb].push_back(sa);
    };
    for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3)
        for (int e = 0; e < 3; ++e) link(p.triangles[t + e], p.triangles[t + (e + 1) % 3]);
    {
        std::vector<std::uint32_t> order(vertices.begin(), vertices.end());
        std::sort(order.begin(), order.end(), [&](auto a, auto b) {
            const auto &pa = p.positions[a], &pb = p.positions[b];
            return std::tie(pa.x, pa.y, pa.z) < std::tie(pb.x, pb.y, pb.z);
        });
        for (std::size_t k = 1; k < order.size(); ++k)
            if (p.positions[order[k]] == p.positions[order[k - 1]]) link(order[k], order[k - 1]);
    }
    for (auto& n : next) {
        std::sort(n.begin(), n.end());
        n.erase(std::unique(n.begin(), n.end()), n.end());
    }
    // The smoothing's reach is a share of the mouth, whatever the mesh's density: neighbour
    // averaging spreads about sqrt(rounds) edges, so the rounds grow with the square of how
    // much shorter the edges are than the VALID avatar's (4 rounds at 0.136 of the mouth's
    // half-width; the denser ICT head gets 8 and loses most of its folds under U).
    double edgeSum = 0;
    std::size_t edges = 0;
    for (std::size_t k = 0; k < next.size(); ++k)
        for (const int q : next[k]) {
            edgeSum +=
                glm::length(p.positions[vertices[k]] - p.positions[vertices[std::size_t(q)]]);
            ++edges;
        }
    const double edge = edges > 0 ? edgeSum / double(edges) / std::max(1e-12, mouthHalfWidth) : 1.0;
    const double reference = 0.136;
    const int kRounds =
        int(std::clamp(std::lround(4.0 * (reference / edge) * (reference / edge)), 4L, 16L));
    const int nc = spec_.nu * spec_.nv;
    std::vector<float> dense(nc, 0.0f);
    std::vector<int> touched;
    for (int round = 0; round < kRounds; ++round) {
        std::vector<std::vector<std::pair<int, float>>> next_weights(weights.size());
        for (std::size_t k = 0; k < weights.size(); ++k) {
            touched.clear();
            auto add = [&](const std::vector<std::pair<int, float>>& wv, float f) {
                for (const auto& [c, w] : wv) {
                    if (dense[c] == 0.0f) touched.push_back(c);
                    dense[c] += f * w;
                }
            };
            add(weights[k], next[k].empty() ? 1.0f : 0.5f);
            for (int n : next[k]) add(weights[n], 0.5f / float(next[k].size()));
            // Keep the weights that matter, summing to 1 as the basis does.
            float sum = 0, top = 0;
            for (int c : touched) top = std::max(top, dense[c]);
            auto& out = next_weights[k];
            for (int c : touched) {
                if (dense[c] > 2e-3f * top) out.push_back({c, dense[c]}), sum += dense[c];
                dense[c] = 0.0f;
            }
            for (auto& e : out) e.second /= sum;
        }
        weights = std::move(next_weights);
    }
}

Deformer::Deformer(const CharacterFile& character, const CharacterMesh& mesh)
    : character_(&character),
      mesh_(&mesh),
      field_(character.library),
      spec_(character.library.head.spec),
      basisU_(spec_.nu, spec_.orderU),
      basisV_(spec_.nv, spec_.orderV) {
    const HeadModel& head = character.library.head;
    const Similarity& sim = character.headToMesh;
    const FaceLandmarks& l = character.landmarks;
    restNet_ = toCartesian(head.rest);
    const BSplineSurface rest(spec_, restNet_);
    const SurfaceProjector projector(rest);
    const Landmark* cornerL = head.findLandmark(landmark::kMouthCornerLeft);
    const Landmark* cornerR = head.findLandmark(landmark::kMouthCornerRight);
    const Landmark* upperInner = head.findLandmark(landmark::kUpperLipInner);
    const Landmark* lowerInner = head.findLandmark(landmark::kLowerLipInner);
    const Landmark* chin = head.findLandmark(landmark::kChin);
    if (!cornerL || !cornerR || !upperInner || !lowerInner || !chin)
        throw CharacterError("the character's library lacks the mouth landmarks the bind needs");
    const double vLine = 0.5 * (cornerL->v + cornerR->v);
    const FaceRegions regions = faceRegions(mesh, l);
    const double mouthW = glm::length(l.mouthCornerLeft - l.mouthCornerRight);
    const double xR = l.mouthCornerRight.x, xL = l.mouthCornerLeft.x;
    const double mouthY = 0.5 * (l.mouthCornerLeft.y + l.mouthCornerRight.y);
    const double lipSpan = std::max(1e-9, l.upperLip.y - l.lowerLip.y);
    const std::size_t ns = l.seamUpper.size();
    std::vector<double> seamX;
    for (std::size_t k = 1; k + 1 < ns; ++k) {
        const double s = (l.seamUpper[k].x - xR) / std::max(1e-12, xL - xR);
        const double u = cornerR->u + s * (cornerL->u - cornerR->u);
        SeamSample sample;
        sample.upper = stencil(u, upperInner->v);
        sample.lower = stencil(u, lowerInner->v);
        sample.restUpper = place(sample.upper, glm::dvec3(0.0), restNet_);
        sample.restLower = place(sample.lower, glm::dvec3(0.0), restNet_);
        sample.restGap = std::max(0.0, l.seamUpper[k].y - l.seamLower[k].y);
        seam_.push_back(sample);
        seamX.push_back(l.seamUpper[k].x);
    }
    allowedPress_ = 0.004 * l.headHeight();
    closingTravel_ = 0.016 * l.headHeight();
    // The mesh's own gap at each sample: near the seam the skin falls into two pieces (the
    // mouth is open, even where the lips touch); the upper piece's lowest vertex minus the
    // lower piece's highest, at least 0.
    {
        const double column = seamX.size() > 1 ? std::abs(seamX[1] - seamX[0]) : mouthW;
        for (std::size_t q = 0; q < seam_.size(); ++q) {
            const glm::dvec3 sp = 0.5 * (l.seamUpper[q + 1] + l.seamLower[q + 1]);
            for (const auto& p : mesh.primitives) {
                if (p.role != PartRole::Skin) continue;
                std::vector<std::uint32_t> near;
                std::vector<int> slot(p.positions.size(), -1);
                for (std::uint32_t k = 0; k < p.positions.size(); ++k) {
                    const glm::dvec3 v(p.positions[k]);
                    if (std::abs(v.x - seamX[q]) < 0.65 * column &&
                        std::abs(v.y - sp.y) < 0.4 * lipSpan && v.z > sp.z - 0.05 * mouthW) {
                        slot[k] = int(near.size());
                        near.push_back(k);
                    }
                }
                if (near.size() < 4) continue;
                std::vector<int> parent(near.size());
                for (std::size_t i = 0; i < near.size(); ++i) parent[i] = int(i);
                auto root = [&](int i) {
                    while (parent[std::size_t(i)] != i)
                        i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
                    return i;
                };
                for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3)
                    for (int e = 0; e < 3; ++e) {
                        const int a = slot[p.triangles[t + e]],
                                  b = slot[p.triangles[t + (e + 1) % 3]];
                        if (a >= 0 && b >= 0) parent[std::size_t(root(a))] = root(b);
                    }
                for (std::size_t i = 0; i < near.size(); ++i)
                    for (std::size_t j = i + 1; j < near.size(); ++j)
                        if (p.positions[near[i]] == p.positions[near[j]])
                            parent[std::size_t(root(int(i)))] = root(int(j));
                std::map<int, std::pair<double, int>> mean;
                for (std::size_t i = 0; i < near.size(); ++i) {
                    auto& m = mean[root(int(i))];
                    m.first += p.positions[near[i]].y;
                    ++m.second;
                }
                int top = -1, bottom = -1;
                double yTop = -1e300, yBottom = 1e300;
                for (const auto& [r, m] : mean) {
                    if (m.second < 2) continue;
                    const double y = m.first / m.second;
                    if (y > yTop) yTop = y, top = r;
                    if (y < yBottom) yBottom = y, bottom = r;
                }
                if (top < 0 || top == bottom) continue;
                double lowest = 1e300, highest = -1e300;
                for (std::size_t i = 0; i < near.size(); ++i) {
                    const double y = p.positions[near[i]].y;
                    if (root(int(i)) == top) lowest = std::min(lowest, y);
                    if (root(int(i)) == bottom) highest = std::max(highest, y);
                }
                seam_[q].restGap = std::max(0.0, lowest - highest);
                break;
            }
        }
    }
    for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
        const CharacterPrimitive& p = mesh.primitives[pi];
        Moving m;
        m.primitive = int(pi);
        m.mesh = p.mesh;
        m.primitiveIndex = p.primitive;
        m.vertexCount = p.positions.size();
        m.toAccessor = p.toAccessor;
        m.positions = &p.positions;
        if (p.role == PartRole::Skin) {
            // Each vertex: its closest point (u, v) on the fitted surface (lips on their side
            // of the lip line), so at first the basis weights there; the mouth interior a blend
            // of the two lips' contact rows. Then the weights are smoothed over the mesh's
            // edges, so neighbours that landed on two sides of a fold of the surface move
            // together and nothing tears.
            std::vector<std::vector<std::pair<int, float>>> weights;
            std::vector<FaceRegion> vertexRegions;
            for (std::size_t k = 0; k < p.positions.size(); ++k) {
                const float w = regions.falloff[pi][k];
                if (!(w > 0)) continue;
                const glm::dvec3 mp(p.positions[k]);
                const glm::dvec3 hp = sim.toHead(mp);
                const FaceRegion r = regions.of[pi][k];
                std::vector<std::pair<int, float>> wv;
                float falloff = w;
                SurfaceBinding binding;
                if (r == FaceRegion::MouthInterior) {
                    // Between the lips' motions, by height; fading with depth behind the seam.
                    const double s = std::clamp((mp.x - xR) / std::max(1e-12, xL - xR), 0.0, 1.0);
                    const double u = cornerR->u + s * (cornerL->u - cornerR->u);
                    const std::size_t seamK =
                        std::min(l.seamUpper.size() - 1,
                                 std::size_t(std::lround(s * double(l.seamUpper.size() - 1))));
                    const double seamY = 0.5 * (l.seamUpper[seamK].y + l.seamLower[seamK].y);
                    const double seamZ = std::max(l.seamUpper[seamK].z, l.seamLower[seamK].z);
                    const double t = std::clamp(0.5 + (mp.y - seamY) / lipSpan, 0.0, 1.0);
                    falloff = float(w * (1 - smoothstep(0.0, 0.6 * mouthW, seamZ - mp.z)));
                    if (!(falloff > 0)) continue;
                    addStencil(wv, u, upperInner->v, t);
                    addStencil(wv, u, lowerInner->v, 1 - t);
                    binding = {float(u), float(t * upperInner->v + (1 - t) * lowerInner->v),
                               glm::vec3(0.0f)};
                } else {
                    const double vmin = r == FaceRegion::UpperLip ? vLine : 0.0;
                    const double vmax = r == FaceRegion::LowerLip ? vLine : 1.0;
                    const Projection pr = projector.project(hp, vmin, vmax);
                    const Frame f = surfaceFrame(rest, pr.u, pr.v);
                    const glm::dvec3 d = hp - f.position;
                    binding = {float(pr.u), float(pr.v),
                               glm::vec3(glm::dot(d, f.e1), glm::dot(d, f.e2), glm::dot(d, f.n))};
                    addStencil(wv, pr.u, pr.v, 1.0);
                }
                if ((r == FaceRegion::UpperLip || r == FaceRegion::LowerLip) && !seamX.empty() &&
                    mp.x > xR && mp.x < xL) {
                    std::size_t best = 0;
                    for (std::size_t q = 1; q < seamX.size(); ++q)
                        if (std::abs(seamX[q] - mp.x) < std::abs(seamX[best] - mp.x)) best = q;
                    const double seamY = 0.5 * (l.seamUpper[best + 1].y + l.seamLower[best + 1].y);
                    const double near =
                        falloff * (1 - smoothstep(0.0, lipSpan, std::abs(mp.y - seamY)));
                    if (near > 0)
                        m.contacts.push_back({std::uint32_t(m.vertices.size()), std::uint32_t(best),
                                              float(r == FaceRegion::UpperLip ? near : -near)});
                }
                m.vertices.push_back(std::uint32_t(k));
                vertexRegions.push_back(r);
                m.falloff.push_back(falloff);
                m.bindings.push_back(binding);
                weights.push_back(std::move(wv));
            }
            if (m.vertices.empty()) continue;
            smoothWeights(p, m.vertices, vertexRegions, 0.5 * (xL + xR), 0.5 * (xL - xR), weights);
            m.start.push_back(0);
            for (const auto& wv : weights) {
                for (const auto& [c, w] : wv) {
                    m.control.push_back(std::uint32_t(c));
                    m.weight.push_back(w);
                }
                m.start.push_back(std::uint32_t(m.control.size()));
            }
        } else if (p.role == PartRole::LowerTeeth) {
            // Pieces below the mouth line ride on the jaw, pieces above stay; a piece reaching
            // far both ways (gums and tongue in one) is split by height over a soft band.
            m.rigidJaw = true;
            const double band = 0.1 * mouthW;
            for (const auto& piece : connectedPieces(p)) {
                double lo = 1e300, hi = -1e300;
                for (auto v : piece.vertices)
                    lo = std::min(lo, double(p.positions[v].y)),
                    hi = std::max(hi, double(p.positions[v].y));
                const bool straddles = hi > mouthY + band && lo < mouthY - 0.3 * mouthW;
                for (auto v : piece.vertices) {
                    const double y = p.positions[v].y;
                    const double w = straddles ? 1 - smoothstep(mouthY - band, mouthY + band, y)
                                               : (piece.centroid.y < mouthY ? 1.0 : 0.0);
                    if (!(w > 0)) continue;
                    m.jawVertices.push_back(v);
                    m.jawRest.push_back(p.positions[v]);
                    m.jawWeight.push_back(float(w));
                }
            }
            if (m.jawVertices.empty()) continue;
        } else
            continue;
        parts_.push_back(std::move(m));
        moving_.push_back(int(pi));
    }
    // The jaw's motion: the lower face between the lip line and the chin.
    for (int a = 0; a <= 6; ++a)
        for (int b = 0; b <= 4; ++b) {
            const double u = cornerR->u + (cornerL->u - cornerR->u) * a / 6.0;
            const double v = chin->v + (lowerInner->v - chin->v) * b / 4.0;
            jawSamples_.push_back(stencil(u, v));
        }
    for (const auto& s : jawSamples_) jawRest_.push_back(place(s, glm::dvec3(0.0), restNet_));
}

std::vector<Deformer::VertexMotion> Deformer::vertexMotion(int primitive) const {
    std::vector<VertexMotion> motion(mesh_->primitives.at(std::size_t(primitive)).positions.size(),
                                     VertexMotion::Still);
    for (const Moving& m : parts_) {
        if (m.primitive != primitive) continue;
        for (const auto v : m.vertices) motion[v] = VertexMotion::Bends;
        for (std::size_t k = 0; k < m.jawVertices.size(); ++k)
            motion[m.jawVertices[k]] =
                m.jawWeight[k] == 1.0f ? VertexMotion::Jaw : VertexMotion::Bends;
    }
    return motion;
}

const Deformer::SurfaceBinding* Deformer::bindingOf(int primitive, std::uint32_t vertex) const {
    for (const auto& m : parts_) {
        if (m.primitive != primitive) continue;
        // The bound vertices are in increasing order (the bind walks them so).
        const auto at = std::lower_bound(m.vertices.begin(), m.vertices.end(), vertex);
        if (at == m.vertices.end() || *at != vertex) return nullptr;
        return &m.bindings[std::size_t(at - m.vertices.begin())];
    }
    return nullptr;
}

std::size_t Deformer::boundVertices() const {
    std::size_t n = 0;
    for (const auto& m : parts_) n += m.vertices.size() + m.jawVertices.size();
    return n;
}

void Deformer::deform(std::span<const PoseWeight> mix,
                      std::vector<std::vector<glm::vec3>>& out) const {
    thread_local std::vector<glm::dvec3> net;
    field_.net(mix, net);
    evaluate(net, out);
}

void Deformer::deformNet(const std::vector<glm::dvec3>& net,
                         std::vector<std::vector<glm::vec3>>& out) const {
    evaluate(net, out);
}

void Deformer::evaluate(const std::vector<glm::dvec3>& net,
                        std::vector<std::vector<glm::vec3>>& out) const {
    const Similarity& sim = character_->headToMesh;
    const glm::dmat3 toMesh = sim.scale * sim.rotation;
    out.resize(parts_.size());
    // The control points' motion in the fit space: exactly zero where the net is at rest.
    thread_local std::vector<glm::dvec3> moved;
    moved.resize(net.size());
    for (std::size_t c = 0; c < net.size(); ++c) moved[c] = toMesh * (net[c] - restNet_[c]);
    // The jaw as a rigid motion (Kabsch) of the lower face's samples; none at all when they
    // did not move.
    bool jawMoves = false;
    std::vector<glm::dvec3> posed(jawSamples_.size());
    for (std::size_t k = 0; k < jawSamples_.size(); ++k) {
        posed[k] = place(jawSamples_[k], glm::dvec3(0.0), net);
        jawMoves = jawMoves || posed[k] != jawRest_[k];
    }
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d c0 = Eigen::Vector3d::Zero(), c1 = Eigen::Vector3d::Zero();
    if (jawMoves) {
        for (std::size_t k = 0; k < posed.size(); ++k) {
            c0 += Eigen::Vector3d(jawRest_[k].x, jawRest_[k].y, jawRest_[k].z);
            c1 += Eigen::Vector3d(posed[k].x, posed[k].y, posed[k].z);
        }
        c0 /= double(posed.size());
        c1 /= double(posed.size());
        Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
        for (std::size_t k = 0; k < posed.size(); ++k)
            H += (Eigen::Vector3d(posed[k].x, posed[k].y, posed[k].z) - c1) *
                 (Eigen::Vector3d(jawRest_[k].x, jawRest_[k].y, jawRest_[k].z) - c0).transpose();
        Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
        Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
        if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) S(2, 2) = -1;
        R = svd.matrixU() * S * svd.matrixV().transpose();
    }
    // How far the lips cross beyond a light press, per seam sample (mesh up is y).
    thread_local std::vector<double> press;
    press.assign(seam_.size(), 0.0);
    for (std::size_t k = 0; k < seam_.size(); ++k) {
        const SeamSample& s = seam_[k];
        const glm::dvec3 du = toMesh * (place(s.upper, glm::dvec3(0.0), net) - s.restUpper);
        const glm::dvec3 dl = toMesh * (place(s.lower, glm::dvec3(0.0), net) - s.restLower);
        // Closing (the surface's lips approach): a mesh whose lips are apart at rest closes
        // its own gap too, in proportion to the travel the template's lips take to contact.
        const double dg = du.y - dl.y;
        const double close = dg < 0 ? std::max(-s.restGap, dg * s.restGap / closingTravel_) : 0.0;
        const double gap = s.restGap + dg + close;
        press[k] = close + std::max(0.0, -gap - allowedPress_);
    }
    for (std::size_t pi = 0; pi < parts_.size(); ++pi) {
        const Moving& m = parts_[pi];
        std::vector<glm::vec3>& d = out[pi];
        d.assign(m.vertexCount, glm::vec3(0.0f));
        for (std::size_t k = 0; k < m.vertices.size(); ++k) {
            glm::dvec3 delta{0.0};
            for (std::uint32_t e = m.start[k]; e < m.start[k + 1]; ++e)
                delta += double(m.weight[e]) * moved[m.control[e]];
            d[m.vertices[k]] = glm::vec3(double(m.falloff[k]) * delta) + glm::vec3(0.0f);
        }
        for (const auto& c : m.contacts)
            if (press[c.sample] != 0)
                d[m.vertices[c.slot]].y += float(0.5 * press[c.sample] * double(c.share));
        if (m.rigidJaw && jawMoves) {
            for (std::size_t k = 0; k < m.jawVertices.size(); ++k) {
                const std::uint32_t v = m.jawVertices[k];
                const glm::dvec3 h = sim.toHead(glm::dvec3(m.jawRest[k]));
                const Eigen::Vector3d e = R * (Eigen::Vector3d(h.x, h.y, h.z) - c0) + c1;
                const glm::dvec3 delta = glm::dvec3(e.x(), e.y(), e.z()) - h;
                d[v] = glm::vec3(double(m.jawWeight[k]) * (toMesh * delta));
            }
        }
    }
}

MorphTargets Deformer::targets(const std::vector<TargetRecipe>& recipes) const {
    std::vector<TargetSpec> specs;
    for (const auto& r : recipes) {
        TargetSpec s;
        s.name = r.name;
        s.muscles = r.pose.muscles;
        s.side = r.side;
        specs.push_back(std::move(s));
    }
    return targets(specs);
}

MorphTargets Deformer::targets(const std::vector<TargetSpec>& specs) const {
    MorphTargets out;
    for (std::size_t pi = 0; pi < parts_.size(); ++pi) {
        PrimitiveTargets t;
        t.mesh = parts_[pi].mesh;
        t.primitive = parts_[pi].primitiveIndex;
        out.primitives.push_back(std::move(t));
    }
    const PoseLibrary& library = field_.library();
    std::vector<std::vector<glm::vec3>> frame;
    std::vector<Spherical> spherical;
    for (const TargetSpec& spec : specs) {
        std::vector<PoseWeight> mix;
        for (const auto& [key, weight] : spec.poses) {
            const int index = library.poseIndex(key);
            if (index < 0)
                throw CharacterError("target " + spec.name + ": the library has no pose \"" + key +
                                     "\"");
            mix.push_back({index, weight});
        }
        field_.sphericalNet(mix, spherical);
        if (!spec.muscles.empty()) {
            Pose extra;
            extra.key = spec.name;
            for (const auto& [name, activation] : spec.muscles) {
                if (library.muscleIndex(name) < 0)
                    throw CharacterError("target " + spec.name + ": the library has no muscle \"" +
                                         name + "\"");
                extra.muscles[name] = activation;
            }
            const auto disp = poseDisplacement(library, extra);
            for (std::size_t k = 0; k < spherical.size(); ++k) {
                spherical[k].alpha += disp[k].alpha;
                spherical[k].beta += disp[k].beta;
                spherical[k].r += disp[k].r;
            }
        }
        evaluate(toCartesian(spherical), frame);
        out.names.push_back(spec.name);
        const Similarity& sim = character_->headToMesh;
        const double midX = 0.5 * (character_->landmarks.mouthCornerLeft.x +
                                   character_->landmarks.mouthCornerRight.x);
        const double ramp = 0.25 * glm::length(character_->landmarks.mouthCornerLeft -
                                               character_->landmarks.mouthCornerRight);
        for (std::size_t pi = 0; pi < parts_.size(); ++pi) {
            std::vector<glm::vec3> deltas = std::move(frame[pi]);
            const glm::mat3& A = parts_[pi].toAccessor;
            const auto& positions = *parts_[pi].positions;
            for (std::size_t v = 0; v < deltas.size(); ++v) {
                glm::vec3& d = deltas[v];
                if (d == glm::vec3(0.0f)) continue;
                if (spec.side != TargetSide::Both) {
                    // The head's own left is +x of the head frame.
                    const double x = sim.toHead(glm::dvec3(positions[v])).x -
                                     sim.toHead(glm::dvec3(midX, 0, 0)).x;
                    const double left = smoothstep(-ramp / sim.scale, ramp / sim.scale, x);
                    d *= float(spec.side == TargetSide::Left ? left : 1 - left);
                }
                d = A * d + glm::vec3(0.0f);
            }
            out.primitives[pi].deltas.push_back(std::move(deltas));
        }
    }
    return out;
}

}  // namespace articula::character
