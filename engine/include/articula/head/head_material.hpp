#pragma once
// Per-sample surface colour of a head: skin, redder lips, a dark mouth interior. A function of
// (u, v) only, derived from the head's lip landmarks, so it follows the surface as poses
// deform it and works for any library's head that carries the landmarks.
#include <vector>

#include "articula/head/head_model.hpp"
#include "articula/surface/tessellator.hpp"

namespace articula {

struct HeadColours {
    float skin[3] = {0.86f, 0.66f, 0.55f};
    float lip[3] = {0.72f, 0.36f, 0.36f};
    float cavity[3] = {0.16f, 0.035f, 0.04f};
    float sclera[3] = {0.92f, 0.90f, 0.86f};
    float iris[3] = {0.28f, 0.42f, 0.55f};
    float brow[3] = {0.36f, 0.24f, 0.17f};
};

// RGB per vertex of the tessellator's sampling (3 floats per vertex, vertex a + su*b).
// Without the lip landmarks the head is all skin; eyes and brows are painted around the
// optional eye landmarks.
std::vector<float> headAlbedo(const HeadModel& head, const Tessellator& sampling,
                              const HeadColours& colours = {});

}  // namespace articula
