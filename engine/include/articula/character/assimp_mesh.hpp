#pragma once
// OBJ, FBX and DAE characters through Debian's Assimp: every triangle mesh of the scene with
// the node transforms applied (Assimp's PreTransformVertices), one CharacterPrimitive per
// Assimp mesh (mesh = its index, primitive = 0), roles left Other (parts.hpp sets them).
#include <string>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

// Files larger than this are refused before Assimp sees them; meshes with more vertices
// (in all) than kMaxCharacterVertices too.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 512u * 1024u * 1024u;
inline constexpr std::size_t kMaxCharacterVertices = 4u * 1024u * 1024u;

// Throws CharacterError "<path>: <Assimp's reason>" (missing, unreadable, not a mesh, no
// triangles, NaN positions, too large).
CharacterMesh readAssimpMesh(const std::string& path);

// True for the extensions this reader takes: .obj .fbx .dae (any case).
bool isAssimpMeshPath(const std::string& path);

}  // namespace articula::character
