#pragma once
// The speaking head as glTF 2.0 (docs/GLTF.md): one mesh (positions, normals, UV = (u, v),
// the head's colours as a base-colour texture over (u, v)), one morph target per pose and an
// animation of the morph weights that follows the timeline, so Blender, three.js, Godot or
// Unity play the phrase.
//
// Morph targets blend linearly in x, y, z, while the model blends muscle amplitudes in
// spherical coordinates (MODEL.md §3, §5): between two poses the glTF mesh and ours differ
// (linearMorphError measures by how much). `bake` trades size for exactness: one target per
// frame (t = k/fps, and the end), each the exact mesh of that frame, the weights a one-hot
// ramp from frame to frame, so the file is exact at every frame and a linear blend of two
// exact neighbours in between.
#include <cstddef>
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "articula/head/pose_library.hpp"
#include "articula/speech/timeline.hpp"

namespace articula {

enum class GltfContainer {
    Binary,  // .glb: one file, JSON chunk and binary chunk
    Text,    // .gltf: JSON with the buffer embedded as a base64 data URI
};

struct GltfExportOptions {
    GltfContainer container = GltfContainer::Binary;
    int su = 160, sv = 120;  // mesh samples (as `articula mesh`): (su + 1) * sv vertices
    bool allPoses = false;   // a target for every pose of the library (ignored when baked)
    bool bake = false;       // one exact target per frame instead of one per pose
    double fps = 30.0;       // frames of `bake` and of the sampled weights (dominance blend)
    std::string animationName = "speech";
    // Called with the fraction done (0..1) as the export proceeds; returning false cancels
    // it (writeGltf then throws GltfExportCancelled and writes nothing).
    std::function<bool(double)> progress;
};

// The morph data (targets x vertices) or the animation (keys x targets) would exceed these:
// refused before anything large is allocated.
inline constexpr std::size_t kMaxGltfTargetVertices = std::size_t(1) << 24;  // ~400 MB
inline constexpr std::size_t kMaxGltfWeightValues = std::size_t(1) << 24;

struct GltfExportCancelled : std::runtime_error {
    GltfExportCancelled() : std::runtime_error("export cancelled") {}
};

struct GltfExportSummary {
    int vertices = 0;
    int triangles = 0;
    std::vector<std::string> targetNames;  // pose keys, or "frame_00012" when baked
    std::size_t keyFrames = 0;             // animation keys
    std::string interpolation;             // LINEAR, STEP or CUBICSPLINE
    double duration = 0.0;                 // seconds, the last key's time
};

// The mesh's morph targets and animation keys, without writing anything: what writeGltf
// will put in the file. Throws std::invalid_argument for bad options (su, sv as the
// tessellator; fps not finite in [1, 1000]) and std::length_error when a limit above is
// exceeded.
GltfExportSummary planGltf(const PoseLibrary& library, const Timeline& timeline,
                           const GltfExportOptions& options);

// Writes the file to `out`. Throws as planGltf, GltfExportCancelled, and std::runtime_error
// when the stream fails.
GltfExportSummary writeGltf(std::ostream& out, const PoseLibrary& library, const Timeline& timeline,
                            const GltfExportOptions& options);

// The timeline as keyed weights of the library's poses, as writeGltf animates them (and the
// character export, character/character_export.hpp): the key times and glTF interpolation
// its blend mode calls for (LINEAR at the sounds' boundaries for Linear, STEP for Hold,
// CUBICSPLINE with zero tangents for Eased: all exact; LINEAR sampled at `fps` for Dominance)
// and, per key, one weight per library pose (CUBICSPLINE: in-tangents, values, out-tangents,
// each one value per pose). Throws as planGltf.
struct PoseWeightTrack {
    std::vector<double> times;
    std::string interpolation;
    std::vector<float> weights;
};
PoseWeightTrack poseWeightTrack(const PoseLibrary& library, const Timeline& timeline, double fps);

// An animation name for a phrase, so several exported phrases keep their names side by side
// (Blender names the action after it): the text with every run of white space one space,
// trimmed, cut at a character boundary to at most 64 bytes ("…" marks a cut); "speech" when
// nothing is left.
std::string gltfAnimationName(std::string_view text);

struct MorphBlendError {
    double maxError = 0.0;  // head units: the largest distance of a vertex from the model's
    double time = 0.0;      // at this time of the timeline
    double headHeight = 0;  // the rest mesh's extent in y, for a relative figure
    std::size_t frames = 0;
};

// The largest distance, over the frames t = k/fps of the timeline and over the vertices of
// an su x sv mesh, between the model's mesh (amplitudes blended, then the net converted to
// x, y, z) and the linear blend of the poses' meshes that glTF morph targets give.
MorphBlendError linearMorphError(const PoseLibrary& library, const Timeline& timeline, int su,
                                 int sv, double fps);

}  // namespace articula
