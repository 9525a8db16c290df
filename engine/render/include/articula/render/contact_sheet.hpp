#pragma once
// A contact sheet: every pose of a library in one labelled image, so a user sees a library
// at a glance. Cells in the library's pose order (the alphabet's letters first, in
// alphabet order, then any other keys, rest first of all), each a close-up of the face with
// the key, the label and the mouth figures (opening / width / protrusion).
#include <cstddef>
#include <string>

#include "articula/head/pose_library.hpp"
#include "articula/render/camera.hpp"
#include "articula/render/image.hpp"

namespace articula::render {

struct ContactSheetOptions {
    int columns = 6;
    int cellWidth = 220;
    int cellHeight = 220;  // the face render; the caption goes below it
    ViewPreset view = ViewPreset::Front;
    std::string title;  // default: the library's name and language
};

// The sheet's largest side in pixels; larger sheets are refused before anything is allocated.
constexpr int kMaxContactSheetSide = 8192;

// The sheet's size in pixels for this many poses (64-bit: huge cells do not overflow).
struct SheetSize {
    long long width = 0, height = 0;
};
SheetSize contactSheetSize(std::size_t poseCount, const ContactSheetOptions& options);

// Renders headless (EGL). Sheets over kMaxContactSheetSide are an std::invalid_argument. Throws
// std::runtime_error (no GL, no font) or std::invalid_argument.
Image renderContactSheet(const PoseLibrary& library, const ContactSheetOptions& options = {});

// The close-up camera the sheet uses for a view.
Camera faceCloseUp(ViewPreset view);

}  // namespace articula::render
