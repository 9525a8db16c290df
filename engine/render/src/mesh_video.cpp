#include "articula/render/mesh_video.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "articula/render/offscreen_context.hpp"
#include "frame_loop.hpp"

namespace articula::render {

Camera faceCamera(const glm::vec3& target, float headHeight, ViewPreset view) {
    Camera camera = Camera::preset(view);
    camera.target = target;
    // The picture is 2 d tan(fovY / 2) high at distance d: a head filling 70% of it.
    camera.distance = headHeight / (0.7f * 2.0f * std::tan(camera.fovY / 2.0f));
    return camera;
}

float pixelSize(const Camera& camera, int height) {
    return 2.0f * camera.distance * std::tan(camera.fovY / 2.0f) / float(std::max(height, 1));
}

bool renderMeshVideo(const MeshScene& scene, const Camera& camera, const VideoSettings& s,
                     std::size_t frames, const MeshVideoSampler& sampler, FrameSink& sink,
                     const VideoProgress& progress, VideoTimes* times) {
    VideoTimes local;
    VideoTimes& t = times ? *times : local;
    t = {};
    const auto start = std::chrono::steady_clock::now();
    const auto context = OffscreenContext::create();
    Framebuffer framebuffer(s.width, s.height, s.multisamples);
    MeshRenderer renderer;
    for (const auto& texture : scene.textures) renderer.addTexture(texture);
    for (const auto& p : scene.parts)
        renderer.addPart(
            {p.positions, p.normals, p.uvs, p.triangles, p.material, p.closed, p.motionGroups});
    if (scene.simplifyPixels >= 0.0f)
        renderer.simplifyRigid(scene.simplifyPixels * pixelSize(camera, s.height));
    if (scene.motionBound >= 0.0f)
        renderer.cullOutsideView(camera, float(s.width) / float(s.height), scene.motionBound);
    if (scene.keepStill && s.multisamples == 0)
        renderer.keepStill(camera, s.width, s.height, {.background = s.background});
    MeshFrameContent content;
    FrameLoop loop;
    loop.sample = [&](std::size_t k) {
        content.positions.assign(scene.parts.size(), {});
        sampler(k, content);
        for (std::size_t p = 0; p < content.positions.size() && p < scene.parts.size(); ++p)
            if (!content.positions[p].empty())
                renderer.setPositions(static_cast<int>(p), content.positions[p]);
        return CaptionSpan{content.captionOffset, content.captionLength};
    };
    loop.draw = [&] { renderer.draw(camera, s.width, s.height, {.background = s.background}); };
    const bool complete =
        runFrameLoop(s, framebuffer, frames, loop, sink, progress, t, times != nullptr);
    t.total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return complete;
}

}  // namespace articula::render
