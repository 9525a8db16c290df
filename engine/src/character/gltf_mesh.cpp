#include "articula/character/gltf_mesh.hpp"

#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <string>

namespace articula::character {
namespace {

glm::dmat4 localMatrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        glm::dmat4 m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[std::size_t(c * 4 + r)];
        return m;
    }
    glm::dmat4 m(1.0);
    if (n.translation.size() == 3) {
        m[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
    }
    glm::dmat4 r(1.0);
    if (n.rotation.size() == 4)
        r = glm::dmat4(
            glm::mat3_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])));
    glm::dmat4 s(1.0);
    if (n.scale.size() == 3) s[0][0] = n.scale[0], s[1][1] = n.scale[1], s[2][2] = n.scale[2];
    return m * r * s;
}

// Inverse bind matrices (MAT4 floats), checked.
std::vector<glm::dmat4> inverseBinds(const GltfDocument& doc, const tinygltf::Skin& skin,
                                     int skinIndex) {
    std::vector<glm::dmat4> out(skin.joints.size(), glm::dmat4(1.0));
    if (skin.inverseBindMatrices < 0) return out;
    const std::string at =
        doc.path.string() + ": /skins/" + std::to_string(skinIndex) + "/inverseBindMatrices";
    const auto& m = doc.model;
    if (std::size_t(skin.inverseBindMatrices) >= m.accessors.size())
        throw CharacterError(at + ": no such accessor");
    const auto& a = m.accessors[std::size_t(skin.inverseBindMatrices)];
    if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT ||
        a.bufferView < 0 || std::size_t(a.bufferView) >= m.bufferViews.size() ||
        a.count < skin.joints.size())
        throw CharacterError(at + ": must be at least one float MAT4 per joint");
    const auto& v = m.bufferViews[std::size_t(a.bufferView)];
    if (v.buffer < 0 || std::size_t(v.buffer) >= m.buffers.size())
        throw CharacterError(at + ": bad buffer view");
    const auto& b = m.buffers[std::size_t(v.buffer)].data;
    const std::size_t stride = v.byteStride ? v.byteStride : 64;
    const std::size_t begin = v.byteOffset + a.byteOffset;
    if (stride < 64 || begin + stride * (skin.joints.size() - 1) + 64 > b.size() ||
        begin + stride * (skin.joints.size() - 1) + 64 > v.byteOffset + v.byteLength)
        throw CharacterError(at + ": reaches outside its buffer");
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        float f[16];
        std::memcpy(f, b.data() + begin + stride * j, sizeof f);
        for (int k = 0; k < 16; ++k) {
            if (!std::isfinite(f[k]))
                throw CharacterError(at + ": matrix " + std::to_string(j) + " is not finite");
            out[j][k / 4][k % 4] = f[k];
        }
    }
    return out;
}

}  // namespace

