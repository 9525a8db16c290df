#pragma once
// What an eye sees past the tessellated head: whether the surface hides a point (a control
// point for box-select, a muscle marker). Matches what is drawn: the mesh, not the exact
// surface.
//
// Built once per tessellated shape: the quads are grouped in blocks of up to 8 columns of one
// row band, with a bounding box per block and per band, so a segment tests the bands' boxes,
// the blocks of the bands it crosses and the triangles of the blocks it crosses.
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "articula/surface/tessellator.hpp"

namespace articula {

class SurfaceOcclusion {
  public:
    // vertices: sampling.evaluate()'s output (6 floats a vertex). Throws std::invalid_argument
    // when it does not have sampling.vertexCount()*6 floats.
    SurfaceOcclusion(const Tessellator& sampling, std::span<const float> vertices);

    // True when no triangle crosses the segment from eye to point short of the point by more
    // than tolerance (world units): a point on or just above the surface is visible, one
    // behind the lips or on the far side of the head is not.
    bool visible(const glm::dvec3& eye, const glm::dvec3& point, double tolerance) const;

  private:
    struct Box {
        glm::dvec3 lo, hi;
    };
    struct Block {
        Box box;
        int a0, a1;  // quads a0 <= a < a1 of its band
    };
    int su_ = 0, sv_ = 0;
    std::vector<glm::dvec3> points_;  // vertex a + su*b
    std::vector<Box> bands_;          // band b: the quads between sample rows b and b + 1
    std::vector<Block> blocks_;       // band b's blocks: [b * blocksPerBand_, ...)
    int blocksPerBand_ = 0;
};

}  // namespace articula
