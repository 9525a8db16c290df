#pragma once
// The user's own character as the renderer draws it, for `articula render --character` and the
// editor's viewport alike (one path).
// The character file gives the fitted library and the mesh; every primitive of the mesh
// becomes a part (its glTF base colour and texture, or a colour by its role for meshes
// without materials: OBJ, FBX, DAE); the deformer turns each frame's head net (the pipeline's
// phraseFrames) into the moving primitives' positions; the camera frames the face from the
// landmarks, looking along the face's own forward.
#include <memory>
#include <string>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/deformer.hpp"
#include "articula/render/camera.hpp"
#include "articula/render/image.hpp"
#include "articula/render/mesh_video.hpp"

namespace articula::render {

struct CharacterScene {
    // Held by pointer: the deformer keeps references to the file and the mesh, which must not
    // move when the CharacterScene does.
    std::unique_ptr<character::CharacterFile> file;
    std::unique_ptr<character::CharacterMesh> mesh;
    std::unique_ptr<character::Deformer> deformer;  // null: not fitted (unfittedCharacterScene)
    MeshScene scene;                                // part k is mesh.primitives[k]
    Camera camera;
    std::vector<std::string> notes;  // what was drawn differently than the file says, for stderr
};

// What the camera frames: the whole head, or a close-up of the mouth (the lips and chin).
enum class CharacterFraming { Face, Mouth };

// Throws character::CharacterError (the file, the mesh, a texture: exit 1).
CharacterScene loadCharacterScene(const std::string& characterPath, ViewPreset view,
                                  CharacterFraming framing = CharacterFraming::Face);
// The same from a character already in memory (just fitted, or its mesh found at a new place):
// `meshPath` is the mesh file its materials and textures are read from.
// `document`, when given, is that mesh file's glTF document already read (it is not read
// again).
CharacterScene characterScene(character::CharacterFile file, character::CharacterMesh mesh,
                              const std::string& meshPath, ViewPreset view,
                              CharacterFraming framing = CharacterFraming::Face,
                              const character::GltfDocument* document = nullptr);

// The mesh alone before its first fit (the editor's New character from mesh steps): its parts,
// materials and textures as characterScene makes them, but no deformer (deformer is null:
// nothing moves) and no camera; `file` is kept as given (its headToMesh places the mesh).
CharacterScene unfittedCharacterScene(character::CharacterFile file, character::CharacterMesh mesh,
                                      const std::string& meshPath);

// The camera that frames the character's face (or its mouth): between the eyes and the mouth,
// seen along the face's own forward turned by the view preset's yaw.
Camera characterCamera(const character::CharacterFile& file, ViewPreset view,
                       CharacterFraming framing = CharacterFraming::Face);

// The posed positions of the moving parts for a deformed head net (x, y, z, head space,
// nu*nv): positions[p] is part p's, resized to its vertex count, for every p in
// deformer->movingPrimitives(); other parts' entries are left as they are. `deltas` is scratch
// (no allocation once sized).
void posedPositions(const CharacterScene& scene, const std::vector<glm::dvec3>& net,
                    std::vector<std::vector<glm::vec3>>& positions,
                    std::vector<std::vector<glm::vec3>>& deltas);

// The pose a still shows: a library pose by key, or an Oculus viseme by its name ("viseme_PP",
// or "PP") through the library's cue map. Throws character::CharacterError naming the key and
// what there is.
Pose characterStillPose(const CharacterScene& scene, const std::string& key);

// A still of the character in `pose` (4x multisampled), framed as the videos are.
Image renderCharacterStill(const CharacterScene& scene, const Pose& pose, int width, int height);

// Stills of the character in each of `poses` (one offscreen context and renderer for all, 4x
// multisampled), seen by `camera` (e.g. characterCamera(..., Mouth) for thumbnails). Needs no
// current context: it makes its own on the calling thread.
std::vector<Image> renderCharacterStills(const CharacterScene& scene,
                                         const std::vector<Pose>& poses, int width, int height,
                                         const Camera& camera);

// Frame k of the character: the head's frame k from `head` (phraseFrames), its net deformed
// onto the mesh. Keeps a reference to video and head: both must outlive it.
MeshVideoSampler characterFrames(const CharacterScene& scene, const VideoSampler& head);

}  // namespace articula::render
