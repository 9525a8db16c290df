// The parent's side of the Assimp isolation (character/assimp_reply.hpp): what a broken or
// hostile articula-assimp-reader could send, decoded in-process. It must never crash, hang,
// leak or allocate beyond the limits; what it refuses it says naming the file. What it
// accepts has finite positions, triangles inside each primitive, UVs per vertex, increasing
// mesh indices, and encodes back to a reply that decodes to the same mesh; the parts' naming
// and the face finder then take it, finding a face or refusing with a CharacterError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "articula/character/assimp_reply.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/character/parts.hpp"

using namespace articula::character;

namespace {

template <typename T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {  // NaN-proof, empty-proof
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool samePrimitive(const CharacterPrimitive& a, const CharacterPrimitive& b) {
    return a.mesh == b.mesh && a.materialIndex == b.materialIndex && a.name == b.name &&
           a.material == b.material && a.triangles == b.triangles &&
           sameBits(a.positions, b.positions) && sameBits(a.uv, b.uv);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string path = "reply.dae";
    const std::string_view reply(reinterpret_cast<const char*>(data), size);
    CharacterMesh mesh;
    try {
        mesh = decodeAssimpReply(reply, path);
    } catch (const CharacterError& e) {
        if (std::string(e.what()).rfind(path + ": ", 0) != 0) std::abort();  // not named
        return 0;
    }
    if (mesh.primitives.empty() || mesh.path != path) std::abort();
    int previous = -1;
    for (const CharacterPrimitive& p : mesh.primitives) {
        if (p.mesh <= previous) std::abort();
        previous = p.mesh;
        if (p.triangles.empty() || p.triangles.size() % 3 != 0) std::abort();
        if (!p.uv.empty() && p.uv.size() != p.positions.size()) std::abort();
        for (const auto& v : p.positions)
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) std::abort();
        for (std::uint32_t i : p.triangles)
            if (i >= p.positions.size()) std::abort();
    }
    // What decodes encodes back to a reply that decodes to the same mesh.
    const CharacterMesh again = decodeAssimpReply(encodeAssimpMesh(mesh), path);
    if (again.primitives.size() != mesh.primitives.size()) std::abort();
    for (std::size_t k = 0; k < mesh.primitives.size(); ++k)
        if (!samePrimitive(mesh.primitives[k], again.primitives[k])) std::abort();
    try {
        classifyByName(mesh, {});
        const FaceLandmarks marks = findLandmarks(mesh);
        classifyTeeth(mesh, marks, {});
        (void)mouthSealed(mesh, marks);
    } catch (const CharacterError&) {
        // no face here: said, not crashed
    }
    return 0;
}
