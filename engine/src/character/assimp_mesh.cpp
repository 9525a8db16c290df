// Assimp is asked for triangles with the node transforms applied; every number it gives is
// checked (finite positions, indices inside the mesh) before it is kept.
#include "articula/character/assimp_mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace articula::character {

bool isAssimpMeshPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".obj" || ext == ".fbx" || ext == ".dae";
}

CharacterMesh readAssimpMesh(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw CharacterError(path + ": no such file (or not a regular file)");
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) throw CharacterError(path + ": cannot read: " + ec.message());
    if (bytes > kMaxMeshFileBytes)
        throw CharacterError(path + ": " + std::to_string(bytes) + " bytes: larger than the " +
                             std::to_string(kMaxMeshFileBytes) + " a mesh may have");
    Assimp::Importer importer;
    // Lines and points are dropped; only triangles matter here.
    importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                                aiPrimitiveType_LINE | aiPrimitiveType_POINT);
    const aiScene* scene =
        importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                    aiProcess_PreTransformVertices | aiProcess_SortByPType);
    if (!scene || !scene->mRootNode)
        throw CharacterError(path + ": cannot read the mesh: " + importer.GetErrorString());
    CharacterMesh mesh;
    mesh.path = path;
    std::size_t total = 0;
    for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
        const aiMesh* in = scene->mMeshes[m];
        if (!(in->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        total += in->mNumVertices;
        if (total > kMaxCharacterVertices)
            throw CharacterError(path + ": more than " + std::to_string(kMaxCharacterVertices) +
                                 " vertices");
        CharacterPrimitive p;
        p.mesh = static_cast<int>(m);
        p.primitive = 0;
        p.name = in->mName.C_Str();
        if (in->mMaterialIndex < scene->mNumMaterials) {
            aiString name;
            if (scene->mMaterials[in->mMaterialIndex]->Get(AI_MATKEY_NAME, name) == AI_SUCCESS)
                p.material = name.C_Str();
        }
        p.positions.resize(in->mNumVertices);
        for (unsigned k = 0; k < in->mNumVertices; ++k) {
            const aiVector3D& v = in->mVertices[k];
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                throw CharacterError(path + ": mesh " + std::to_string(m) + " (" + p.name +
                                     "): vertex " + std::to_string(k) +
                                     " is not a finite position");
            p.positions[k] = {v.x, v.y, v.z};
        }
        p.materialIndex = int(in->mMaterialIndex);
        if (in->mTextureCoords[0]) {
            p.uv.resize(in->mNumVertices);
            for (unsigned k = 0; k < in->mNumVertices; ++k)
                p.uv[k] = {in->mTextureCoords[0][k].x, in->mTextureCoords[0][k].y};
        }
        p.triangles.reserve(std::size_t(in->mNumFaces) * 3);
        for (unsigned f = 0; f < in->mNumFaces; ++f) {
            const aiFace& face = in->mFaces[f];
            if (face.mNumIndices != 3) continue;
            for (int c = 0; c < 3; ++c) {
                if (face.mIndices[c] >= in->mNumVertices)
                    throw CharacterError(path + ": mesh " + std::to_string(m) + ": face " +
                                         std::to_string(f) + " names vertex " +
                                         std::to_string(face.mIndices[c]) + " of " +
                                         std::to_string(in->mNumVertices));
                p.triangles.push_back(face.mIndices[c]);
            }
        }
        if (p.triangles.empty()) continue;
        mesh.primitives.push_back(std::move(p));
    }
    if (mesh.primitives.empty()) throw CharacterError(path + ": no triangles in the mesh");
    return mesh;
}

}  // namespace articula::character
