#pragma once
// A character's own mesh speaking, as video frames: the same loop as the built-in head's
// (video_render.hpp: EGL offscreen, captions, the queued sink), drawing a MeshScene whose
// moving parts the sampler gives for each frame. `articula render TEXT --character` uses it.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <vector>

#include "articula/render/camera.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/mesh_renderer.hpp"
#include "articula/render/video_render.hpp"

namespace articula::render {

struct MeshScenePart {
    std::vector<glm::vec3> positions, normals;  // rest; normals may be empty
    std::vector<glm::vec2> uvs;                 // may be empty
    std::vector<std::uint32_t> triangles;
    MeshMaterial material;
    bool closed = false;                       // MeshPartData::closed
    std::vector<std::uint8_t> motionGroups{};  // MeshPartData::motionGroups (may be empty)
};

struct MeshScene {
    std::vector<MeshTexture> textures;
    std::vector<MeshScenePart> parts;
    // How far (world units) any vertex may move from its rest place: renderMeshVideo leaves out
    // the triangles further than that outside the view (MeshRenderer::cullOutsideView);
    // negative draws every triangle.
    float motionBound = -1.0f;
    // How far (pixels of the video, at the camera's target distance) renderMeshVideo may draw
    // the parts' rigid groups from their own triangles (MeshRenderer::simplifyRigid); negative
    // draws the file's triangles.
    float simplifyPixels = -1.0f;
    // Whether renderMeshVideo draws the triangles that never change once, and each frame
    // only the others over a copy of them (MeshRenderer::keepStill; single-sampled only).
    bool keepStill = true;
};

// What a sampler gives for frame k.
struct MeshFrameContent {
    // Per part, its posed positions, or empty where the part stands still this frame.
    std::vector<std::vector<glm::vec3>> positions;
    std::size_t captionOffset = 0, captionLength = 0;  // bytes of VideoSettings::captionText
};

using MeshVideoSampler = std::function<void(std::size_t frame, MeshFrameContent& content)>;

// The camera that frames a face: `target` (between the eyes and the mouth, say) in the
// middle of the picture, a head of `headHeight` filling about 70% of it, seen as `view` from
// the front (+z, glTF's forward).
Camera faceCamera(const glm::vec3& target, float headHeight, ViewPreset view);

// The height (world units) of one of `height` pixel rows at the camera's target distance.
float pixelSize(const Camera& camera, int height);

// As renderVideo: frames 0..frames-1 into sink, then sink.finish(); false when progress
// cancelled. settings.multisamples, caption, queueDepth, width and height are used (not
// view, controlNet, sampling). Throws std::runtime_error (no GL, a texture, the sink) or
// std::invalid_argument (size, a part's arrays).
bool renderMeshVideo(const MeshScene& scene, const Camera& camera, const VideoSettings& settings,
                     std::size_t frames, const MeshVideoSampler& sampler, FrameSink& sink,
                     const VideoProgress& progress = {}, VideoTimes* times = nullptr);

}  // namespace articula::render
