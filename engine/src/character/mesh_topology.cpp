#include "mesh_topology.hpp"

#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

namespace articula::character {
namespace {

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
}

struct PositionHash {
    std::size_t operator()(const glm::vec3& v) const {
        std::size_t h = 0;
        for (int c = 0; c < 3; ++c) {
            float f = v[c] == 0.0f ? 0.0f : v[c];
            std::uint32_t bits;
            static_assert(sizeof bits == sizeof f);
            std::memcpy(&bits, &f, sizeof bits);
            h = h * 1000003u ^ bits;
        }
        return h;
    }
};

}  // namespace

std::vector<Piece> connectedPieces(const CharacterPrimitive& p) {
    const std::size_t n = p.positions.size();
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    auto unite = [&](std::uint32_t a, std::uint32_t b) {
        parent[findRoot(parent, a)] = findRoot(parent, b);
    };
    for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3) {
        unite(p.triangles[t], p.triangles[t + 1]);
        unite(p.triangles[t], p.triangles[t + 2]);
    }
    std::unordered_map<glm::vec3, std::uint32_t, PositionHash> first;
    for (std::uint32_t k = 0; k < n; ++k) {
        auto [it, inserted] = first.emplace(p.positions[k], k);
        if (!inserted) unite(k, it->second);
    }
    std::unordered_map<std::uint32_t, std::size_t> index;
    std::vector<Piece> pieces;
    for (std::uint32_t k = 0; k < n; ++k) {
        const auto r = findRoot(parent, k);
        auto [it, inserted] = index.emplace(r, pieces.size());
        if (inserted) pieces.emplace_back();
        pieces[it->second].vertices.push_back(k);
        pieces[it->second].centroid += glm::dvec3(p.positions[k]);
    }
    for (auto& piece : pieces) piece.centroid /= double(piece.vertices.size());
    return pieces;
}

}  // namespace articula::character
