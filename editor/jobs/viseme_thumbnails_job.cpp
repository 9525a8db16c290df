#include "jobs/viseme_thumbnails_job.hpp"

#include "articula/character/viseme_sets.hpp"
#include "articula/render/character_scene.hpp"

namespace articula::editor {

namespace {

std::vector<VisemeThumbnail> renderThumbnails(const VisemeThumbnailsInput& input, JobControl&) {
    const std::vector<character::TargetRecipe> recipes =
        character::visemeTargets(input.file.library, character::VisemeSet::Oculus);
    const render::CharacterScene scene =
        render::characterScene(input.file, input.mesh, input.meshPath, render::ViewPreset::Front,
                               render::CharacterFraming::Mouth);
    std::vector<Pose> poses;
    for (const auto& r : recipes) poses.push_back(r.pose);
    render::Camera camera = scene.camera;
    camera.distance *= 0.6f;  // the lips and chin fill a thumbnail
    std::vector<render::Image> images =
        render::renderCharacterStills(scene, poses, input.width, input.height, camera);
    std::vector<VisemeThumbnail> out;
    for (std::size_t k = 0; k < recipes.size(); ++k)
        out.push_back({recipes[k].name,
                       recipes[k].poses.empty() ? std::string() : recipes[k].poses[0].first,
                       std::move(images[k])});
    return out;
}

}  // namespace

VisemeThumbnailsJob::VisemeThumbnailsJob(character::CharacterFile file,
                                         character::CharacterMesh mesh, std::string meshPath,
                                         int width, int height)
    : BackgroundJob(VisemeThumbnailsInput{std::move(file), std::move(mesh), std::move(meshPath),
                                          width, height},
                    &renderThumbnails) {}

}  // namespace articula::editor