CharacterMesh characterMeshFromGltf(const GltfDocument& doc) {
    const auto& model = doc.model;
    const std::string file = doc.path.string();
    // Global transforms of every node reachable from the scene (all roots when no scene).
    std::vector<glm::dmat4> global(model.nodes.size(), glm::dmat4(1.0));
    std::vector<char> placed(model.nodes.size(), 0);
    std::vector<int> parent(model.nodes.size(), -1);
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
        for (int c : model.nodes[n].children)
            if (c >= 0 && std::size_t(c) < model.nodes.size()) parent[std::size_t(c)] = int(n);
    std::vector<int> order;  // depth first from the roots
    std::vector<int> stack;
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
        if (parent[n] < 0) stack.push_back(int(n));
    while (!stack.empty()) {
        const int n = stack.back();
        stack.pop_back();
        if (placed[std::size_t(n)])
            throw CharacterError(file + ": /nodes/" + std::to_string(n) +
                                 ": a node is its own ancestor");
        placed[std::size_t(n)] = 1;
        const glm::dmat4 local = localMatrix(model.nodes[std::size_t(n)]);
        global[std::size_t(n)] = parent[std::size_t(n)] >= 0
                                     ? global[std::size_t(parent[std::size_t(n)])] * local
                                     : local;
        order.push_back(n);
        for (int c : model.nodes[std::size_t(n)].children) {
            if (c < 0 || std::size_t(c) >= model.nodes.size())
                throw CharacterError(file + ": /nodes/" + std::to_string(n) + "/children: node " +
                                     std::to_string(c) + " does not exist");
            stack.push_back(c);
        }
    }
    CharacterMesh mesh;
    mesh.path = file;
    std::vector<char> meshTaken(model.meshes.size(), 0);
    for (int n : order) {
        const auto& node = model.nodes[std::size_t(n)];
        if (node.mesh < 0 || std::size_t(node.mesh) >= model.meshes.size() ||
            meshTaken[std::size_t(node.mesh)])
            continue;
        meshTaken[std::size_t(node.mesh)] = 1;
        glm::dmat4 place = global[std::size_t(n)];
        if (node.skin >= 0 && std::size_t(node.skin) < model.skins.size()) {
            // The bind pose: joint global * inverse bind, the same for every joint of a file
            // stored in its bind pose (the node's own transform does not apply to a skin).
            const auto& skin = model.skins[std::size_t(node.skin)];
            const auto ibm = inverseBinds(doc, skin, node.skin);
            for (std::size_t j = 0; j < skin.joints.size(); ++j) {
                const int jn = skin.joints[j];
                if (jn < 0 || std::size_t(jn) >= model.nodes.size())
                    throw CharacterError(file + ": /skins/" + std::to_string(node.skin) +
                                         "/joints/" + std::to_string(j) + ": no such node");
                const glm::dmat4 m = global[std::size_t(jn)] * ibm[j];
                if (j == 0) {
                    place = m;
                    continue;
                }
                double diff = 0, size = 0;
                for (int c = 0; c < 4; ++c)
                    for (int r = 0; r < 4; ++r)
                        diff = std::max(diff, std::abs(m[c][r] - place[c][r])),
                        size = std::max(size, std::abs(place[c][r]));
                if (diff > 1e-3 * std::max(1.0, size))
                    throw CharacterError(file + ": /skins/" + std::to_string(node.skin) +
                                         "/joints/" + std::to_string(j) + ": the skinned mesh \"" +
                                         model.meshes[std::size_t(node.mesh)].name +
                                         "\" is not stored in its bind pose (its joints place it "
                                         "differently); pose it to "
                                         "its bind pose in your modeller and export again");
            }
        }
        const glm::dmat3 linear(place);
        if (!(std::abs(glm::determinant(linear)) > 1e-30))
            throw CharacterError(file + ": /nodes/" + std::to_string(n) +
                                 ": the mesh's transform is singular");
        const glm::mat3 toAccessor = glm::mat3(glm::inverse(linear));
        const auto& gm = model.meshes[std::size_t(node.mesh)];
        for (std::size_t pi = 0; pi < gm.primitives.size(); ++pi) {
            const auto& prim = gm.primitives[pi];
            const auto pos = prim.attributes.find("POSITION");
            if (pos == prim.attributes.end()) continue;
            if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES &&
                prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                prim.mode != TINYGLTF_MODE_TRIANGLE_FAN)
                continue;  // points and lines have no face to fit
            CharacterPrimitive p;
            p.mesh = node.mesh;
            p.primitive = int(pi);
            p.name = gm.name;
            if (prim.material >= 0 && std::size_t(prim.material) < model.materials.size())
                p.material = model.materials[std::size_t(prim.material)].name;
            p.materialIndex = prim.material;
            const auto local = readVec3Accessor(doc, pos->second);
            p.positions.resize(local.size());
            for (std::size_t k = 0; k < local.size(); ++k)
                p.positions[k] = glm::vec3(place * glm::dvec4(glm::dvec3(local[k]), 1.0));
            const auto uv = prim.attributes.find("TEXCOORD_0");
            if (uv != prim.attributes.end()) {
                p.uv = readVec2Accessor(doc, uv->second);
                if (p.uv.size() != p.positions.size()) p.uv.clear();
            }
            p.triangles = readIndices(doc, prim);
            p.toAccessor = toAccessor;
            if (p.triangles.empty()) continue;
            mesh.primitives.push_back(std::move(p));
        }
    }
    if (mesh.primitives.empty())
        throw CharacterError(file + ": no triangle primitive placed by the scene");
    return mesh;
}

}  // namespace articula::character
