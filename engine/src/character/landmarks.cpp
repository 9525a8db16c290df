// Landmarks from a front depth map of the head (docs/CHARACTER.md, "Landmarks"): the head is
// the skin above the neck (the narrowest slice under the skull); the nose tip its most forward
// point; down the midline the profile rises and falls over the upper lip, the lip seam, the
// lower lip and the chin; the seam is followed sideways while the crease (or the opening)
// between the lips lasts, and its ends are the mouth corners; the eyes are where the eye
// parts (or holes in the skin) show through above the nose.
#include "articula/character/landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <queue>
#include <sstream>

#include "depth_map.hpp"
#include "skin_graph.hpp"

namespace articula::character {
namespace {

struct HeadBox {
    double x0, x1, y0, y1;  // the head above the neck
    glm::dvec3 crown;
};

std::string noFace(const CharacterMesh& mesh, const std::string& why) {
    return mesh.path + ": no face found: " + why +
           " (is the head's skin the right part? name it with --part NAME=skin, or give the "
           "landmarks with "
           "--landmarks FILE)";
}

HeadBox findHead(const CharacterMesh& mesh) {
    double ymin = 1e300, ymax = -1e300;
    std::size_t count = 0;
    glm::dvec3 crown{0.0};
    for (const auto& p : mesh.primitives) {
        if (p.role != PartRole::Skin) continue;
        for (const auto& v : p.positions) {
            ymin = std::min(ymin, double(v.y));
            if (v.y > ymax) {
                ymax = v.y;
                crown = glm::dvec3(v);
            }
            ++count;
        }
    }
    if (count < 100)
        throw CharacterError(noFace(mesh, "the skin has " + std::to_string(count) + " vertices"));
    constexpr int kBins = 240;
    const double bin = (ymax - ymin) / kBins;
    std::vector<double> lo(kBins, 1e300), hi(kBins, -1e300);
    for (const auto& p : mesh.primitives) {
        if (p.role != PartRole::Skin) continue;
        for (const auto& v : p.positions) {
            const int b = std::clamp(int((ymax - v.y) / bin), 0, kBins - 1);  // 0 at the top
            lo[b] = std::min(lo[b], double(v.x));
            hi[b] = std::max(hi[b], double(v.x));
        }
    }
    // Down from the crown: the skull widens, narrows to the neck, then the shoulders widen.
    double skull = 0.0, narrowest = 1e300;
    int neck = kBins - 1;
    bool narrowing = false;
    for (int b = 0; b < kBins; ++b) {
        const double w = hi[b] - lo[b];
        if (w <= 0) continue;
        if (!narrowing) {
            skull = std::max(skull, w);
            if (w < 0.8 * skull) narrowing = true;
        }
        if (narrowing) {
            if (w < narrowest) {
                narrowest = w;
                neck = b;
            } else if (w > 1.4 * narrowest)
                break;
        }
    }
    HeadBox box{1e300, -1e300, ymax - (neck + 1) * bin, ymax, crown};
    for (int b = 0; b <= neck; ++b)
        if (hi[b] >= lo[b]) {
            box.x0 = std::min(box.x0, lo[b]);
            box.x1 = std::max(box.x1, hi[b]);
        }
    return box;
}

// A column's profile z(row), gaps (no skin) as -inf, smoothed over 3 rows.
std::vector<double> profile(const DepthMap& map, int column) {
    std::vector<double> z(map.height, -1e300);
    for (int r = 0; r < map.height; ++r) {
        double best = -1e300;
        for (int c = std::max(0, column - 1); c <= std::min(map.width - 1, column + 1); ++c)
            best = std::max(best, double(map.skinAt(c, r)));
        z[r] = best;
    }
    return z;
}

struct Extremum {
    int row;
    double z;
    bool max;
};

// Local extrema of z walking down (rows decreasing) from `start` to `end`, with hysteresis delta.
std::vector<Extremum> extremaDown(const std::vector<double>& z, int start, int end, double delta) {
    std::vector<Extremum> out;
    bool seekingMin = true;  // from the nose tip the profile falls first
    int bestRow = start;
    double best = z[start];
    for (int r = start; r >= end; --r) {
        const double v = std::max(z[r], -1e30);
        if (seekingMin) {
            if (v < best)
                best = v, bestRow = r;
            else if (v > best + delta) {
                out.push_back({bestRow, best, false});
                seekingMin = false;
                best = v, bestRow = r;
            }
        } else {
            if (v > best)
                best = v, bestRow = r;
            else if (v < best - delta) {
                out.push_back({bestRow, best, true});
                seekingMin = true;
                best = v, bestRow = r;
            }
        }
    }
    out.push_back({bestRow, best, !seekingMin});
    return out;
}

struct SeamColumn {
    bool found = false;
    int upperRow = 0, lowerRow = 0, minRow = 0;
    double strength = 0;
};

// In column c, the crease or opening between the lips near `around`, within +-reach rows.
SeamColumn seamIn(const DepthMap& map, int c, int around, int reach) {
    SeamColumn s;
    const auto z = profile(map, c);
    int lo = std::max(0, around - reach / 3), hi = std::min(map.height - 1, around + reach / 3);
    int minRow = around;
    for (int r = lo; r <= hi; ++r)
        if (z[r] < z[minRow]) minRow = r;
    double up = -1e300, down = -1e300;
    for (int r = minRow + 1; r <= std::min(map.height - 1, minRow + reach); ++r)
        up = std::max(up, z[r]);
    for (int r = std::max(0, minRow - reach); r < minRow; ++r) down = std::max(down, z[r]);
    const double zmin = std::max(z[minRow], std::min(up, down) - 1e3 * map.pixel);
    s.strength = std::min(up, down) - zmin;
    s.minRow = minRow;
    int u = minRow, d = minRow;
    while (u + 1 < map.height && z[u] < zmin + 0.5 * (up - zmin)) ++u;
    while (d > 0 && z[d] < zmin + 0.5 * (down - zmin)) --d;
    s.upperRow = u;
    s.lowerRow = d;
    s.found = up > -1e299 && down > -1e299;
    return s;
}

glm::dvec3 pointAt(const DepthMap& map, int c, int r) {
    double z = map.skinAt(c, r);
    if (!std::isfinite(z)) z = 0;
    return {map.xOf(c), map.yOf(r), z};
}

}  // namespace

double FaceLandmarks::headHeight() const {
    return crown.y - chin.y;
}

std::array<glm::dvec3*, 11> landmarkPoints(FaceLandmarks& l) {
    return {&l.eyeOuterLeft,
            &l.eyeInnerLeft,
            &l.eyeInnerRight,
            &l.eyeOuterRight,
            &l.mouthCornerLeft,
            &l.mouthCornerRight,
            &l.upperLip,
            &l.lowerLip,
            &l.noseTip,
            &l.chin,
            &l.crown};
}

std::vector<std::pair<std::string, glm::dvec3>> namedLandmarks(const FaceLandmarks& l) {
    return {{"eye_outer_left", l.eyeOuterLeft},
            {"eye_inner_left", l.eyeInnerLeft},
            {"eye_inner_right", l.eyeInnerRight},
            {"eye_outer_right", l.eyeOuterRight},
            {"mouth_corner_left", l.mouthCornerLeft},
            {"mouth_corner_right", l.mouthCornerRight},
            {"upper_lip", l.upperLip},
            {"lower_lip", l.lowerLip},
            {"nose_tip", l.noseTip},
            {"chin", l.chin},
            {"crown", l.crown}};
}

namespace {

// The seam between two corners, found on the depth map (used by both the automatic search and
// a landmarks file, whose corners and lips fix where to look).
void traceSeam(const DepthMap& map, FaceLandmarks& l) {
    const int c0 = map.column(l.mouthCornerRight.x), c1 = map.column(l.mouthCornerLeft.x);
    const int reach = std::max(3, int(std::abs(l.upperLip.y - l.lowerLip.y) / map.pixel));
    l.seamUpper.clear();
    l.seamLower.clear();
    constexpr int kSamples = 21;
    int around = map.row(0.5 * (l.upperLip.y + l.lowerLip.y));
    for (int k = 0; k < kSamples; ++k) {
        const double t = double(k) / (kSamples - 1);
        // Seam row near the corners lies between the corners' heights.
        const double cornerY =
            l.mouthCornerRight.y + t * (l.mouthCornerLeft.y - l.mouthCornerRight.y);
        const int c = std::clamp(int(std::lround(c0 + t * (c1 - c0))), 0, map.width - 1);
        const double edge = std::min(t, 1 - t) * 2;  // 0 at the corners, 1 at the middle
        const int guess = int(std::lround(edge * around + (1 - edge) * map.row(cornerY)));
        if (k == 0 || k == kSamples - 1) {
            const glm::dvec3 corner = k == 0 ? l.mouthCornerRight : l.mouthCornerLeft;
            l.seamUpper.push_back(corner);
            l.seamLower.push_back(corner);
            continue;
        }
        const SeamColumn s = seamIn(map, c, guess, std::max(2, int(reach * (0.4 + 0.6 * edge))));
        // Lips that touch show a shallow crease: both edges are its bottom. An open mouth
        // shows a deep opening (the view goes into the mouth): the edges are where the lips
        // turn in.
        const double mouthWidth = glm::length(l.mouthCornerLeft - l.mouthCornerRight);
        const bool touching = s.found && s.strength < 0.15 * mouthWidth;
        const int upperRow = !s.found ? guess : touching ? s.minRow : s.upperRow;
        const int lowerRow = !s.found ? guess : touching ? s.minRow : s.lowerRow;
        l.seamUpper.push_back(pointAt(map, c, upperRow));
        l.seamLower.push_back(pointAt(map, c, lowerRow));
    }
}

DepthMap headMap(const CharacterMesh& mesh, const HeadBox& box) {
    const double width = box.x1 - box.x0;
    const double pixel = width / 320.0;
    return renderDepthMap(mesh, box.x0 - 2 * pixel, box.x1 + 2 * pixel, box.y0, box.y1 + 2 * pixel,
                          pixel);
}

}  // namespace

FaceLandmarks findLandmarks(const CharacterMesh& mesh) {
    const HeadBox box = findHead(mesh);
    const DepthMap map = headMap(mesh, box);
    const double width = box.x1 - box.x0;
    FaceLandmarks l;
    l.crown = box.crown;
    // Nose tip: the most forward skin point of the head's middle half.
    int nc = -1, nr = -1;
    for (int r = map.height / 8; r < map.height * 7 / 8; ++r)
        for (int c = map.width / 4; c < map.width * 3 / 4; ++c)
            if (nc < 0 || map.skinAt(c, r) > map.skinAt(nc, nr)) nc = c, nr = r;
    if (nc < 0 || !std::isfinite(map.skinAt(nc, nr)))
        throw CharacterError(noFace(mesh, "no skin in front of the head"));
    l.noseTip = pointAt(map, nc, nr);
    // Down the midline: subnasale, upper lip, seam, lower lip, sulcus, chin.
    const auto z = profile(map, nc);
    const auto ext = extremaDown(z, nr, 0, 0.004 * width);
    std::vector<Extremum> maxima, minima;
    for (const auto& e : ext) (e.max ? maxima : minima).push_back(e);
    if (maxima.size() < 2 || minima.size() < 2)
        throw CharacterError(noFace(mesh, "the profile under the nose shows no lips"));
    const Extremum upper = maxima[0], lower = maxima[1];
    int seamRow = minima[1].row;
    l.upperLip = pointAt(map, nc, upper.row);
    l.lowerLip = pointAt(map, nc, lower.row);
    // Chin: the next rise below the lower lip, else the most forward point of the jaw's front.
    if (maxima.size() >= 3 && (lower.row - maxima[2].row) * map.pixel < 0.25 * width)
        l.chin = pointAt(map, nc, maxima[2].row);
    else {
        const int r = std::max(0, lower.row - int(0.12 * width / map.pixel));
        l.chin = pointAt(map, nc, r);
    }
    // The seam sideways from the midline until the crease or opening fades.
    const SeamColumn mid = seamIn(map, nc, seamRow, upper.row - lower.row);
    if (!mid.found || mid.strength < 0.002 * width)
        throw CharacterError(noFace(mesh, "no crease or opening between the lips"));
    const double threshold = std::min(0.25 * mid.strength, 0.008 * width);
    int corner[2] = {nc, nc};
    int cornerRow[2] = {mid.minRow, mid.minRow};
    for (int side = 0; side < 2; ++side) {
        const int step = side == 0 ? 1 : -1;
        int row = mid.minRow, weak = 0;
        // The crease fades towards the corner with noise: it ends after three weak columns.
        for (int c = nc + step;
             c > 0 && c < map.width - 1 && std::abs(c - nc) * map.pixel < 0.35 * width; c += step) {
            const SeamColumn s = seamIn(map, c, row, upper.row - lower.row);
            if (!s.found || s.strength < threshold) {
                if (++weak >= 3) break;
                continue;
            }
            weak = 0;
            row = s.minRow;
            corner[side] = c;
            cornerRow[side] = row;
        }
    }
    if ((corner[0] - corner[1]) * map.pixel < 0.08 * width)
        throw CharacterError(noFace(mesh, "the lip seam is too short to be a mouth"));
    l.mouthCornerLeft = pointAt(map, corner[0], cornerRow[0]);
    l.mouthCornerRight = pointAt(map, corner[1], cornerRow[1]);
    traceSeam(map, l);
    // Eyes: pixels above the nose where the eyes show in front of the skin (or the skin has a
    // hole), grouped; the largest group on each side.
    const int eyeTop = std::min(map.height - 1, nr + int(0.45 * width / map.pixel));
    std::vector<int> label(std::size_t(map.width) * map.height, 0);
    auto isEye = [&](int c, int r) {
        const float s = map.skinAt(c, r), e = map.eyesAt(c, r);
        return (std::isfinite(e) && e >= s) ||
               (!std::isfinite(s) && std::abs(c - nc) * map.pixel < 0.3 * width);
    };
    struct Group {
        int size = 0, cmin = 1 << 30, cmax = -1;
        long long rsum = 0;
        int rmin = 0, rmax = 0;
    };
    std::vector<Group> groups(1);
    for (int r = nr + 1; r <= eyeTop; ++r)
        for (int c = 0; c < map.width; ++c) {
            if (label[std::size_t(r) * map.width + c] || !isEye(c, r)) continue;
            const int id = int(groups.size());
            groups.emplace_back();
            std::queue<std::pair<int, int>> q;
            q.push({c, r});
            label[std::size_t(r) * map.width + c] = id;
            while (!q.empty()) {
                auto [x, y] = q.front();
                q.pop();
                Group& g = groups[id];
                ++g.size;
                if (x < g.cmin) g.cmin = x, g.rmin = y;
                if (x > g.cmax) g.cmax = x, g.rmax = y;
                g.rsum += y;
                const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
                for (int k = 0; k < 4; ++k)
                    if (nx[k] >= 0 && nx[k] < map.width && ny[k] > nr && ny[k] <= eyeTop &&
                        !label[std::size_t(ny[k]) * map.width + nx[k]] && isEye(nx[k], ny[k])) {
                        label[std::size_t(ny[k]) * map.width + nx[k]] = id;
                        q.push({nx[k], ny[k]});
                    }
            }
        }
    int best[2] = {0, 0};
    for (int g = 1; g < int(groups.size()); ++g) {
        const Group& G = groups[g];
        if (G.cmin <= 1 || G.cmax >= map.width - 2) continue;  // the background around the head
        const int side = (G.cmin + G.cmax) / 2 > nc ? 0 : 1;
        if (G.size > groups[best[side]].size) best[side] = g;
    }
    if (!best[0] || !best[1]) throw CharacterError(noFace(mesh, "no eyes above the nose"));
    // Corners on the skin around the opening (the eyelids' meeting points).
    auto skinNear = [&](int c, int r, int step) {
        for (int k = 0; k < 20; ++k, c += step)
            if (c >= 0 && c < map.width && std::isfinite(map.skinAt(c, r)) && !isEye(c, r))
                return pointAt(map, c, r);
        return pointAt(map, std::clamp(c, 0, map.width - 1), r);
    };
    const Group& L = groups[best[0]];
    const Group& R = groups[best[1]];
    l.eyeInnerLeft = skinNear(L.cmin, L.rmin, -1);
    l.eyeOuterLeft = skinNear(L.cmax, L.rmax, +1);
    l.eyeInnerRight = skinNear(R.cmax, R.rmax, +1);
    l.eyeOuterRight = skinNear(R.cmin, R.rmin, -1);
    if (l.headHeight() <= 0) throw CharacterError(noFace(mesh, "the chin is above the crown"));
    return l;
}

void retraceSeam(const CharacterMesh& mesh, FaceLandmarks& l) {
    const HeadBox box = findHead(mesh);
    traceSeam(headMap(mesh, box), l);
}

bool mouthSealed(const CharacterMesh& mesh, const FaceLandmarks& l) {
    // An open mouth (even with the lips touching) has two lips joined only around the corners:
    // the shortest path on the skin from the upper lip's middle to the lower lip's is at least
    // about the mouth's width. A sealed mouth joins them straight across the seam.
    const SkinGraph graph(mesh);
    const std::size_t mid = l.seamUpper.size() / 2;
    const glm::dvec3 up = l.seamUpper[mid] + 0.3 * (l.upperLip - l.seamUpper[mid]);
    const glm::dvec3 down = l.seamLower[mid] + 0.3 * (l.lowerLip - l.seamLower[mid]);
    const double width = glm::length(l.mouthCornerLeft - l.mouthCornerRight);
    const double path = graph.shortestPath(graph.nearest(up), graph.nearest(down), 3.0 * width);
    return path < 0.6 * width;
}

FaceLandmarks readLandmarksFile(const std::string& path, const CharacterMesh& mesh,
                                const FaceLandmarks* found) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) throw CharacterError(path + ": cannot read the landmarks file: " + ec.message());
    if (bytes > (1u << 20))
        throw CharacterError(path + ": larger than 1 MiB: not a landmarks file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CharacterError(path + ": cannot open the landmarks file");
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::parse_error& e) {
        throw CharacterError(path + ": byte " + std::to_string(e.byte) + ": not JSON: " + e.what());
    }
    if (!doc.is_object())
        throw CharacterError(path + ": must be a JSON object of landmark names to [x, y, z]");
    FaceLandmarks l = found ? *found : FaceLandmarks{};
    auto names = namedLandmarks(l);
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        const bool known =
            std::any_of(names.begin(), names.end(), [&](auto& n) { return n.first == it.key(); });
        if (!known) throw CharacterError(path + ": /" + it.key() + ": unknown landmark");
    }
    const std::array<glm::dvec3*, 11> slots = landmarkPoints(l);
    for (std::size_t k = 0; k < names.size(); ++k) {
        const std::string& name = names[k].first;
        if (!doc.contains(name)) {
            if (!found)
                throw CharacterError(path + ": /" + name +
                                     ": missing (no face was found to take it from)");
            continue;
        }
        const auto& v = doc[name];
        if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() ||
            !v[2].is_number())
            throw CharacterError(path + ": /" + name + ": must be [x, y, z] (three numbers)");
        const glm::dvec3 p{v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw CharacterError(path + ": /" + name + ": must be finite");
        *slots[k] = p;
    }
    if (l.headHeight() <= 0) throw CharacterError(path + ": /crown: must be above /chin");
    if (l.mouthCornerLeft.x <= l.mouthCornerRight.x)
        throw CharacterError(path +
                             ": /mouth_corner_left: must lie at larger x than /mouth_corner_right "
                             "(the head's own left is +x)");
    // The seam between the given corners, on the mesh.
    const HeadBox box = findHead(mesh);
    const DepthMap map = headMap(mesh, box);
    traceSeam(map, l);
    return l;
}

}  // namespace articula::character
