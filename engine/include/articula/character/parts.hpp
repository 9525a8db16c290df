#pragma once
// Which part of the character each primitive is (docs/CHARACTER.md, "Parts"): by name and
// material first, then by connectivity and position (the largest open surface around the
// face is the skin; teeth above or below the mouth corners).
#include <string>
#include <utility>
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/character/landmarks.hpp"

namespace articula::character {

// A user's --part NAME=ROLE: NAME matches a primitive's name or material exactly.
struct PartOverride {
    std::string name;
    PartRole role = PartRole::Other;
};
// Parses "NAME=ROLE"; throws CharacterError "--part NAME=ROLE: ..." when malformed.
PartOverride parsePartOverride(const std::string& text);

// Sets role on every primitive of `mesh` from names and materials (first pass, before the
// landmarks are known). Overrides win; an override that matches nothing throws CharacterError.
void classifyByName(CharacterMesh& mesh, const std::vector<PartOverride>& overrides);

// The second pass, once the mouth is known: teeth, gums and tongue not told apart by name are
// lower_teeth when a piece of them lies below the mouth corners' line (or reaches far below it),
// upper_teeth otherwise; the deformer then moves only what lies below (deformer.hpp). Overrides
// are kept.
void classifyTeeth(CharacterMesh& mesh, const FaceLandmarks& landmarks,
                   const std::vector<PartOverride>& overrides);

}  // namespace articula::character
