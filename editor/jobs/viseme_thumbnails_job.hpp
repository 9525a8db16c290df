#pragma once
// The viseme strip's thumbnails (viewport/viseme_strip.cpp): the character at each of the 15
// Oculus visemes, its mouth framed, rendered on a worker thread with its own offscreen context
// (render/character_scene.hpp's renderCharacterStills) from copies of the character file (its
// library the document's as it was when the job started) and mesh.
#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/render/image.hpp"

namespace articula::editor {

struct VisemeThumbnail {
    std::string name;     // "viseme_PP"
    std::string poseKey;  // the library pose it is (the cue map's)
    render::Image image;
};

class VisemeThumbnailsJob {
  public:
    VisemeThumbnailsJob(character::CharacterFile file, character::CharacterMesh mesh,
                        std::string meshPath, int width, int height);
    ~VisemeThumbnailsJob();  // waits for the thread
    VisemeThumbnailsJob(const VisemeThumbnailsJob&) = delete;
    VisemeThumbnailsJob& operator=(const VisemeThumbnailsJob&) = delete;

    bool finished() const { return finished_; }
    // After finished(): the thumbnails in the Oculus order, or the error.
    std::vector<VisemeThumbnail> take();
    std::string error() const;

  private:
    void run(character::CharacterFile file, character::CharacterMesh mesh, std::string meshPath,
             int width, int height);
    std::atomic<bool> finished_{false};
    mutable std::mutex mutex_;
    std::vector<VisemeThumbnail> thumbnails_;
    std::string error_;
    std::thread thread_;
};

}  // namespace articula::editor
