// Assimp is asked for triangles with the node transforms applied; every number it gives is
// checked (finite positions, indices inside the mesh) before it is kept.
#include "articula/character/assimp_mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace articula::character {
namespace {

bool hasExtension(const std::string& path, const char* wanted) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == wanted;
}

// An OBJ's vertices and faces checked line by line before Assimp reads it, so what is wrong
// is said at its line and column: Assimp says only "vertex index out of range", or drops a
// NaN into a vertex it has renumbered. Positions must be finite floats; a face's vertex
// indices (1-based, negative counting back from the last vertex so far) must name a vertex
// of the file; at least one face must have three vertices.
void checkObj(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CharacterError(path + ": cannot read");
    std::string line;
    std::size_t vertices = 0;
    while (std::getline(in, line))
        if (line.size() > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) ++vertices;
    in.clear();
    in.seekg(0);
    std::size_t number = 0, seen = 0, faces = 0;
    const auto where = [&](std::size_t column) {
        return path + ":" + std::to_string(number) + ":" + std::to_string(column) + ": ";
    };
    while (std::getline(in, line)) {
        ++number;
        if (line.size() < 2 || (line[1] != ' ' && line[1] != '\t')) continue;
        if (line[0] == 'v') {
            ++seen;
            const char* at = line.c_str() + 1;
            for (int c = 0; c < 3; ++c) {
                while (*at == ' ' || *at == '\t') ++at;
                const std::size_t column = std::size_t(at - line.c_str()) + 1;
                char* end = nullptr;
                const double x = std::strtod(at, &end);
                if (end == at)
                    throw CharacterError(where(column) + "vertex " + std::to_string(seen) +
                                         " has fewer than 3 coordinates");
                if (!std::isfinite(x) || !std::isfinite(float(x)))
                    throw CharacterError(where(column) + "vertex " + std::to_string(seen) +
                                         " is not a finite position");
                at = end;
            }
        } else if (line[0] == 'f') {
            std::size_t corners = 0;
            const char* at = line.c_str() + 1;
            for (;;) {
                while (*at == ' ' || *at == '\t' || *at == '\r') ++at;
                if (*at == '\0' || *at == '#') break;
                const std::size_t column = std::size_t(at - line.c_str()) + 1;
                char* end = nullptr;
                const long long k = std::strtoll(at, &end, 10);
                if (end == at)
                    throw CharacterError(where(column) + "a face's vertex is not a number");
                const long long resolved = k < 0 ? static_cast<long long>(seen) + k + 1 : k;
                if (k == 0 || resolved < 1 || resolved > static_cast<long long>(vertices))
                    throw CharacterError(where(column) + "a face names vertex " +
                                         std::to_string(k) + " of " + std::to_string(vertices));
                ++corners;
                at = end;
                while (*at && *at != ' ' && *at != '\t' && *at != '\r') ++at;  // /vt/vn
            }
            if (corners >= 3) ++faces;
        }
    }
    if (faces == 0)
        throw CharacterError(path + ": no triangles: no face (f line) of three or more vertices");
}

}  // namespace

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
    if (hasExtension(path, ".obj")) checkObj(path);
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
