#pragma once
// Fast tessellation of the head surface into an indexed triangle mesh.
//
// Sampling: su x sv samples, sample (a, b) at u = a/su (the seam is sampled once) and
// v = b/(sv-1) (both ends). Vertex index a + su*b. Output per vertex: 6 floats,
// position xyz then unit normal xyz.
//
// The basis weights of every sample column and row are computed once in the constructor;
// evaluate() only contracts the net with them, separably (rows of the net in v first, then
// along u), so the per-frame cost is about 9*order multiply-adds per sample, done in float
// on 4, 8 or 16 samples at a time (SSE2, AVX2 or AVX-512, picked at run time).
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <vector>

#include "articula/surface/bspline_surface.hpp"

namespace articula {

inline constexpr int kFloatsPerVertex = 6;

namespace detail {  // the tessellator's SIMD kernel (tessellator.cpp)
struct TessellatorChunk {
    int column, width, weights, lanes;
};
struct TessellatorJob;
using TessellatorKernel = void (*)(const TessellatorJob&);
}  // namespace detail

class Tessellator {
  public:
    // Throws std::invalid_argument for a bad spec, su < 3 or sv < 2, or more than 4096
    // samples in either direction.
    Tessellator(SurfaceSpec spec, int su, int sv);

    // net: nu*nv control points (index i + nu*j). out: su*sv*6 floats. Allocates nothing
    // (except for a collapsed row, whose normals are redone exactly). Not reentrant.
    void evaluate(std::span<const glm::dvec3> net, std::span<float> out) const;
    std::vector<float> evaluate(std::span<const glm::dvec3> net) const;

    // Triangles (counter-clockwise seen from outside), welded across the u seam: the last
    // sample column connects to column 0. 6*su*(sv-1) indices.
    std::vector<std::uint32_t> triangleIndices() const;

    int su() const { return su_; }
    int sv() const { return sv_; }
    int vertexCount() const { return su_ * sv_; }
    const SurfaceSpec& spec() const { return spec_; }
    double sampleU(int a) const { return static_cast<double>(a) / su_; }
    double sampleV(int b) const { return static_cast<double>(b) / (sv_ - 1); }

  private:
    bool collapsedRow(std::span<const glm::dvec3> net, int j, double extent) const;
    void fixDegenerateRow(std::span<const glm::dvec3> net, int b, std::span<float> out) const;
    SurfaceSpec spec_;
    int su_, sv_;
    detail::TessellatorKernel kernel_;  // the widest the CPU supports
    int lanes_;                         // samples it computes at once
    int stride_;                        // u columns unrolled across the seam, padded to lanes_
    std::vector<int> columnOf_;         // [e]: net column of unrolled column e
    std::vector<detail::TessellatorChunk> chunks_;  // lanes_ samples of a row each
    std::vector<float> weights_;   // per chunk and column: lanes_ values, lanes_ d/du
    std::vector<float> wv_, dwv_;  // [b*orderV + k]
    std::vector<int> firstV_;      // [b]
    // Scratch; evaluate() must not run concurrently on one object.
    mutable std::vector<float> netF_;   // x, y, z blocks of nv rows of stride_ columns
    mutable std::vector<float> curve_;  // one sample row's v-contraction: 6 x stride_
    mutable std::vector<unsigned char> degenerateRow_;  // [b]
};

}  // namespace articula
