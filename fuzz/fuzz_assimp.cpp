// The character's OBJ / FBX / DAE reader (character/assimp_mesh.hpp: our OBJ line check and
// FBX connection check, then Debian's Assimp in its own process) on any bytes, the first byte
// choosing the format: it must never crash, hang or leak, and what it refuses it says naming
// the file. Assimp runs isolated here as in articula, so a crash or a hang inside Assimp (a
// child's signal, or its 5 s limit here) is a refusal, not a failure of this target; a reply
// our own reader program sends malformed is (abort). What it accepts has finite positions,
// triangles inside each primitive and UVs per vertex; the parts' naming (parts.hpp) and the
// face finder (landmarks.hpp) then take it, finding a face or refusing with a CharacterError.
// libFuzzer sees the coverage of this process only: our checks, the reply's decoding and the
// face finder (Debian's libassimp is not instrumented either way). fuzz_assimp_reply fuzzes
// the decoding on its own, in-process, much faster.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "articula/character/assimp_mesh.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/character/parts.hpp"

using namespace articula::character;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    static const char* const kExtensions[] = {".obj", ".fbx", ".dae"};
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("fuzz_assimp_" + std::to_string(::getpid()) + kExtensions[data[0] % 3]);
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
    }
    AssimpReadOptions options;
    options.timeout = std::chrono::seconds(5);  // under libFuzzer's 10 s an input
    CharacterMesh mesh;
    try {
        mesh = readAssimpMesh(path.string(), options);
    } catch (const CharacterError& e) {
        const std::string what = e.what();
        if (what.rfind(path.string(), 0) != 0) std::abort();  // not named
        // Our reader program must always send a well-formed reply, whatever Assimp did.
        if (what.find("reply is malformed") != std::string::npos ||
            what.find("reply is longer") != std::string::npos ||
            what.find("cannot run the Assimp reader") != std::string::npos ||
            what.find("not installed") != std::string::npos)
            std::abort();
        return 0;
    }
    if (mesh.primitives.empty()) std::abort();  // "no triangles" is an error, not a result
    for (const CharacterPrimitive& p : mesh.primitives) {
        if (p.triangles.empty() || p.triangles.size() % 3 != 0) std::abort();
        if (!p.uv.empty() && p.uv.size() != p.positions.size()) std::abort();
        for (const auto& v : p.positions)
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) std::abort();
        for (std::uint32_t i : p.triangles)
            if (i >= p.positions.size()) std::abort();
    }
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
