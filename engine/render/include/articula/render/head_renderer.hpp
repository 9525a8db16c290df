#pragma once
// Draws a tessellated head (shaded skin, lips and a dark mouth interior), an optional
// wireframe of its control net, an optional heat-map overlay, and point markers, into
// whatever framebuffer is bound. Needs a current OpenGL 3.3 core context; owns its GL
// objects. Vertex layout matches Tessellator: 6 floats (position, normal) per vertex.
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "articula/render/camera.hpp"

namespace articula::render {

// How far (in normalized depth) the control net's lines are lifted towards the viewer so
// that they draw over the surface they lie on; picking uses the same allowance.
inline constexpr float kNetDepthBias = 0.002f;

struct Marker {
    glm::vec3 position{};
    glm::vec3 colour{1, 1, 0};
    float size = 9.0f;  // pixels
};

struct DrawOptions {
    bool surface = true;
    bool controlNet = false;
    bool markers = true;
    bool overlay = false;  // show the per-vertex heat map
    glm::vec3 background{0.20f, 0.22f, 0.25f};
    glm::vec3 netColour{0.35f, 0.85f, 1.0f};
    float surfaceAlpha = 1.0f;  // < 1 draws the surface translucent (onion skin)
    bool clear = true;
    // Skip the surface's back faces; right only when the inside cannot show (HeadScene::draw
    // decides with interiorVisibleFrom). Halves the triangles llvmpipe sets up.
    bool cullBackFaces = false;
};

class HeadRenderer {
  public:
    HeadRenderer();
    ~HeadRenderer();
    HeadRenderer(const HeadRenderer&) = delete;
    HeadRenderer& operator=(const HeadRenderer&) = delete;

    // The triangles of a Tessellator's su x sv sampling (vertex a + su*b).
    void setTopology(std::span<const std::uint32_t> indices, int su, int sv);
    void setVertices(std::span<const float> positionNormal);  // 6 floats per vertex
    // The surface colour as a width x height texture over (u, v): texel (a, b) is the colour
    // at u = a/width, v = b/(height-1), 3 floats each, display (gamma) values in 0..1.
    // Throws std::invalid_argument when the sizes do not match.
    void setAlbedo(std::span<const float> rgb, int width, int height);
    void setOverlay(std::span<const float> weights);  // 1 float per vertex, 0..1
    void setControlNet(std::span<const glm::dvec3> net, int nu, int nv);
    void setMarkers(std::span<const Marker> markers);

    void draw(const Camera& camera, int width, int height, const DrawOptions& options);

  private:
    unsigned program_ = 0, lineProgram_ = 0;
    unsigned vao_ = 0, vbo_ = 0, overlayVbo_ = 0, ibo_ = 0, albedoTexture_ = 0;
    float albedoScale_[2] = {1, 0}, albedoOffset_[2] = {0.5f, 0.5f};
    int su_ = 1, sv_ = 1;
    unsigned netVao_ = 0, netVbo_ = 0, netIbo_ = 0;
    unsigned markerVao_ = 0, markerVbo_ = 0;
    int indexCount_ = 0, vertexCount_ = 0, netIndexCount_ = 0, markerCount_ = 0;
    int netNu_ = 0, netNv_ = 0;  // the net whose line indices are uploaded
    long vertexBytes_ = -1;      // the vertex buffer's size
};

}  // namespace articula::render
