#pragma once
// The character's mesh from any file articula reads: glTF / GLB / VRM (gltf_mesh.hpp) or
// OBJ / FBX / DAE (assimp_mesh.hpp), chosen by extension. Roles are left Other.
#include <string>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

// Throws CharacterError naming the file and the place (an unknown extension included).
CharacterMesh readCharacterMeshFile(const std::string& path);

}  // namespace articula::character
