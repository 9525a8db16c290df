#pragma once
// A decoded glTF document (gltf_document.hpp) as the character's geometry: every triangle
// primitive of every mesh the scene places, in the fit space (world, bind pose). A node's
// global transform places a mesh; a skinned mesh is placed by its skin in the bind pose (each
// joint's global transform times its inverse bind matrix), which must be one rigid placement
// for the whole primitive (files stored in their bind pose, as avatar tools write them).
// A mesh used by several nodes is taken at its first node.
#include "articula/character/character_mesh.hpp"
#include "articula/character/gltf_document.hpp"

namespace articula::character {

// Throws CharacterError naming the file and the place ("/nodes/4", "/skins/0") for what it
// cannot place: a skin whose joints disagree (not in its bind pose), a singular transform.
CharacterMesh characterMeshFromGltf(const GltfDocument& doc);

}  // namespace articula::character
