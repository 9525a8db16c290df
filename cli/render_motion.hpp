#pragma once
// `articula render TEXT -o out.mp4 | frames/%05d.png`: the face speaking a phrase.
#include <string>

#include "articula/render/camera.hpp"
#include "phrase.hpp"

namespace articula::cli {

// How edges are smoothed: 4x multisampling (the built-in head's default), FXAA on the
// read-back frame (a character's default: llvmpipe's multisampling costs more than its whole
// frame), or not at all.
enum class Antialias { Default, Msaa, Fxaa, None };

struct MotionOptions {
    PhraseOptions phrase;
    std::string output;
    int width = 720, height = 720;
    render::ViewPreset view = render::ViewPreset::Front;
    double fps = 30.0;
    bool caption = true;
    bool net = false;
    bool progress = true;  // only drawn when stderr is a terminal
    // A character file (docs/CHARACTER.md): its own mesh speaks instead of the built-in head
    // (phrase.library is then the character file too: its fitted library).
    std::string character;
    bool mouthFraming = false;  // with a character: the mouth close up
    Antialias antialias = Antialias::Default;
};

int renderMotion(const MotionOptions& options);

}  // namespace articula::cli
