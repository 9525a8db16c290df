#include "jobs/viseme_thumbnails_job.hpp"

#include "articula/character/viseme_sets.hpp"
#include "articula/render/character_scene.hpp"

namespace articula::editor {

VisemeThumbnailsJob::VisemeThumbnailsJob(character::CharacterFile file,
                                         character::CharacterMesh mesh, std::string meshPath,
                                         int width, int height) {
    thread_ = std::thread([this, file = std::move(file), mesh = std::move(mesh),
                           meshPath = std::move(meshPath), width, height]() mutable {
        run(std::move(file), std::move(mesh), std::move(meshPath), width, height);
    });
}

VisemeThumbnailsJob::~VisemeThumbnailsJob() {
    thread_.join();
}

std::vector<VisemeThumbnail> VisemeThumbnailsJob::take() {
    std::lock_guard lock(mutex_);
    return std::move(thumbnails_);
}

std::string VisemeThumbnailsJob::error() const {
    std::lock_guard lock(mutex_);
    return error_;
}

void VisemeThumbnailsJob::run(character::CharacterFile file, character::CharacterMesh mesh,
                              std::string meshPath, int width, int height) {
    try {
        const std::vector<character::TargetRecipe> recipes =
            character::visemeTargets(file.library, character::VisemeSet::Oculus);
        const render::CharacterScene scene =
            render::characterScene(std::move(file), std::move(mesh), meshPath,
                                   render::ViewPreset::Front, render::CharacterFraming::Mouth);
        std::vector<Pose> poses;
        for (const auto& r : recipes) poses.push_back(r.pose);
        render::Camera camera = scene.camera;
        camera.distance *= 0.6f;  // the lips and chin fill a thumbnail
        std::vector<render::Image> images =
            render::renderCharacterStills(scene, poses, width, height, camera);
        std::vector<VisemeThumbnail> out;
        for (std::size_t k = 0; k < recipes.size(); ++k)
            out.push_back({recipes[k].name,
                           recipes[k].poses.empty() ? std::string() : recipes[k].poses[0].first,
                           std::move(images[k])});
        std::lock_guard lock(mutex_);
        thumbnails_ = std::move(out);
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
    }
    finished_ = true;
}

}  // namespace articula::editor
