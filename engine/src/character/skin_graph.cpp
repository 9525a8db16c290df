#include "skin_graph.hpp"

#include <cstring>
#include <functional>
#include <glm/geometric.hpp>
#include <queue>
#include <unordered_map>

namespace articula::character {
namespace {

struct Key {
    float x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct KeyHash {
    std::size_t operator()(const Key& k) const {
        std::uint32_t b[3];
        std::memcpy(b, &k, sizeof b);
        return (std::size_t(b[0]) * 73856093u) ^ (std::size_t(b[1]) * 19349663u) ^
               (std::size_t(b[2]) * 83492791u);
    }
};

}  // namespace

SkinGraph::SkinGraph(const CharacterMesh& mesh) {
    std::unordered_map<Key, std::size_t, KeyHash> weld;
    for (const auto& p : mesh.primitives) {
        auto& id = ids_.emplace_back();
        if (p.role != PartRole::Skin) continue;
        id.resize(p.positions.size());
        for (std::size_t k = 0; k < p.positions.size(); ++k) {
            const auto& v = p.positions[k];
            const Key key{v.x + 0.0f, v.y + 0.0f, v.z + 0.0f};
            auto [it, inserted] = weld.emplace(key, points_.size());
            if (inserted) {
                points_.push_back(glm::dvec3(v));
                next_.emplace_back();
            }
            id[k] = it->second;
        }
        for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3)
            for (int e = 0; e < 3; ++e) {
                const std::size_t a = id[p.triangles[t + e]], b = id[p.triangles[t + (e + 1) % 3]];
                if (a != b) {
                    next_[a].push_back(b);
                    next_[b].push_back(a);
                }
            }
    }
}

std::vector<int> SkinGraph::nearestSeed(const std::vector<std::size_t>& seeds,
                                        const std::vector<char>& allowed) const {
    std::vector<double> dist(points_.size(), 1e300);
    std::vector<int> label(points_.size(), -1);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
    for (std::size_t s = 0; s < seeds.size(); ++s) {
        dist[seeds[s]] = 0;
        label[seeds[s]] = int(s);
        q.push({0, seeds[s]});
    }
    while (!q.empty()) {
        auto [d, v] = q.top();
        q.pop();
        if (d > dist[v]) continue;
        for (std::size_t w : next_[v]) {
            if (!allowed[w]) continue;
            const double nd = d + glm::length(points_[w] - points_[v]);
            if (nd < dist[w]) {
                dist[w] = nd;
                label[w] = label[v];
                q.push({nd, w});
            }
        }
    }
    return label;
}

std::size_t SkinGraph::nearest(const glm::dvec3& p) const {
    std::size_t best = 0;
    double bestD = 1e300;
    for (std::size_t k = 0; k < points_.size(); ++k) {
        const glm::dvec3 d = points_[k] - p;
        const double dd = glm::dot(d, d);
        if (dd < bestD) bestD = dd, best = k;
    }
    return best;
}

double SkinGraph::shortestPath(std::size_t a, std::size_t b, double limit) const {
    if (points_.empty()) return limit;
    std::vector<double> dist(points_.size(), limit);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
    dist[a] = 0;
    q.push({0, a});
    while (!q.empty()) {
        auto [d, v] = q.top();
        q.pop();
        if (v == b) return d;
        if (d > dist[v]) continue;
        for (std::size_t w : next_[v]) {
            const double nd = d + glm::length(points_[w] - points_[v]);
            if (nd < dist[w]) {
                dist[w] = nd;
                q.push({nd, w});
            }
        }
    }
    return limit;
}

}  // namespace articula::character
