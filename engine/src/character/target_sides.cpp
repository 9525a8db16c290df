#include "articula/character/target_sides.hpp"

#include <algorithm>
#include <glm/geometric.hpp>

namespace articula::character {

float sideWeight(TargetSide side, const FaceLandmarks& landmarks, const glm::vec3& point) {
    if (side == TargetSide::Both) return 1.0f;
    const glm::dvec3 across = landmarks.mouthCornerLeft - landmarks.mouthCornerRight;
    const double half = 0.5 * glm::length(across);
    if (!(half > 0.0)) return side == TargetSide::Left ? 1.0f : 0.0f;
    const glm::dvec3 mid = 0.5 * (landmarks.mouthCornerLeft + landmarks.mouthCornerRight);
    const double s = glm::dot(glm::dvec3(point) - mid, across / (2.0 * half)) / half;
    const double x = std::clamp((s + 0.2) / 0.4, 0.0, 1.0);
    const double left = x * x * (3.0 - 2.0 * x);
    return float(side == TargetSide::Left ? left : 1.0 - left);
}

void applyTargetSides(MorphTargets& targets, const std::vector<TargetRecipe>& recipes,
                      const CharacterMesh& mesh, const FaceLandmarks& landmarks) {
    if (recipes.size() != targets.names.size())
        throw CharacterError("one-sided targets: " + std::to_string(recipes.size()) +
                             " recipes for " + std::to_string(targets.names.size()) + " targets");
    for (PrimitiveTargets& p : targets.primitives) {
        const CharacterPrimitive* source = nullptr;
        for (const CharacterPrimitive& c : mesh.primitives)
            if (c.mesh == p.mesh && c.primitive == p.primitive) source = &c;
        if (!source)
            throw CharacterError("one-sided targets: no mesh " + std::to_string(p.mesh) +
                                 " primitive " + std::to_string(p.primitive) + " in " + mesh.path);
        for (std::size_t t = 0; t < recipes.size() && t < p.deltas.size(); ++t) {
            if (recipes[t].side == TargetSide::Both) continue;
            std::vector<glm::vec3>& d = p.deltas[t];
            for (std::size_t v = 0; v < d.size() && v < source->positions.size(); ++v)
                if (d[v] != glm::vec3(0.0f))
                    d[v] *= sideWeight(recipes[t].side, landmarks, source->positions[v]);
        }
    }
}

}  // namespace articula::character
