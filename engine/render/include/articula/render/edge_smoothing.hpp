#pragma once
// Antialiasing after the fact, on the CPU: FXAA's method (Lottes, "FXAA 3.11") on a read-back
// frame. On llvmpipe, 4x multisampling costs about three times the whole frame of a
// character's mesh (and 2x nearly as much: the resolve, not the samples, is the cost), while
// this pass costs a few milliseconds, since it only works where the luma has an edge.
//
// Per pixel: skip it unless its 4-neighbourhood's luma range is an edge; find the edge's
// direction (horizontal or vertical) from the 3x3 second differences, walk along the edge
// both ways to its ends, and blend the pixel with its neighbour across the edge by how far it
// is from the nearer end (the staircase becomes a ramp); thin features blend by their 3x3
// contrast (the sub-pixel part). Reads the input, writes a new image: no pixel sees another's
// result.
#include <vector>

#include "articula/render/image.hpp"

namespace articula::render {

struct EdgeSmoothing {
    float edgeThreshold = 0.125f;      // an edge: local luma range over this share of its max
    float edgeThresholdMin = 0.0312f;  // and over this absolute luma (0..1): dark noise is not
    float subpixel = 0.75f;            // how much thin features blend (0 off .. 1 softest)
    int searchSteps = 10;              // pixels walked each way along an edge
};

// Returns the smoothed image (same size). Images under 3 pixels a side come back as they are.
Image smoothEdges(const Image& image, const EdgeSmoothing& settings = {});

// The same over a video's frames, one after another: a frame is smoothed again only where it
// differs from the last one, grown by how far a pixel's smoothing reads (its walk along an
// edge); elsewhere the last result stands. Each result equals smoothEdges(frame, settings)
// exactly. A video's still background, body and hair cost only the comparison.
class EdgeSmoother {
  public:
    explicit EdgeSmoother(const EdgeSmoothing& settings = {});
    Image smooth(const Image& frame);

  private:
    EdgeSmoothing settings_;
    Image last_, smoothed_;    // the last frame and its result
    std::vector<float> luma_;  // the last frame's luma
};

}  // namespace articula::render
