#pragma once
// The user's own file written back with morph targets added (docs/CHARACTER.md, "Files in and
// out"): everything the file had is kept (nodes, skins, joints, materials, textures, images,
// other animations and morph targets, extensions, extras), and on each primitive that moves:
// - one morph target per name: POSITION deltas as float VEC3 accessors with min / max (a target
//   that is all zeros, e.g. viseme_sil, is an accessor without buffer view: zeros by the spec),
//   plus zero NORMAL / TANGENT deltas where the primitive's earlier targets had them;
// - the names appended to the mesh's extras.targetNames (earlier targets without a name get
//   "morph_N"), the mesh's and its nodes' default weights extended with 0;
// - the mesh's other primitives get zero targets, so every primitive has the same count.
// Optionally one animation of the weights ("speech"), one channel per node showing the mesh;
// the file's own weight animations of an edited mesh are widened (the new targets 0).
// VRM: the expressions aa, ih, ou, ee, oh (1.0: VRMC_vrm.expressions.preset; 0.x: the
// blendShapeMaster groups a, i, u, e, o) are bound to the new Oculus / VRChat targets (their
// earlier binds replaced).
//
// Compression: a file read with EXT_meshopt_compression or KHR_draco_mesh_compression is
// written plain (decoded; GltfDocument::decoded names what was removed), so the output is
// larger; KHR_mesh_quantization stays as it was (the base mesh is untouched; the new deltas
// are floats, as the extension allows). Only bytes a buffer view uses are written (the
// compressed streams are dropped). The output has one buffer: the GLB's BIN chunk (.glb,
// .vrm), or a base64 data URI inside the .gltf; images with a URI keep it as written.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/character/gltf_document.hpp"

namespace articula::character {

// The weights over time of the new targets (names in MorphTargets order).
struct WeightAnimation {
    std::string name = "speech";
    std::string interpolation = "LINEAR";  // LINEAR, STEP or CUBICSPLINE (glTF's)
    std::vector<float> times;              // seconds, strictly increasing, >= 0
    // Per key, one value per target (CUBICSPLINE: in-tangents, values, out-tangents, each
    // one value per target, as glTF stores them).
    std::vector<float> weights;
};

// How the buffers are written: plain (the default: every glTF reader takes it, the
// glTF-Validator checks all of it, Debian's Blender 3.4 imports it), or re-encoded with
// EXT_meshopt_compression (lossless, ~10x smaller for the VALID avatar; three.js, Babylon.js,
// Godot and gltfpack read it; Blender 3.4 and the validator's data checks do not).
enum class GltfCompression { None, Meshopt };

struct CharacterExportOptions {
    bool replace = false;  // names already in the file are replaced instead of refused
    GltfCompression compress = GltfCompression::None;
};

struct CharacterExportSummary {
    std::vector<std::string> primitives;  // "mesh 0 \"H_DDS_HighRes\" primitive 0: 22102 vertices"
    std::size_t targets = 0;              // new targets per moving primitive
    std::size_t replaced = 0;             // targets replaced (--replace)
    std::size_t keys = 0;                 // animation keys (0: no animation)
    std::vector<std::string> writtenPlain;  // compression extensions written out decoded
    std::string recompressed;  // "EXT_meshopt_compression" with GltfCompression::Meshopt
    std::vector<std::string> vrmExpressions;  // e.g. "aa -> viseme_aa"
    std::size_t bytes = 0;                    // of the written file
};

// A name of the file's own targets that a new target also has, with the mesh; "" if none.
// (The CLI reports it before the slow part.)
std::string firstClashingTarget(const GltfDocument& doc, const MorphTargets& targets);

// Writes the export to `out` atomically. Throws CharacterError (character_mesh.hpp) for a
// target name already in the file (unless options.replace), for targets that do not fit the
// document (unknown mesh / primitive, a vertex count other than POSITION's, a non-finite
// delta, two targets with one name), an animation whose sizes do not match, or an output
// extension outside the input's family (.vrm in -> .vrm out; .glb / .gltf in -> .glb or
// .gltf); std::runtime_error when the file cannot be written.
CharacterExportSummary writeCharacterGltf(const GltfDocument& doc, const MorphTargets& targets,
                                          const std::optional<WeightAnimation>& animation,
                                          const CharacterExportOptions& options,
                                          const std::filesystem::path& out);

// A new glTF document for a mesh read through Assimp (OBJ, FBX, DAE): one mesh per primitive
// with its positions (fit space) and triangles, one node each, no materials but their names
// (in the mesh's extras.material); what writeCharacterGltf then writes with the targets.
GltfDocument gltfDocumentFromMesh(const CharacterMesh& mesh);

}  // namespace articula::character
