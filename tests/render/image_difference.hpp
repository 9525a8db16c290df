#pragma once
// How far one rendered image is from a reference of the same size: the render tests' measure
// of "no visible loss" (viewport_quality_test, video_quality_test).
#include <algorithm>
#include <cstdlib>

#include "articula/render/image.hpp"

namespace articula::render::test {

struct Difference {
    double mean = 0;   // mean absolute difference per channel, in 8-bit levels
    double share = 0;  // fraction of pixels with a channel more than 24 levels off
};

inline Difference compare(const Image& a, const Image& b) {
    Difference d;
    std::size_t far = 0;
    for (std::size_t k = 0; k < a.rgb.size(); k += 3) {
        int worst = 0;
        for (int c = 0; c < 3; ++c) {
            const int e = std::abs(int(a.rgb[k + c]) - int(b.rgb[k + c]));
            d.mean += e;
            worst = std::max(worst, e);
        }
        far += worst > 24;
    }
    d.mean /= double(a.rgb.size());
    d.share = double(far) / double(a.rgb.size() / 3);
    return d;
}

}  // namespace articula::render::test
