#pragma once
// The whole of `articula character fit` as one call: read the mesh, classify its parts, find
// (or read) the landmarks, refuse a sealed mouth, fit the library's head, retarget the library
// onto it, and bind (docs/CHARACTER.md).
#include <string>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/character_mesh.hpp"
#include "articula/character/parts.hpp"
#include "articula/head/pose_library.hpp"

namespace articula::character {

struct FitOptions {
    std::vector<PartOverride> parts;  // --part NAME=ROLE
    std::string landmarksFile;        // --landmarks FILE ("" : found automatically)
    std::string characterPath;        // where the character file will go (the mesh path is written
                                      // relative to it)
};

struct FittedCharacter {
    CharacterFile file;
    CharacterMesh mesh;  // roles set
    std::size_t boundVertices = 0;
};

// Throws CharacterError (no face, sealed mouth: "the mouth is sealed ...", bad landmarks file,
// a fitted library that breaks the library's rules).
FittedCharacter fitCharacter(const std::string& meshPath, const PoseLibrary& library,
                             const FitOptions& options);

// The message a sealed mouth is refused with (docs/CHARACTER.md, "Sealed mouths").
std::string sealedMouthMessage(const std::string& meshPath);

}  // namespace articula::character
