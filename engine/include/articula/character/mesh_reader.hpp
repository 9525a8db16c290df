#pragma once
// The character's mesh from any file articula reads: glTF / GLB / VRM (gltf_mesh.hpp) or
// OBJ / FBX / DAE (assimp_mesh.hpp), chosen by extension. Roles are left Other.
#include <functional>
#include <string>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

// Throws CharacterError naming the file and the place (an unknown extension included).
// `keepGoing` (may be empty) is asked while Assimp reads in its child process: false stops it
// and throws AssimpReadCancelled (assimp_mesh.hpp).
CharacterMesh readCharacterMeshFile(const std::string& path,
                                    const std::function<bool()>& keepGoing = {});

}  // namespace articula::character
