#pragma once
// The mouth sets other lip-sync tools speak in, and a library's mapping of its poses onto
// them (docs/CUES.md): plain data, part of a PoseLibrary (the optional "cue_map" key,
// poses/FORMAT.md). Cue files are written in a set (speech/cue_writer.hpp) and read back
// into poses through the mapping's representatives (speech/cue_source.hpp).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace articula {

enum class MouthSet {
    Rhubarb,  // Preston Blair / Hanna-Barbera shapes as Rhubarb Lip Sync names them: A-F, G, H, X
    Oculus    // the 15 Oculus / Meta visemes: sil PP FF TH DD kk CH SS nn RR aa E ih oh ou
};

// "rhubarb", "oculus".
std::string_view mouthSetName(MouthSet set);
std::optional<MouthSet> parseMouthSet(std::string_view name);
// The set's shapes in its documented order (Rhubarb A..H then X; Oculus sil..ou).
const std::vector<std::string>& mouthShapes(MouthSet set);
bool isMouthShape(MouthSet set, std::string_view shape);
// The shape a mouth at rest shows: X (Rhubarb), sil (Oculus).
std::string_view idleShape(MouthSet set);
// The shape of a bilabial closure (p b m): "A" (Rhubarb), "PP" (Oculus).
std::string_view closedShape(MouthSet set);

// One set's mapping. Writing cues reads shapeOfPose (every pose the track shows needs one);
// reading cues reads poseOfShape (the pose that stands for each shape of the set).
struct MouthMapping {
    std::map<std::string, std::string> shapeOfPose;  // pose key -> shape
    std::map<std::string, std::string> poseOfShape;  // shape -> representative pose key
    bool operator==(const MouthMapping&) const = default;
};

struct CueMap {
    std::map<MouthSet, MouthMapping> sets;  // absent set: the library has no mapping to it
    const MouthMapping* find(MouthSet set) const;
    bool empty() const { return sets.empty(); }
    bool operator==(const CueMap&) const = default;
};

// What the library's pose edits do to the map, so that a saved library still loads: a
// renamed pose keeps its shapes under the new key; a deleted pose loses its shape, and a
// shape it stood for is read back as `rest` instead.
void renamePoseInCueMap(CueMap& map, const std::string& from, const std::string& to);
void forgetPoseInCueMap(CueMap& map, const std::string& key);

}  // namespace articula
