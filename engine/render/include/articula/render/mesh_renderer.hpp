#pragma once
// Draws a character's own triangle meshes (the user's file, deformed by the muscles), lit like
// the built-in head, each part with its material's base colour: a factor times an optional
// texture over the part's UVs (KHR_texture_transform applied), into whatever framebuffer is
// bound. Needs a current OpenGL 3.3 core context; owns its GL objects.
//
// Positions change every frame; normals follow them: the caller gives each part's rest normals
// (the file's, smooth across UV seams) and the renderer adds to them how the face normals'
// average moved (area-weighted vertex normals of the posed minus the rest positions), so at
// rest the file's shading is exact and a moving lip turns its shading with it.
#include <cstdint>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "articula/render/camera.hpp"

namespace articula::render {

// An RGBA8 image, rows top to bottom as glTF's UV origin (0, 0) is the top-left corner.
struct MeshTexture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;  // width*height*4, display (sRGB) values
};

enum class MeshAlpha { Opaque, Mask, Blend };  // glTF's alphaMode

struct MeshMaterial {
    glm::vec4 baseColour{1.0f};  // display values (glTF's linear factor is converted by the caller)
    int texture = -1;            // index from MeshRenderer::addTexture, or -1
    glm::mat3 uvTransform{1.0f};  // KHR_texture_transform: uv' = (M * (u, v, 1)).xy
    MeshAlpha alpha = MeshAlpha::Opaque;
    float alphaCutoff = 0.5f;  // for Mask
    bool doubleSided = false;
};

// How a part's vertices may move between frames, for MeshRenderer::simplifyRigid: the vertices
// of one group move together rigidly (group 0: they stand still); kOwnMotion: each moves on its
// own, and no triangle touching one is simplified.
inline constexpr std::uint8_t kOwnMotion = 255;

// One drawable part: fixed topology and UVs, positions set per frame.
struct MeshPartData {
    std::span<const glm::vec3> positions;      // rest positions, n
    std::span<const glm::vec3> normals;        // n, or empty: computed from the rest positions
    std::span<const glm::vec2> uvs;            // n, or empty (the material's factor alone)
    std::span<const std::uint32_t> triangles;  // 3 per triangle, each < n
    MeshMaterial material;
    // The part is a closed surface wound counter-clockwise seen from outside (its back faces
    // are always hidden): they are skipped whatever the material's doubleSided says, half the
    // triangles llvmpipe sets up.
    bool closed = false;
    // n motion groups (kOwnMotion or a group), or empty: every vertex moves on its own.
    std::span<const std::uint8_t> motionGroups{};
};

struct MeshDrawOptions {
    glm::vec3 background{0.20f, 0.22f, 0.25f};
    bool clear = true;
};

// The area-weighted vertex normals of a triangle mesh (unit length; a vertex on no
// triangle gets (0, 0, 0)). Triangles must index < positions.size().
std::vector<glm::vec3> vertexNormals(std::span<const glm::vec3> positions,
                                     std::span<const std::uint32_t> triangles);

class MeshRenderer {
  public:
    MeshRenderer();
    ~MeshRenderer();
    MeshRenderer(const MeshRenderer&) = delete;
    MeshRenderer& operator=(const MeshRenderer&) = delete;

    // Throws std::invalid_argument when the sizes do not match (rgba != width*height*4).
    int addTexture(const MeshTexture& texture);
    // Throws std::invalid_argument for mismatched arrays, an index out of range, or a texture
    // index that was not added. Returns the part's index.
    int addPart(const MeshPartData& part);
    // New positions for a part (same count as its rest positions); normals follow them.
    void setPositions(int part, std::span<const glm::vec3> positions);
    int partCount() const { return static_cast<int>(parts_.size()); }
    // The triangles draw() sets up now, over every part.
    std::size_t drawnTriangles() const;

    // Draws, of each part's triangles whose three vertices share one motion group (not
    // kOwnMotion), a simplified copy (meshoptimizer's edge collapses) that stays within
    // `maxError` (world units) of them, each group's open border and the seams to the moving
    // triangles kept vertex for vertex, so nothing cracks. Vertices, UVs and normals are
    // unchanged (normals still come from the full triangles); a texture may slide where an edge
    // collapses across it. llvmpipe sets up every triangle it is given: fewer is faster. Call
    // before cullOutsideView; a new call starts again from the full triangles (a negative
    // error: leaves them so). Returns the triangles drawn now (before culling).
    std::size_t simplifyRigid(float maxError);

