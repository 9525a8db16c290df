#pragma once
// Sharing poses between libraries (issue 3, item 6): import poses from another library on a
// net of the same size, and move a library's poses onto another head.
#include <string>
#include <vector>

#include "articula/head/pose_library.hpp"

namespace articula {

// What to do with an imported pose whose key `into` already has.
enum class MergeConflict { Keep, Replace };

struct MergeReport {
    std::vector<std::string> added;         // pose keys new to `into`
    std::vector<std::string> replaced;      // keys whose pose was replaced (Replace)
    std::vector<std::string> kept;          // keys whose pose in `into` was kept (Keep)
    std::vector<std::string> musclesAdded;  // muscles copied from `from` (used by its poses)
    // Same-named muscles whose definition (centre, sigma, mask, mirror) differs: the imported
    // poses then act through `into`'s definition. Not fatal.
    std::vector<std::string> warnings;
    // Fatal problems (net sizes differ, limits exceeded, a pose using a muscle `from` does
    // not define); when any is present `into` is left unchanged and the other lists are
    // empty.
    std::vector<std::string> errors;
};

// Imports every pose of `from` into `into` (in `from`'s order, new keys appended). Both nets
// must have the same nu x nv (orders may differ: amplitudes act on the control grid). A muscle
// an imported pose uses that `into` lacks is copied, with its mirror twin if it has one
// (mirrors of used muscles are copied too, since the pose moves them). Aliases and metadata
// are not merged. All or nothing: on any error `into` is unchanged.
MergeReport mergePoses(PoseLibrary& into, const PoseLibrary& from, MergeConflict onConflict);

// The library with its head replaced by `newHead`, muscles and poses kept (they are defined on
// the control grid, so they mean the same on any head with the same grid). Throws
// std::invalid_argument when the nets' sizes differ, naming both.
PoseLibrary retarget(const PoseLibrary& poses, const HeadModel& newHead);

}  // namespace articula
