#pragma once
// `articula render TEXT -o out.mp4 | frames/%05d.png`: the face speaking a phrase.
#include <string>

#include "articula/render/camera.hpp"
#include "phrase.hpp"

namespace articula::cli {

struct MotionOptions {
    PhraseOptions phrase;
    std::string output;
    int width = 720, height = 720;
    render::ViewPreset view = render::ViewPreset::Front;
    double fps = 30.0;
    bool caption = true;
    bool net = false;
    bool progress = true;  // only drawn when stderr is a terminal
};

int renderMotion(const MotionOptions& options);

}  // namespace articula::cli
