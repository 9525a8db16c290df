#pragma once
// `articula render TEXT --character CHAR.json`: the user's own mesh as the renderer draws it.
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
#include "articula/render/image.hpp"
#include "articula/render/mesh_video.hpp"

namespace articula::cli {

struct CharacterVideo {
    // Held by pointer: the deformer keeps references to the file and the mesh, which must not
    // move when the CharacterVideo does.
    std::unique_ptr<character::CharacterFile> file;
    std::unique_ptr<character::CharacterMesh> mesh;
    std::unique_ptr<character::Deformer> deformer;
    render::MeshScene scene;  // part k is mesh.primitives[k]
    render::Camera camera;
    std::vector<std::string> notes;  // what was drawn differently than the file says, for stderr
};

// What the camera frames: the whole head, or a close-up of the mouth (the lips and chin).
enum class CharacterFraming { Face, Mouth };

// Throws character::CharacterError (the file, the mesh, a texture: exit 1).
CharacterVideo loadCharacterVideo(const std::string& characterPath, render::ViewPreset view,
                                  CharacterFraming framing = CharacterFraming::Face);

// The pose a still shows: a library pose by key, or an Oculus viseme by its name ("viseme_PP",
// or "PP") through the library's cue map. Throws character::CharacterError naming the key and
// what there is.
Pose characterStillPose(const CharacterVideo& video, const std::string& key);

// A still of the character in `pose` (4x multisampled), framed as the videos are.
render::Image renderCharacterStill(const CharacterVideo& video, const Pose& pose, int width,
                                   int height);

// Frame k of the character: the head's frame k from `head` (phraseFrames), its net deformed
// onto the mesh. Keeps a reference to video and head: both must outlive it.
render::MeshVideoSampler characterFrames(const CharacterVideo& video,
                                         const render::VideoSampler& head);

}  // namespace articula::cli
