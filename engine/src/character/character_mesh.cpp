#include "articula/character/character_mesh.hpp"

namespace articula::character {

std::string_view partRoleName(PartRole role) {
    switch (role) {
        case PartRole::Skin:
            return "skin";
        case PartRole::Eyes:
            return "eyes";
        case PartRole::UpperTeeth:
            return "upper_teeth";
        case PartRole::LowerTeeth:
            return "lower_teeth";
        case PartRole::Other:
            break;
    }
    return "other";
}

std::optional<PartRole> parsePartRole(std::string_view name) {
    if (name == "skin") return PartRole::Skin;
    if (name == "eyes") return PartRole::Eyes;
    if (name == "upper_teeth" || name == "teeth_up") return PartRole::UpperTeeth;
    if (name == "lower_teeth" || name == "teeth_down" || name == "tongue")
        return PartRole::LowerTeeth;
    if (name == "other") return PartRole::Other;
    return std::nullopt;
}

std::size_t CharacterMesh::vertexCount() const {
    std::size_t n = 0;
    for (const auto& p : primitives) n += p.positions.size();
    return n;
}

}  // namespace articula::character
