#pragma once
// An orthographic front view of the character (looking along -z, y up): per pixel the most
// forward z of the skin and of the eyes. The landmarks are found on it.
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

#include "articula/character/character_mesh.hpp"

namespace articula::character {

struct DepthMap {
    double x0 = 0, y0 = 0,
           pixel = 1;  // pixel (c, r) centre: x0 + (c + .5) pixel, y0 + (r + .5) pixel
    int width = 0, height = 0;
    static constexpr float kEmpty = -std::numeric_limits<float>::infinity();
    std::vector<float> skin, eyes;  // row-major, r = 0 at the bottom
    float skinAt(int c, int r) const { return skin[std::size_t(r) * width + c]; }
    float eyesAt(int c, int r) const { return eyes[std::size_t(r) * width + c]; }
    double xOf(int c) const { return x0 + (c + 0.5) * pixel; }
    double yOf(int r) const { return y0 + (r + 0.5) * pixel; }
    int column(double x) const { return int((x - x0) / pixel); }
    int row(double y) const { return int((y - y0) / pixel); }
};

// Rasterizes the skin and eye primitives whose vertices reach above minY, over [x0, x1] x [y0, y1].
DepthMap renderDepthMap(const CharacterMesh& mesh, double x0, double x1, double y0, double y1,
                        double pixel);

}  // namespace articula::character
