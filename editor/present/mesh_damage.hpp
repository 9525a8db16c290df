#pragma once
// What of the character's mesh changed on screen since it was last drawn: the damage box of
// the viewport while the character is posed (playback, a slider), as HeadScene's
// changedSinceShown is the built-in head's. Without it every posed frame redrew the whole
// canvas; with it only the box around the moving triangles is drawn again (scissored).
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <vector>

#include "articula/render/camera.hpp"
#include "articula/render/head_scene.hpp"  // PixelBox

namespace articula::editor {

class MeshDamage {
  public:
    // positions[p] are part p's vertices as drawn now (world space), triangles[p] its
    // triangles (3 indices each, < positions[p].size()). Returns the box (y up, as the
    // canvas's GL viewport) around every triangle with a vertex moved 0.05 px or more on
    // screen since shown, and the triangles around those (their normals follow), at their old
    // and new places, 2 px wider, clipped to the viewport; from then on those vertices count
    // as shown (smaller moves add up until they count). None when nothing moved; the whole
    // viewport when nothing was shown yet, the parts changed, or such a triangle reaches
    // behind the camera.
    std::optional<render::PixelBox> changedSinceShown(
        const render::Camera& camera, int width, int height,
        std::span<const std::vector<glm::vec3>> positions,
        std::span<const std::span<const std::uint32_t>> triangles);
    // Everything as it is now is on screen (after a whole redraw).
    void markShown(std::span<const std::vector<glm::vec3>> positions);
    void reset() { shown_.clear(); }

  private:
    std::vector<std::vector<glm::vec3>> shown_;
    std::vector<std::vector<char>> moved_;  // scratch: 1 moved, 2 next to a moved vertex
};

}  // namespace articula::editor