    // Leaves out of each part the triangles that lie wholly outside what `camera` sees at
    // `aspect`, the view grown by `margin` (world units) on every side, at the rest positions:
    // a posed vertex that moves less than the margin cannot bring a left-out triangle into
    // view. Also the triangles of group 0 (they stand still) that face away from the camera, in
    // parts whose back faces are culled (closed, or single-sided): they can never be seen. For
    // a fixed camera (a video): llvmpipe sets up every triangle it is given, seen or not. Until
    // called, every triangle is drawn; a new call replaces the last (after simplifyRigid, if
    // at all).
    void cullOutsideView(const Camera& camera, float aspect, float margin);

    // For a fixed camera (a video): draws once, into a picture of its own (RGBA8 colour and
    // 24-bit depth, width x height), the triangles that can never change: in the parts that are
    // not blended, those whose vertices, and every triangle around those, stand still (group 0),
    // so their positions and normals stay the rest ones. From then on a draw() with the same
    // camera, size and options (clearing), into a single-sampled framebuffer of those formats
    // (Framebuffer's), starts from a copy of that picture instead of a clear and sets up only
    // the other triangles: llvmpipe shades a still body, hair and the back of a head once, not
    // every frame. Anything else draws every triangle, as before. Call after simplifyRigid and
    // cullOutsideView (each drops the picture); a setPositions that moves a still vertex drops
    // it too. Returns the triangles the picture holds (0: none, and no picture is kept).
    std::size_t keepStill(const Camera& camera, int width, int height,
                          const MeshDrawOptions& options = {});
    // The triangles in the kept picture (0 when there is none).
    std::size_t stillTriangles() const;

    // Opaque and masked parts first (closed opaque ones before the rest), then blended ones
    // without depth writes.
    void draw(const Camera& camera, int width, int height, const MeshDrawOptions& options = {});

  private:
    struct Part {
        unsigned vao = 0, positionVbo = 0, normalVbo = 0, uvVbo = 0, ibo = 0;
        int indexCount = 0;  // drawn (after cullOutsideView)
        // keepStill: the first stillCount of the drawn indices are in the still picture; the
        // vertices they use (checked by setPositions).
        int stillCount = 0;
        std::vector<std::uint32_t> stillVertices;
        std::vector<std::uint32_t> drawn;  // the indices uploaded (in draw order)
        bool hasUv = false, closed = false;
        MeshMaterial material;
        std::vector<std::uint32_t> triangles;   // all of them: the normals
        std::vector<std::uint32_t> simplified;  // what simplifyRigid left: culled from, drawn
        std::vector<std::uint8_t> motionGroups;
        std::vector<glm::vec3> rest;                          // rest positions
        std::vector<glm::vec3> restNormals, restFaceNormals;  // file normals; computed at rest
        std::vector<glm::vec3> normals;                       // scratch
    };
    // Draws indices [first, first + count) of the part's drawn ones.
    void drawPart(const Part& part, int first, int count);
    // The opaque and masked parts (closed opaque ones first): all their drawn indices, or
    // those after the still ones (movingOnly) or only the still ones (stillOnly).
    void drawSolid(bool movingOnly, bool stillOnly);
    // Whether a draw with these may start from the still picture (and the copy was made).
    bool startFromStill(const glm::mat4& view, const glm::mat4& projection, int width, int height,
                        const MeshDrawOptions& options);
    void dropStill();
    // The state every pass starts from (the depth test, culling, the camera's uniforms), and
    // what it leaves (no culling, nothing bound).
    void beginFrame(const Camera& camera, float aspect, bool clear, const glm::vec3& background);
    void endFrame();
    static void uploadIndices(Part& part, const std::vector<std::uint32_t>& triangles);
    struct StillPicture {
        unsigned fbo = 0, colour = 0, depth = 0;
        int width = 0, height = 0;
        glm::mat4 view{1.0f}, projection{1.0f};
        glm::vec3 background{0.0f};
    };
    StillPicture still_;  // fbo 0: none
    // [masked * 2 + one-sided]: lit on both sides or the front only, discarding or not.
    unsigned programs_[4] = {0, 0, 0, 0};
    std::vector<unsigned> textures_;
    std::vector<Part> parts_;
};

}  // namespace articula::render
