#pragma once
// A head ready to draw: its tessellation, its colours (a texture over (u, v), made once) and
// the GL renderer, re-tessellated whenever the control net changes. Needs a current GL context.
#include <glm/vec2.hpp>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "articula/head/head_model.hpp"
#include "articula/render/head_renderer.hpp"
#include "articula/surface/tessellator.hpp"

namespace articula::render {

inline constexpr int kDefaultSamplesU = 320;
inline constexpr int kDefaultSamplesV = 240;
// The colour texture's texels over (u, v): the eyes' and lips' edges stay sharp at any
// tessellation (the face is at most ~700 px across in a video frame; u wraps all around).
inline constexpr int kAlbedoTexelsU = 1280;
inline constexpr int kAlbedoTexelsV = 960;

// A box of a viewport's pixels in GL's window convention: x to the right and y up from the
// viewport's lower left corner, [x0, x1) x [y0, y1).
struct PixelBox {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    bool operator==(const PixelBox&) const = default;
};

class HeadScene {
  public:
    explicit HeadScene(const HeadModel& head, int su = kDefaultSamplesU, int sv = kDefaultSamplesV);
    // Re-tessellates the deformed net (nu*nv, index i + nu*j) and uploads it.
    void setNet(std::span<const glm::dvec3> net);
    // Changes the sampling (e.g. coarser while dragging); keeps the last net.
    void setSampling(int su, int sv);
    // Draws with the renderer, culling back faces whenever the camera cannot see inside.
    // (Under a scissor box llvmpipe rasterizes only the triangles reaching into it: sending
    // only those was measured and gained nothing.)
    void draw(const Camera& camera, int width, int height, DrawOptions options);

    // What changed on screen since it was last drawn, for a width x height viewport seen by
    // camera, and from now on taken as drawn: the bounds of every triangle with a moved vertex,
    // at its old and its new place, 2 px wider, clipped to the viewport. A vertex has moved
    // when it is 0.05 px off on screen or its normal is off by a quarter of a colour level
    // (smaller moves add up until they count, so the screen is never further off). None when
    // nothing moved (or nothing on screen did); the whole viewport when nothing was marked
    // shown, the sampling changed since, or such a triangle reaches behind the camera. Only
    // the surface: markers and the control net are the caller's.
    std::optional<PixelBox> changedSinceShown(const Camera& camera, int width, int height);
    // The surface as it is now is what the screen shows (after drawing all of it).
    void markShown();

    HeadRenderer& renderer() { return *renderer_; }
    const Tessellator& tessellator() const { return tessellator_; }
    const std::vector<float>& vertices() const { return vertices_; }  // 6 floats a vertex
    const std::vector<glm::dvec3>& net() const { return net_; }
    const HeadModel& head() const { return head_; }

  private:
    HeadModel head_;
    Tessellator tessellator_;
    std::unique_ptr<HeadRenderer> renderer_;
    std::vector<float> vertices_;
    std::vector<glm::dvec3> net_;
    std::vector<std::uint32_t> indices_;  // the sampling's triangles, 3 vertices each
    std::vector<float> shown_;            // vertices_ at markShown() (empty: none)
    // changedSinceShown's scratch, per vertex: moved, in front of the camera (now and as
    // shown), its pixel now and as shown.
    std::vector<char> moved_, inFront_;
    std::vector<glm::vec2> now_, before_;
};

}  // namespace articula::render
