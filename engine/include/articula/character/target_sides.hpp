#pragma once
// One-sided targets (the ARKit shapes mouthSmile_L, mouthPress_R, ...: viseme_sets.hpp's
// TargetSide): the deformer moves both halves of the mouth (the library's right muscles mirror
// the left ones), so the half that must stay is faded out here, across the face's midline.
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/character/viseme_sets.hpp"

namespace articula::character {

// The weight of a fit-space point for `side`: with s the signed distance from the midline
// plane (through the mouth corners' midpoint, normal along right -> left corner) in units of
// half the mouth's width, Left is smoothstep(-0.2, 0.2, s), Right 1 minus that, Both 1.
// Exactly 0 and 1 beyond a tenth of the mouth's width from the midline.
float sideWeight(TargetSide side, const FaceLandmarks& landmarks, const glm::vec3& point);

// Multiplies the deltas of every one-sided target (recipes[t].side, t in targets.names order)
// by sideWeight at the vertex's fit-space position (mesh's primitive of the same mesh and
// primitive index). Throws CharacterError when recipes and targets do not match.
void applyTargetSides(MorphTargets& targets, const std::vector<TargetRecipe>& recipes,
                      const CharacterMesh& mesh, const FaceLandmarks& landmarks);

}  // namespace articula::character
