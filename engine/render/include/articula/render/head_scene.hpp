#pragma once
// A head ready to draw: its tessellation, its colours (a texture over (u, v), made once) and
// the GL renderer, re-tessellated whenever the control net changes. Needs a current GL context.
#include <memory>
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

class HeadScene {
  public:
    explicit HeadScene(const HeadModel& head, int su = kDefaultSamplesU, int sv = kDefaultSamplesV);
    // Re-tessellates the deformed net (nu*nv, index i + nu*j) and uploads it.
    void setNet(std::span<const glm::dvec3> net);
    // Changes the sampling (e.g. coarser while dragging); keeps the last net.
    void setSampling(int su, int sv);
    // Draws with the renderer, culling back faces whenever the camera cannot see inside.
    void draw(const Camera& camera, int width, int height, DrawOptions options);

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
};

}  // namespace articula::render
