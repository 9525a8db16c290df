#pragma once
// The whole of `articula character fit` as one call: read the mesh, classify its parts, find
// (or read) the landmarks, refuse a sealed mouth, fit the library's head, retarget the library
// onto it, and bind (docs/CHARACTER.md).
#include <functional>
#include <string>
#include <string_view>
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
    // Called before each step with the fraction done (0..1) and the step ("reading the mesh",
    // "finding the landmarks", "fitting the surface", "retargeting the library", "binding");
    // returning false cancels: the fit then throws FitCancelled. May be empty.
    std::function<bool(double fraction, std::string_view step)> progress;
};

// The fit was cancelled through FitOptions::progress.
struct FitCancelled : CharacterError {
    FitCancelled() : CharacterError("the fit was cancelled") {}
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

// The fit of a mesh already read whose parts and landmarks the user has confirmed (the
// editor's "New character from mesh" steps): `mesh`'s roles and `landmarks` are used as they
// are (options.parts and options.landmarksFile are not read); the rest as fitCharacter.
FittedCharacter fitCharacterFrom(CharacterMesh mesh, const FaceLandmarks& landmarks,
                                 const PoseLibrary& library, const FitOptions& options);

// The message a sealed mouth is refused with (docs/CHARACTER.md, "Sealed mouths").
std::string sealedMouthMessage(const std::string& meshPath);

}  // namespace articula::character
