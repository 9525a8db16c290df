// The character's glTF / GLB / VRM reader (character/gltf_document.hpp) on any bytes: it must
// never crash, hang or leak, and what it refuses it says where. What it accepts must read
// (every triangle primitive's positions and indices) and write back with a morph target on
// each such primitive (character_export.hpp), plain or re-encoded with meshopt, and the
// written file must read again with the same positions. The scene's placement
// (character/gltf_mesh.hpp: node hierarchy, skins, inverse bind matrices) reads it too: it
// either places every primitive or refuses with a CharacterError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "articula/character/character_export.hpp"
#include "articula/character/gltf_document.hpp"
#include "articula/character/gltf_mesh.hpp"

using namespace articula::character;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // A directory that does not exist: relative URIs name no real file.
    const std::filesystem::path name = "/nonexistent-articula-fuzz/fuzz.glb";
    GltfDocument doc;
    try {
        doc = readGltfDocumentBytes(std::vector<unsigned char>(data, data + size), name);
    } catch (const CharacterFileError& e) {
        if (std::string(e.what()).rfind(name.string() + ": ", 0) != 0) std::abort();  // not located
        return 0;
    }
    try {
        const CharacterMesh placed = characterMeshFromGltf(doc);
        for (const CharacterPrimitive& p : placed.primitives)
            for (std::uint32_t i : p.triangles)
                if (i >= p.positions.size()) std::abort();  // placed triangles stay in range
    } catch (const CharacterError&) {
        // refused: no triangles, a bad node or skin; said, not crashed
    }
    MorphTargets targets;
    targets.names = {"fuzz_target"};
    for (std::size_t m = 0; m < doc.model.meshes.size(); ++m)
        for (std::size_t p = 0; p < doc.model.meshes[m].primitives.size(); ++p) {
            const tinygltf::Primitive& prim = doc.model.meshes[m].primitives[p];
            auto position = prim.attributes.find("POSITION");
            const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
            if (position == prim.attributes.end() || mode < TINYGLTF_MODE_TRIANGLES) continue;
            const std::vector<glm::vec3> positions = readVec3Accessor(doc, position->second);
            for (std::uint32_t i : readIndices(doc, prim))
                if (i >= positions.size()) std::abort();  // the reader promised the range
            PrimitiveTargets t;
            t.mesh = int(m);
            t.primitive = int(p);
            t.deltas.assign(
                1, std::vector<glm::vec3>(positions.size(), glm::vec3(0.0f, 0.001f, 0.0f)));
            targets.primitives.push_back(std::move(t));
        }
    const std::filesystem::path out = std::filesystem::temp_directory_path() / "fuzz_mesh_out.glb";
    doc.path = "fuzz.glb";
    try {
        CharacterExportOptions options;
        options.replace = true;  // the input may already have a target of that name
        // Half the inputs are written re-encoded (--compress meshopt): it must read back equal.
        if (size % 2) options.compress = GltfCompression::Meshopt;
        writeCharacterGltf(doc, targets, std::nullopt, options, out);
    } catch (const CharacterError&) {
        return 0;  // e.g. an animation of that name, or an output that would pass 4 GiB
    }
    const GltfDocument back = readGltfDocument(out);  // throws (and so fails) if unreadable
    for (const PrimitiveTargets& t : targets.primitives) {
        const auto& a = doc.model.meshes[std::size_t(t.mesh)].primitives[std::size_t(t.primitive)];
        const auto& b = back.model.meshes[std::size_t(t.mesh)].primitives[std::size_t(t.primitive)];
        if (readVec3Accessor(doc, a.attributes.at("POSITION")) !=
            readVec3Accessor(back, b.attributes.at("POSITION")))
            std::abort();
    }
    return 0;
}
