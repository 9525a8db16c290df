#pragma once
// The user's glTF 2.0 file (.gltf, .glb, and VRM 0.x / 1.0, which are GLB) read into a
// *decoded* tinygltf::Model: what the character code and the exporter read.
//
// Decoded on reading (docs/CHARACTER.md, "Files in and out"):
// - EXT_meshopt_compression: every compressed buffer view is decompressed with Debian's
//   meshoptimizer (vertex and index codecs, octahedral / quaternion / exponential filters)
//   into its fallback buffer, at the offsets the view names; the extension is then gone.
// - KHR_draco_mesh_compression: each compressed primitive is decoded with Debian's draco into
//   new plain buffer views (one extra buffer at the end); the extension is then gone.
// - KHR_mesh_quantization: accessors keep their integer component types; readVec3Accessor
//   and readVec2Accessor convert (normalized: the glTF formulas, e.g. max(c / 32767, -1)).
// - Everything else (KHR_texture_transform, EXT_texture_webp, VRM, extras, ...) is kept as it
//   is. Images are not decoded: their bytes stay in their buffer view or URI.
//
// Checked before anything large is allocated, each failure a CharacterFileError naming the
// file and the place (a JSON pointer such as "/accessors/3", or a byte offset for the GLB
// container): the limits below, a truncated or malformed GLB, JSON syntax, an extension in
// extensionsRequired that is not understood, accessors and buffer views reaching outside
// their buffers, attributes of one primitive with different counts, indices out of range,
// NaN or infinite positions, and a file with no triangles at all.
#include <tiny_gltf.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

// A file that cannot be read; a CharacterError (character_mesh.hpp), so callers catch one type.
struct CharacterFileError : CharacterError {
    using CharacterError::CharacterError;
};

// Limits of the reader (README's limits table).
inline constexpr std::uintmax_t kMaxGltfFileBytes = std::uintmax_t(1) << 30;  // 1 GiB
inline constexpr std::size_t kMaxGltfBufferBytes = std::size_t(1) << 30;      // decoded, each
inline constexpr std::size_t kMaxGltfDecodedBytes = std::size_t(2) << 30;     // all buffers
inline constexpr std::size_t kMaxGltfAccessorCount = std::size_t(1) << 24;    // 16.7M elements
inline constexpr std::size_t kMaxGltfObjects = 1u << 20;  // entries of any top-level array

struct GltfDocument {
    std::filesystem::path path;
    tinygltf::Model model;  // decoded: every accessor is plain (meshopt / draco buffers
                            // decompressed into ordinary buffer views); quantized accessors
                            // keep their normalized integer component types
    bool binary = false;    // .glb / .vrm were binary
    std::vector<std::string>
        decoded;  // extensions removed by decoding, e.g. "EXT_meshopt_compression"
    // The decoded document as JSON, exactly what `model` was parsed from: the same indices
    // everywhere, buffers[i]'s bytes in model.buffers[i].data (its "uri" is not meaningful).
    // The exporter edits a copy of it, so nothing tinygltf does not model is lost.
    nlohmann::json json;
};

// Reads and decodes the file. Throws CharacterFileError "<path>: <place>: <what>".
GltfDocument readGltfDocument(const std::filesystem::path& path);
// The same for a file's bytes already in memory: `path` names it in messages and is where
// relative URIs (external buffers) are resolved from.
GltfDocument readGltfDocumentBytes(std::vector<unsigned char> bytes,
                                   const std::filesystem::path& path);

// Accessor `index` as float triples / pairs: float, or (KHR_mesh_quantization) signed and
// unsigned byte / short, normalized when the accessor says so; sparse accessors applied.
// Throws CharacterFileError naming the file and "/accessors/N" for a wrong type, count,
// offset, or a NaN / infinite value.
std::vector<glm::vec3> readVec3Accessor(const GltfDocument& doc, int index);
std::vector<glm::vec2> readVec2Accessor(const GltfDocument& doc, int index);
// A SCALAR accessor (animation times and morph weights, possibly normalized integers).
std::vector<float> readScalarAccessor(const GltfDocument& doc, int index);

// The primitive's triangles, 3 indices each (TRIANGLES, TRIANGLE_STRIP and TRIANGLE_FAN are
// converted; without indices the vertices in order). Throws CharacterFileError for another
// mode, a count that is not a whole number of triangles, or an index outside POSITION.
std::vector<std::uint32_t> readIndices(const GltfDocument& doc,
                                       const tinygltf::Primitive& primitive);

}  // namespace articula::character
