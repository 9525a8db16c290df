#pragma once
// Fast tessellation of the head surface into an indexed triangle mesh.
//
// Sampling: su x sv samples, sample (a, b) at u = a/su (the seam is sampled once) and
// v = b/(sv-1) (both ends). Vertex index a + su*b. Output per vertex: 6 floats,
// position xyz then unit normal xyz.
//
// The basis weights of every sample column and row are computed once in the constructor;
// evaluate() only contracts the net with them, separably (rows of the net in v first, then
// along u), so the per-frame cost is about 9*order multiply-adds per sample.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "articula/bspline_surface.hpp"

namespace articula {

inline constexpr int kFloatsPerVertex = 6;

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
    struct USpan {  // a run of sample columns sharing the same non-zero basis functions
        int begin, end, first;
    };
    void fixDegenerateRow(std::span<const glm::dvec3> net, int b, std::span<float> out,
                          float degenerate2) const;
    SurfaceSpec spec_;
    int su_, sv_;
    std::vector<USpan> uSpans_;
    std::vector<float> wu_, dwu_;  // [k*su + a]
    std::vector<float> wv_, dwv_;         // [b*orderV + k]
    std::vector<int> firstV_;             // [b]
    // Scratch for one sample row; evaluate() must not run concurrently on one object.
    mutable std::vector<float> curve_, row_;
};

}  // namespace articula
