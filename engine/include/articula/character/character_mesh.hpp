#pragma once
// The user's character as geometry: its primitives in the fit space, each with a role, and the
// morph targets the deformer makes for them (docs/CHARACTER.md). The contract between the
// character's readers (glTF: gltf_document.hpp; OBJ/FBX/DAE: assimp_mesh.hpp), the fit and the
// exporter (character_export.hpp).
//
// Fit space: the file's world space in its bind pose (node transforms applied, skins in their
// bind pose), in the file's own units; y up is assumed, +z forward is not (the landmarks find
// the face's direction).
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace articula::character {

// A character that cannot be read, classified, fitted or bound: what() names the file and the
// place (line, accessor, part) and says what to do.
struct CharacterError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// "lower teeth + tongue" is LowerTeeth: they move rigidly with the jaw. Skin is fitted and
// bound; Eyes, UpperTeeth and Other never move.
enum class PartRole { Skin, Eyes, UpperTeeth, LowerTeeth, Other };

// "skin", "eyes", "upper_teeth", "lower_teeth", "other".
std::string_view partRoleName(PartRole role);
// Accepts those names (and "teeth_up"/"teeth_down", "tongue" for lower_teeth); nullopt otherwise.
std::optional<PartRole> parsePartRole(std::string_view name);

struct CharacterPrimitive {
    int mesh = -1, primitive = -1;  // glTF indices (for Assimp input: mesh index, 0)
    std::string name, material;
    PartRole role = PartRole::Other;
    std::vector<glm::vec3>
        positions;  // in the fit space (world, bind pose, node transforms applied)
    std::vector<std::uint32_t> triangles;  // 3 per triangle, each < positions.size()
    std::vector<glm::vec2> uv;   // TEXCOORD_0 (glTF) / the first UV set (Assimp), or empty
    int materialIndex = -1;      // the file's material index (glTF /materials/N, Assimp's)
    glm::mat3 toAccessor{1.0f};  // linear map from fit-space deltas to the POSITION
                                 // accessor's own space (inverse node/skin linear
                                 // part, dequantization), so a delta d in fit space
                                 // is toAccessor * d in the file
};

// The whole character: every triangle primitive of the file, in file order.
struct CharacterMesh {
    std::string path;  // as given
    std::vector<CharacterPrimitive> primitives;
    std::size_t vertexCount() const;
};

// The deformer's output: per pose (or weighted pose mix), per primitive, a delta per vertex in
// the POSITION accessor's space, exactly 0.0f where nothing moves (posed minus rest of one
// binding).
struct PrimitiveTargets {
    int mesh = -1, primitive = -1;
    std::vector<std::vector<glm::vec3>> deltas;  // [target][vertex], vertex count of the primitive
};
struct MorphTargets {
    std::vector<std::string> names;            // one per target, final names (e.g. "viseme_PP")
    std::vector<PrimitiveTargets> primitives;  // only primitives that move (skin, lower teeth)
};

}  // namespace articula::character
