#pragma once
// The character file (docs/CHARACTER.md, "The character file"): a JSON document holding the
// pose library with its head fitted to the user's mesh, the mesh's path and sha256, the parts,
// the landmarks, the head-to-mesh similarity and the fit figures. Saved atomically; read with
// located errors ("<file>: /fit/mean_percent: must be a number").
#include <string>
#include <string_view>
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/character/face_fit.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/head/pose_library.hpp"

namespace articula::character {

inline constexpr const char* kCharacterFormat = "articula-character";
inline constexpr int kCharacterFormatVersion = 1;
inline constexpr std::size_t kMaxCharacterFileBytes = 64u * 1024u * 1024u;

struct PartEntry {
    int mesh = -1, primitive = -1;
    std::string name, material;
    PartRole role = PartRole::Other;
    std::size_t vertices = 0;
};

struct CharacterFile {
    PoseLibrary library;     // its head is the fitted one (head space)
    std::string meshPath;    // as written: relative to the character file's folder when it can be
    std::string meshSha256;  // lowercase hex of the mesh file's bytes
    std::vector<PartEntry> parts;
    FaceLandmarks landmarks;  // in the fit space
    Similarity headToMesh;
    FitFigures figures;
};

// Reads and checks; throws CharacterError naming the file and the JSON pointer. The library is
// validated by the library's own rules (its issues come out under "/library").
CharacterFile readCharacterFile(const std::string& path);
// The same from bytes already read; `path` is what errors name and where the mesh is resolved from.
CharacterFile parseCharacterFile(std::string_view text, const std::string& path);
// Atomic save (writeFileAtomically). Throws std::runtime_error when it cannot write.
void saveCharacterFile(const CharacterFile& character, const std::string& path);
std::string serializeCharacterFile(const CharacterFile& character);

// True when the file at `path` looks like a character file (a JSON object whose "format" is
// kCharacterFormat), read from its first bytes; false for a library or anything else.
bool isCharacterFile(const std::string& path);
// The same test on a file's first bytes.
bool isCharacterText(std::string_view head);

// The mesh path resolved against the character file's folder.
std::string resolvedMeshPath(const CharacterFile& character, const std::string& characterPath);

// sha256 of a file's bytes as lowercase hex; throws CharacterError when it cannot be read.
std::string sha256File(const std::string& path);

// Reads the character's mesh (glTF through gltf_document.hpp when available, else Assimp),
// checks its sha256 against the file's (a changed mesh: CharacterError "... was changed since
// the fit: run character fit again") and applies the saved roles.
CharacterMesh loadCharacterMesh(const CharacterFile& character, const std::string& characterPath);
// The same; when the mesh is glTF (.glb, .gltf, .vrm) and `document` is not null, the decoded
// document it was read from is moved into *document (its path set), so a caller that needs
// its materials reads the file once; otherwise *document is left as it is.
struct GltfDocument;
CharacterMesh loadCharacterMesh(const CharacterFile& character, const std::string& characterPath,
                                GltfDocument* document);

}  // namespace articula::character
