#pragma once
// Dynamic time warping of two feature sequences in time and memory linear in their length
// (multi-resolution, after Salvador & Chan's FastDTW):
//   1. both sequences are halved (pairs of frames averaged) until the shorter one has at
//      most `coarsestFrames` frames; there the full DTW is run;
//   2. the path found is projected one level finer (each cell becomes its 2x2 block) and
//      widened by `radius` frames in both directions; the DTW of that level runs inside this
//      window only, and so on down to the original frames.
// The window always holds the projected path, which is connected from (0,0) to (n-1,m-1) at
// every level, so a path through the window exists and the result is never "no path". Cells
// per level are about (2 * radius + 2) * (n + m), so 60 s at 10 ms with radius 12 is under
// half a million cells (2 MB). The band can miss the true path only when the coarse levels
// misalign by more than `radius` frames; the aligner's anchors (forced_alignment.hpp) split a
// long take where the animator fixed a boundary, which bounds that error again.
//
// Steps: (i-1,j-1) with twice the local cost, (i-1,j) and (i,j-1) with the local cost (the
// symmetric step pattern, so a path's cost does not favour the diagonal); the local cost is
// the Euclidean distance between the frames.
//
// The slope is bounded (issue 21: unbounded, a word the recording says unlike the reference
// collapsed to one frame while its neighbours stretched): a straight run of steps along one
// sequence is at most `maxRun` steps long and then takes a diagonal, so a stretch of either
// sequence maps onto at least 1 / (maxRun + 1) of its length in the other. Runs through quiet
// frames (WarpQuiet: the pauses one side has and the other lacks) and along the first row and
// column are free. Where no bounded path exists inside a level's window, that level takes the
// unbounded one (which always does).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace articula {

// Frames of equal dimension, row-major.
struct FeatureMatrix {
    std::size_t frames = 0, dimension = 0;
    std::vector<float> values;
    const float* row(std::size_t k) const { return values.data() + k * dimension; }
};

struct WarpOptions {
    std::size_t radius = 12;
    std::size_t coarsestFrames = 160;
    std::size_t maxRun =
        2;  // 0: unbounded; 3: each sequence at least a quarter of the other's pace
};

// Frames where a straight run is free, per sequence (empty: none; else one per frame).
struct WarpQuiet {
    std::vector<bool> a, b;
};

struct WarpCell {
    std::uint32_t a = 0, b = 0;  // frame of the first and of the second sequence
    float cost = 0.0f;           // local cost (distance) of this cell
};

// The cells of the best path from (0,0) to (a.frames-1, b.frames-1), in order, each step one
// of the three above. Throws std::invalid_argument when a sequence is empty or the dimensions
// differ, or a quiet mask is neither empty nor one per frame. `cellsVisited` (when not null)
// receives the DP cells computed over all levels.
std::vector<WarpCell> warpPath(const FeatureMatrix& a, const FeatureMatrix& b,
                               const WarpOptions& options = {}, std::size_t* cellsVisited = nullptr,
                               const WarpQuiet* quiet = nullptr);

}  // namespace articula
