#pragma once
// What the Assimp reader process (articula-assimp-reader, assimp_mesh.hpp) sends back over its
// pipe: the mesh it read, or why it could not. Made by the child, trusted by no one: the parent
// decodes it with every count checked against the limits and against the bytes that are left
// before anything is allocated, so a child that sends garbage is an error, not a crash.
//
// Layout, version 1, little-endian as the machine (both ends are the same build), no padding:
//   header (24 bytes)  "ARTASSIM" (8), u32 version = 1, u32 kind (0 mesh, 1 failure),
//                      u64 payload bytes (exactly what follows the header)
//   failure payload    the reason, UTF-8, at most kMaxAssimpReasonBytes ("cannot read the
//                      mesh: <Assimp's words>"; the parent puts the file's name before it)
//   mesh payload       u32 mesh count, then per triangle mesh, in Assimp's order:
//                        u32 Assimp mesh index (increasing), i32 material index (-1: none),
//                        u32 name bytes, name, u32 material name bytes, material name,
//                        u32 vertex count V, V x 3 f32 positions (node transforms applied),
//                        u32 has-UV (0 or 1), if 1: V x 2 f32 (the first UV set),
//                        u32 triangle count T, T x 3 u32 vertex indices
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

inline constexpr char kAssimpReplyMagic[8] = {'A', 'R', 'T', 'A', 'S', 'S', 'I', 'M'};
inline constexpr std::uint32_t kAssimpReplyVersion = 1;
inline constexpr std::size_t kAssimpReplyHeaderBytes = 24;

// Limits of a reply (and so of an OBJ / FBX / DAE character): vertices and triangles in all
// meshes, meshes, bytes of a name (Assimp's aiString holds at most 1023) and of a reason.
inline constexpr std::size_t kMaxCharacterVertices = 4u * 1024u * 1024u;
inline constexpr std::size_t kMaxCharacterTriangles = 4 * kMaxCharacterVertices;
inline constexpr std::size_t kMaxAssimpMeshes = 16384;
inline constexpr std::size_t kMaxAssimpNameBytes = 1024;
inline constexpr std::size_t kMaxAssimpReasonBytes = 4096;
// The largest reply these limits allow (about 305 MiB): the parent reads no more than this.
inline constexpr std::uint64_t kMaxAssimpReplyBytes =
    kAssimpReplyHeaderBytes + 4 + kMaxAssimpMeshes * (4 + 4 + 4 + 4 + 4 + 4 + 4) +
    2 * kMaxAssimpMeshes * kMaxAssimpNameBytes + kMaxCharacterVertices * (12 + 8) +
    kMaxCharacterTriangles * 12;

// The reply for a mesh: every primitive's mesh index, material index, name, material,
// positions, UVs (empty or one per vertex) and triangles. The caller keeps to the limits
// above (encoding does not check them: decoding does).
std::string encodeAssimpMesh(const CharacterMesh& mesh);
// The reply for a failure; a longer reason is cut at kMaxAssimpReasonBytes.
std::string encodeAssimpFailure(std::string_view reason);

// Decodes a reply about the file `path`. A mesh comes back with path set, roles Other, every
// position finite, every index inside its primitive, within the limits above; primitives
// without triangles are dropped. Throws CharacterError:
//   "<path>: <the child's reason>"   a failure reply (control characters shown as '?')
//   "<path>: no triangles in the mesh"
//   "<path>: mesh 2 (Face): vertex 7 is not a finite position", "... triangle 3 names vertex
//   9 of 4", "<path>: more than 4194304 vertices" (the limits)
//   "<path>: the Assimp reader's reply is malformed at byte N: <what>" (bad magic, version,
//   kind, a length that does not match, a count beyond what is left, bytes after the end)
CharacterMesh decodeAssimpReply(std::string_view reply, const std::string& path);

}  // namespace articula::character
