// The visemes on the VALID avatar against its artist's own targets (the geometry
// checks), measured at the lips' midline, halfway to the corners, and at the corners:
// - viseme_aa opens the lips 40-160 % as far as the artist's AE_AA;
// - viseme_PP closes them: gap <= 0.5 mm, no lip more than 4 mm through the other;
// - viseme_U pulls each corner inward >= 30 % as far as UW_U, the sides within 1.5 mm;
// - viseme_FF moves the lower lip back; viseme_sil is all zeros;
// - no vertex of the body, hands, eyes or hair moves in any target.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <map>
#include <set>

#include "articula/character/gltf_document.hpp"
#include "articula/character/viseme_sets.hpp"
#include "character_test_heads.hpp"

namespace articula::character {
namespace {

struct Avatar {
    const test::FittedHead* head = nullptr;
    int skin = -1;        // index into mesh.primitives
    int movingSkin = -1;  // index into MorphTargets::primitives
    std::map<std::string, std::vector<glm::vec3>>
        artist;  // target name -> fit-space deltas of the skin
    MorphTargets ours;
};

const Avatar& avatar() {
    static const Avatar a = [] {
        Avatar a;
        a.head = &test::fittedHead(test::validHeadPath());
        const auto& mesh = a.head->fitted.mesh;
        for (std::size_t k = 0; k < mesh.primitives.size(); ++k)
            if (mesh.primitives[k].name == "H_DDS_HighRes") a.skin = int(k);
        const auto& moving = a.head->deformer->movingPrimitives();
        for (std::size_t k = 0; k < moving.size(); ++k)
            if (moving[k] == a.skin) a.movingSkin = int(k);
        // The artist's targets, from the file's own morph targets.
        const GltfDocument doc = readGltfDocument(test::validHeadPath());
        const auto& prim = doc.model.meshes[0].primitives[0];
        const auto& names = doc.json["meshes"][0]["extras"]["targetNames"];
        const glm::mat3 toFit = glm::inverse(mesh.primitives[std::size_t(a.skin)].toAccessor);
        for (std::size_t t = 0; t < prim.targets.size(); ++t) {
            auto d = readVec3Accessor(doc, prim.targets[t].at("POSITION"));
            for (auto& v : d) v = toFit * v;
            a.artist[names[t].get<std::string>()] = std::move(d);
        }
        a.ours = a.head->deformer->targets(
            visemeTargets(a.head->fitted.file.library, VisemeSet::Oculus));
        return a;
    }();
    return a;
}

const std::vector<glm::vec3>& ours(const std::string& name) {
    const Avatar& a = avatar();
    for (std::size_t t = 0; t < a.ours.names.size(); ++t)
        if (a.ours.names[t] == name) return a.ours.primitives[std::size_t(a.movingSkin)].deltas[t];
    throw std::runtime_error("no target " + name);
}

// The lips' contact vertices in a column at x: near the seam, the skin falls into two pieces
// (the mouth is open, even where the lips touch); the upper piece's lowest vertex and the
// lower piece's highest.
struct Contact {
    std::uint32_t upper = 0, lower = 0;
};
Contact contactAt(double x) {
    const Avatar& a = avatar();
    const auto& p = a.head->fitted.mesh.primitives[std::size_t(a.skin)];
    const FaceLandmarks& l = a.head->fitted.file.landmarks;
    const std::size_t k = std::size_t(
        std::lround((x - l.seamUpper.front().x) / (l.seamUpper.back().x - l.seamUpper.front().x) *
                    double(l.seamUpper.size() - 1)));
    const glm::dvec3 s = 0.5 * (l.seamUpper[k] + l.seamLower[k]);
    std::vector<std::uint32_t> near;
    std::map<std::uint32_t, int> slot;
    for (std::uint32_t v = 0; v < p.positions.size(); ++v) {
        const glm::dvec3 q(p.positions[v]);
        if (std::abs(q.x - x) < 0.0015 && std::abs(q.y - s.y) < 0.004 && q.z > s.z - 0.0025) {
            slot[v] = int(near.size());
            near.push_back(v);
        }
    }
    // Pieces of the induced subgraph (edges, and equal positions).
    std::vector<int> piece(near.size());
    for (std::size_t i = 0; i < near.size(); ++i) piece[i] = int(i);
    std::function<int(int)> root = [&](int i) {
        return piece[i] == i ? i : piece[i] = root(piece[i]);
    };
    for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3)
        for (int e = 0; e < 3; ++e) {
            auto ia = slot.find(p.triangles[t + e]), ib = slot.find(p.triangles[t + (e + 1) % 3]);
            if (ia != slot.end() && ib != slot.end()) piece[root(ia->second)] = root(ib->second);
        }
    for (std::size_t i = 0; i < near.size(); ++i)
        for (std::size_t j = i + 1; j < near.size(); ++j)
            if (p.positions[near[i]] == p.positions[near[j]]) piece[root(int(i))] = root(int(j));
    std::map<int, std::pair<double, int>> meanY;
    for (std::size_t i = 0; i < near.size(); ++i) {
        auto& m = meanY[root(int(i))];
        m.first += p.positions[near[i]].y;
        ++m.second;
    }
    EXPECT_GE(meanY.size(), 2u) << "the lips at x = " << x << " are one piece";
    int top = -1, bottom = -1;
    double yTop = -1e9, yBottom = 1e9;
    for (const auto& [r, m] : meanY) {
        if (m.second < 2) continue;
        const double y = m.first / m.second;
        if (y > yTop) yTop = y, top = r;
        if (y < yBottom) yBottom = y, bottom = r;
    }
    Contact c;
    double lowest = 1e9, highest = -1e9;
    for (std::size_t i = 0; i < near.size(); ++i) {
        const double y = p.positions[near[i]].y;
        if (root(int(i)) == top && y < lowest) lowest = y, c.upper = near[i];
        if (root(int(i)) == bottom && y > highest) highest = y, c.lower = near[i];
    }
    return c;
}

double gapAt(const Contact& c, const std::vector<glm::vec3>* deltas) {
    const Avatar& a = avatar();
    const auto& p = a.head->fitted.mesh.primitives[std::size_t(a.skin)].positions;
    glm::vec3 up = p[c.upper], lo = p[c.lower];
    if (deltas) up += (*deltas)[c.upper], lo += (*deltas)[c.lower];
    return double(up.y - lo.y);
}

double midX() {
    const FaceLandmarks& l = avatar().head->fitted.file.landmarks;
    return 0.5 * (l.mouthCornerLeft.x + l.mouthCornerRight.x);
}
double halfWidth() {
    const FaceLandmarks& l = avatar().head->fitted.file.landmarks;
    return 0.5 * (l.mouthCornerLeft.x - l.mouthCornerRight.x);
}

TEST(CharacterGeometry, AtRestTheLipsTouch) {
    // README of the heads: at rest the lips touch (a slight overlap). The contact vertices
    // found here overlap by a little more than its -0.7 mm (they sit further in).
    const double gap = gapAt(contactAt(midX()), nullptr);
    EXPECT_LT(gap, 0.0);
    EXPECT_GT(gap, -0.003);
}

TEST(CharacterGeometry, AaOpensTheLipsLikeTheArtistsAeAa) {
    const Contact mid = contactAt(midX());
    const double artist =
        gapAt(mid, &avatar().artist.at("h_expressions.AE_AA_h")) - gapAt(mid, nullptr);
    const double mine = gapAt(mid, &ours("viseme_aa")) - gapAt(mid, nullptr);
    std::printf("viseme_aa opens the midline %.1f mm, the artist's AE_AA %.1f mm (%.0f %%)\n",
                1000 * mine, 1000 * artist, 100 * mine / artist);
    EXPECT_GT(artist, 0.02);
    EXPECT_GE(mine, 0.4 * artist);
    EXPECT_LE(mine, 1.6 * artist);
}

// At the midline and halfway to each corner (at the corners the lips meet by construction);
// halfway to the left corner the avatar's lips are 1.9 mm apart at rest, so PP must close them.
TEST(CharacterGeometry, PpClosesTheLipsToContact) {
    for (double f : {0.0, -0.5, 0.5}) {
        const Contact c = contactAt(midX() + f * halfWidth());
        const double gap = gapAt(c, &ours("viseme_PP"));
        std::vector<glm::vec3> mpb = avatar().artist.at("h_expressions.MPB_Up_h");
        for (std::size_t v = 0; v < mpb.size(); ++v)
            mpb[v] += avatar().artist.at("h_expressions.MPB_Down_h")[v];
        std::printf(
            "viseme_PP gap at %+.1f of the half-width: %.2f mm (rest %.2f mm, the artist's MPB_Up "
            "+ MPB_Down %.2f mm)\n",
            f, 1000 * gap, 1000 * gapAt(c, nullptr), 1000 * gapAt(c, &mpb));
        EXPECT_LE(gap, 0.0005);
        EXPECT_GE(gap, -0.004);
    }
}

TEST(CharacterGeometry, UPullsEachCornerInward) {
    const Avatar& a = avatar();
    const auto& p = a.head->fitted.mesh.primitives[std::size_t(a.skin)].positions;
    const FaceLandmarks& l = a.head->fitted.file.landmarks;
    auto nearest = [&](const glm::dvec3& q) {
        std::uint32_t best = 0;
        for (std::uint32_t v = 0; v < p.size(); ++v)
            if (glm::length(glm::dvec3(p[v]) - q) < glm::length(glm::dvec3(p[best]) - q)) best = v;
        return best;
    };
    const std::uint32_t left = nearest(l.mouthCornerLeft), right = nearest(l.mouthCornerRight);
    const auto& mine = ours("viseme_U");
    const auto& artist = a.artist.at("h_expressions.UW_U_h");
    const double inL = -mine[left].x, inR = mine[right].x;
    const double artL = -artist[left].x, artR = artist[right].x;
    std::printf("viseme_U pulls the corners in %.1f / %.1f mm, the artist's UW_U %.1f / %.1f mm\n",
                1000 * inL, 1000 * inR, 1000 * artL, 1000 * artR);
    EXPECT_GE(inL, 0.3 * artL);
    EXPECT_GE(inR, 0.3 * artR);
    EXPECT_LE(std::abs(inL - inR), 0.0015);
}

TEST(CharacterGeometry, FfMovesTheLowerLipBack) {
    const Contact c = contactAt(midX());
    const double back = -ours("viseme_FF")[c.lower].z;
    std::printf("viseme_FF moves the lower lip back %.1f mm (the artist's FV %.1f mm)\n",
                1000 * back, -1000 * avatar().artist.at("h_expressions.FV_h")[c.lower].z);
    EXPECT_GT(back, 0.0005);
}

TEST(CharacterGeometry, SilIsAllZerosAndNoBodyEyeOrTeethUpVertexMoves) {
    const Avatar& a = avatar();
    const auto& mesh = a.head->fitted.mesh;
    const auto& moving = a.head->deformer->movingPrimitives();
    std::set<std::string> movingNames;
    for (int m : moving) movingNames.insert(mesh.primitives[std::size_t(m)].name);
    EXPECT_EQ(movingNames, (std::set<std::string>{"H_DDS_HighRes", "h_TeethDown"}));
    const FaceLandmarks& l = a.head->fitted.file.landmarks;
    for (std::size_t t = 0; t < a.ours.names.size(); ++t)
        for (std::size_t k = 0; k < moving.size(); ++k) {
            const auto& p = mesh.primitives[std::size_t(moving[k])];
            const auto& d = a.ours.primitives[k].deltas[t];
            for (std::size_t v = 0; v < d.size(); ++v) {
                if (a.ours.names[t] == "viseme_sil") {
                    ASSERT_EQ(d[v], glm::vec3(0.0f));
                }
                // The body and hands (below the chin), the skull and hair (above the brows).
                const glm::vec3 q = p.positions[v];
                if (q.y < l.chin.y - 0.05 || q.y > l.eyeInnerLeft.y + 0.06 ||
                    std::abs(q.x - midX()) > 0.1) {
                    ASSERT_EQ(d[v], glm::vec3(0.0f))
                        << a.ours.names[t] << " moves " << p.name << " vertex " << v;
                }
            }
        }
}

}  // namespace
}  // namespace articula::character
