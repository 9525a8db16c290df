#include "articula/character/mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "articula/character/assimp_mesh.hpp"
#include "articula/character/gltf_mesh.hpp"

namespace articula::character {

CharacterMesh readCharacterMeshFile(const std::string& path,
                                    const std::function<bool()>& keepGoing) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (isAssimpMeshPath(path)) {
        AssimpReadOptions options;
        options.keepGoing = keepGoing;
        return readAssimpMesh(path, options);
    }
    if (ext == ".glb" || ext == ".gltf" || ext == ".vrm")
        return characterMeshFromGltf(readGltfDocument(path));
    throw CharacterError(path + ": unknown mesh format \"" + ext +
                         "\" (glTF .glb/.gltf/.vrm, or .obj/.fbx/.dae)");
}

}  // namespace articula::character
