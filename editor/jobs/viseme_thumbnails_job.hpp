#pragma once
// The viseme strip's thumbnails (viewport/viseme_strip.cpp): the character at each of the 15
// Oculus visemes, its mouth framed, rendered on a worker thread with its own offscreen context
// (render/character_scene.hpp's renderCharacterStills) from copies of the character file (its
// library the document's as it was when the job started) and mesh.
#include <string>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/render/image.hpp"
#include "jobs/background_job.hpp"

namespace articula::editor {

struct VisemeThumbnail {
    std::string name;     // "viseme_PP"
    std::string poseKey;  // the library pose it is (the cue map's)
    render::Image image;
};

struct VisemeThumbnailsInput {
    character::CharacterFile file;  // its library the document's when the job started
    character::CharacterMesh mesh;
    std::string meshPath;
    int width = 0, height = 0;
};

// Its result: the thumbnails in the Oculus order (take() after finished()).
class VisemeThumbnailsJob
    : public BackgroundJob<VisemeThumbnailsInput, std::vector<VisemeThumbnail>> {
  public:
    VisemeThumbnailsJob(character::CharacterFile file, character::CharacterMesh mesh,
                        std::string meshPath, int width, int height);  // starts the thread
    std::vector<VisemeThumbnail> take() { return takeResult(); }
};

}  // namespace articula::editor
