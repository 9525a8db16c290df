#include "depth_map.hpp"

#include <algorithm>
#include <cmath>

namespace articula::character {
namespace {

void rasterize(DepthMap& map, std::vector<float>& buffer, const glm::vec3& a, const glm::vec3& b,
               const glm::vec3& c) {
    const auto px = [&](const glm::vec3& p) { return (p.x - map.x0) / map.pixel - 0.5; };
    const auto py = [&](const glm::vec3& p) { return (p.y - map.y0) / map.pixel - 0.5; };
    const double ax = px(a), ay = py(a), bx = px(b), by = py(b), cx = px(c), cy = py(c);
    const double area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    if (std::abs(area) < 1e-12) return;
    const int c0 = std::max(0, int(std::ceil(std::min({ax, bx, cx}))));
    const int c1 = std::min(map.width - 1, int(std::floor(std::max({ax, bx, cx}))));
    const int r0 = std::max(0, int(std::ceil(std::min({ay, by, cy}))));
    const int r1 = std::min(map.height - 1, int(std::floor(std::max({ay, by, cy}))));
    for (int r = r0; r <= r1; ++r)
        for (int col = c0; col <= c1; ++col) {
            const double w0 = ((bx - col) * (cy - r) - (cx - col) * (by - r)) / area;
            const double w1 = ((cx - col) * (ay - r) - (ax - col) * (cy - r)) / area;
            const double w2 = 1.0 - w0 - w1;
            if (w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9) continue;
            const float z = float(w0 * a.z + w1 * b.z + w2 * c.z);
            float& cell = buffer[std::size_t(r) * map.width + col];
            cell = std::max(cell, z);
        }
}

}  // namespace

DepthMap renderDepthMap(const CharacterMesh& mesh, double x0, double x1, double y0, double y1,
                        double pixel) {
    DepthMap map;
    map.x0 = x0;
    map.y0 = y0;
    map.pixel = pixel;
    map.width = std::max(1, int(std::ceil((x1 - x0) / pixel)));
    map.height = std::max(1, int(std::ceil((y1 - y0) / pixel)));
    map.skin.assign(std::size_t(map.width) * map.height, DepthMap::kEmpty);
    map.eyes = map.skin;
    for (const auto& p : mesh.primitives) {
        if (p.role != PartRole::Skin && p.role != PartRole::Eyes) continue;
        auto& buffer = p.role == PartRole::Skin ? map.skin : map.eyes;
        for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3) {
            const auto& a = p.positions[p.triangles[t]];
            const auto& b = p.positions[p.triangles[t + 1]];
            const auto& c = p.positions[p.triangles[t + 2]];
            if (std::max({a.y, b.y, c.y}) < y0 || std::min({a.y, b.y, c.y}) > y1) continue;
            rasterize(map, buffer, a, b, c);
        }
    }
    return map;
}

}  // namespace articula::character
