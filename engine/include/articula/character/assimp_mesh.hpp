#pragma once
// OBJ, FBX and DAE characters through Debian's Assimp: every triangle mesh of the scene with
// the node transforms applied (Assimp's PreTransformVertices), one CharacterPrimitive per
// Assimp mesh (mesh = its index, primitive = 0), roles left Other (parts.hpp sets them).
//
// Assimp runs in a process of its own, so a crash or a hang inside it is an error about the
// file, never ours: hostile files that crash Assimp 5.2.5 exist (fuzz/corpus/fuzz_assimp/).
// We check what we can in-process first (an OBJ line by line, an FBX's connections), then
// posix_spawn the small program articula-assimp-reader (engine/src/character/assimp_reader/),
// which reads the file with Assimp and writes the mesh on a pipe (assimp_reply.hpp); the
// parent decodes that with every size checked, then waits for the child by its pid.
//
// Why a spawned program and not fork(): the editor calls this on a worker thread while other
// threads (rendering, audio, Mesa's, PulseAudio's) may hold locks. A forked child of a
// multi-threaded process may only make async-signal-safe calls; Assimp allocates, throws,
// initialises statics and uses iostreams, any of which can wait forever on a lock another
// thread held at the fork (glibc's malloc is made fork-safe, libstdc++'s locale and the
// sanitizers' internals are not promised to be). posix_spawn (clone + exec, safe from any
// thread) starts a fresh process with nothing inherited but the pipe (O_CLOEXEC everywhere
// else, descriptors above 2 closed). Under ASan the child is a normal instrumented program:
// it keeps Assimp's own leaks to itself (it ends with _exit) and lets a crash be the signal.
//
// Where the program is found, first that exists: $ARTICULA_ASSIMP_READER; beside the running
// executable (an installed articula: bin/articula-assimp-reader); ../libexec/articula/ from
// it; the build tree's, baked in at build time (the CLI, the editor, tests and fuzz targets
// in the build tree). None: "FILE: cannot read it: articula-assimp-reader is not installed".
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "articula/character/assimp_reply.hpp"
#include "articula/character/character_mesh.hpp"

namespace articula::character {

// Files larger than this are refused before Assimp sees them; meshes with more vertices
// (in all) than kMaxCharacterVertices, or triangles than kMaxCharacterTriangles, too.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 512u * 1024u * 1024u;

// How long the child may read before it is killed: 60 s, plus 1 s a MiB of file (572 s for
// the largest file taken). Assimp reads the 1.3 MiB test head in about 0.1 s here; this is
// hundreds of times what a real file needs on a slow machine, and a hang still ends.
std::chrono::milliseconds assimpReadTimeout(std::uintmax_t fileBytes);

struct AssimpReadOptions {
    std::string reader;  // the articula-assimp-reader to run; empty: found as above
    // 0: assimpReadTimeout(the file's size). The fuzz target sets a few seconds.
    std::chrono::milliseconds timeout{0};
    // Asked every 100 ms while the child reads; false kills it and throws AssimpReadCancelled
    // (the editor's Cancel during a long read). May be empty.
    std::function<bool()> keepGoing;
};

// The read was cancelled through AssimpReadOptions::keepGoing (not an error about the file).
struct AssimpReadCancelled : std::exception {
    const char* what() const noexcept override { return "reading the mesh was cancelled"; }
};

// Throws CharacterError "<path>: <reason>": missing, unreadable, too large, an OBJ line or an
// FBX cycle (located), Assimp's own reason ("cannot read the mesh: ..."), no triangles, NaN
// positions, indices out of range, and from the isolation:
//   "Assimp crashed reading it (signal 11, SIGSEGV)"
//   "Assimp did not finish reading it in 61 s (stopped)"
//   "the Assimp reader failed (exit 3)", "... reply is malformed at byte N: ..."
//   "cannot read it: articula-assimp-reader is not installed (...)"
// Safe to call from any thread, several at once.
CharacterMesh readAssimpMesh(const std::string& path, const AssimpReadOptions& options = {});

// True for the extensions this reader takes: .obj .fbx .dae (any case).
bool isAssimpMeshPath(const std::string& path);

}  // namespace articula::character
