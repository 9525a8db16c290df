#pragma once
// The undoable edits of a pose library (command.hpp), one factory per user action. The editor
// changes a document only by pushing these on its UndoStack (document.hpp):
//
//     std::string why;
//     if (!doc.push(makeRenameMuscle("jaw", "jaw_open"), &why)) showError(why);
//
// Every command checks its inputs in canRun() against the library it is about to run on, so
// a refusal never changes anything and always says why, e.g.
//     There is no muscle "jaw" in the library.
//     A muscle named "jaw_open" already exists.
//     Sigma must be > 0, got -1.
// Values follow the loader's rules, library_rules.hpp (the same functions check both), so a
// library edited only through commands stays valid and saves and loads back: names and keys
// 1..128 characters without control characters or edge spaces; numbers finite; amplitudes
// |alpha0|, |beta0| <= 20, |r0| <= 6; sigma in [0.01, 256]; muscle centres i in [0, nu),
// j in [0, nv - 1]; masks within the net (a columns range may wrap: first > last); times in
// seconds <= 60, durations > 0, minHold and pauses >= 0. A refusal is the rule's message as a
// sentence: "The duration must be > 0 seconds, got 0."
//
// Mirror twins (Muscle::mirrorOf) take their geometry and amplitudes from their source
// (muscle_field.hpp), so commands that would set a twin's centre, sigma, mask or pose
// amplitudes directly refuse and name the source to edit instead.
//
// Commands marked "coalesces" merge with the next command of the same kind on the same target
// inside an UndoStack group, so one slider or mouse drag stays one small command.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "articula/editing/command.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/surface/spherical.hpp"

namespace articula {

// ---- Pose activations ----------------------------------------------------------------------

// Sets muscle's activation (alpha0, beta0, r0 and the optional sigma override) in the pose.
// Coalesces (same pose and muscle). Refuses a mirror twin, values the rules refuse (above),
// and a pose that keeps the previous shape (keepsPrevious: its muscles are ignored; so do
// makePastePose and makeRecordFaceAsPose).
std::unique_ptr<Command> makeSetActivation(std::string poseKey, std::string muscle,
                                           MuscleActivation value);

// Returns the muscle to rest in the pose (removes its entry). Refuses when it is at rest.
std::unique_ptr<Command> makeResetMuscle(std::string poseKey, std::string muscle);

// Replaces all activations of an existing pose with `activations` (a copied pose's muscles).
// Every named muscle must exist in this library and not be a mirror twin.
std::unique_ptr<Command> makePastePose(std::string poseKey,
                                       std::map<std::string, MuscleActivation> activations);

// "Record current face as letter…": sets the pose's activations from the face's current
// amplitudes, creating the pose (at the end of the list) when the key has none yet.
// Entries of mirror twins are dropped (they follow their source), and so are entries at rest
// (all three amplitudes 0 and no sigma override). Unknown muscles are refused.
std::unique_ptr<Command> makeRecordFaceAsPose(std::string poseKey,
                                              std::map<std::string, MuscleActivation> amplitudes);
// The same from per-muscle amplitudes indexed like library.muscles (as PoseField::amplitudes
// returns them). Throws std::invalid_argument when the size differs from library.muscles.
std::unique_ptr<Command> makeRecordFaceAsPose(const PoseLibrary& library, std::string poseKey,
                                              const std::vector<MuscleActivation>& perMuscle);

// ---- Muscles -------------------------------------------------------------------------------

// Appends a muscle. Its name must be new; centre, sigma and mask must fit the head; a
// mirrorOf must name an existing non-mirror muscle that has no twin yet.
std::unique_ptr<Command> makeAddMuscle(Muscle muscle);

// Deletes a muscle and its entries in every pose. Its mirror twins are unlinked and baked:
// each keeps the geometry it had (resolved) and gets, in every pose, the amplitudes it had
// (the source's with alpha0 negated), so the twins' effect on every pose is unchanged.
std::unique_ptr<Command> makeDeleteMuscle(std::string name);

// Renames a muscle, its entries in every pose and every mirrorOf naming it.
std::unique_ptr<Command> makeRenameMuscle(std::string from, std::string to);

// Inserts a copy of a muscle (right after it) named newName, with its activations in every
// pose copied. A copy of a twin is a twin of the same source (and so has no activations).
std::unique_ptr<Command> makeDuplicateMuscle(std::string name, std::string newName);

// Creates the mirror twin of a muscle, named twinName (see mirrorMuscleName), inserted right
// after it, with mirrorOf = name. A twin's own centre, sigma and mask fields are not used (the
// file does not store them; show resolveMirrors() in inspectors). Refuses a muscle that is a
// twin, already has one, or is centred on a column that is its own mirror (the midline or the
// seam: the twin would coincide with it and double its effect).
std::unique_ptr<Command> makeCreateMirror(std::string name, std::string twinName);

// Links `name` as the mirror twin of `source` (its own pose activations are removed: a twin's
// come from its source), or with an empty source unlinks it and bakes it as makeDeleteMuscle
// bakes twins (keeping its geometry and amplitudes).
std::unique_ptr<Command> makeSetMirrorOf(std::string name, std::string source);

// Geometry of a (non-twin) muscle. Centre and sigma coalesce (same muscle).
std::unique_ptr<Command> makeSetMuscleCentre(std::string name, double centerI, double centerJ);
std::unique_ptr<Command> makeSetMuscleSigma(std::string name, double sigma);
std::unique_ptr<Command> makeSetMuscleMask(std::string name, MuscleMask mask);
std::unique_ptr<Command> makeSetMuscleDescription(std::string name, std::string description);

// The conventional name of a muscle's twin: a trailing side marker is swapped ("_L" <-> "_R",
// "_l" <-> "_r", ".L" <-> ".R", ".l" <-> ".r", "_left" <-> "_right", "left" <-> "right" as a
// suffix), otherwise ".mirror" is appended ("jaw" -> "jaw.mirror").
std::string mirrorMuscleName(const std::string& name);
// base when no muscle has it, else base + ".2", ".3", … (the first free one).
std::string uniqueMuscleName(const PoseLibrary& library, const std::string& base);

// ---- Poses ---------------------------------------------------------------------------------

// Inserts a pose at `index` (clamped to [0, poses.size()]; default: at the end). Its key must
// be new and not an alias's letter; its activations must name existing non-twin muscles.
std::unique_ptr<Command> makeAddPose(Pose pose, std::optional<std::size_t> index = {});

// Deletes a pose and every alias that maps to it. Refuses the library's fallback pose while
// the unknown-letter policy is Fallback (choose another fallback first).
std::unique_ptr<Command> makeDeletePose(std::string key);

// Renames a pose key, the aliases mapping to it and the fallback pose naming it. The new key
// must not be another pose's or an alias's letter.
std::unique_ptr<Command> makeRenamePose(std::string from, std::string to);

std::unique_ptr<Command> makeSetPoseLabel(std::string key, std::string label);
std::unique_ptr<Command> makeSetPoseDescription(std::string key, std::string description);
// nullopt = use the library's default duration. Coalesces. Seconds, in (0, 60].
std::unique_ptr<Command> makeSetPoseDuration(std::string key, std::optional<double> seconds);
// nullopt = no minimum. Coalesces. Seconds, in [0, 60].
std::unique_ptr<Command> makeSetPoseMinHold(std::string key, std::optional<double> seconds);
std::unique_ptr<Command> makeSetPoseKeepsPrevious(std::string key, bool keepsPrevious);
// nullopt = default dominance. Coalesces. strength, rise and decay > 0.
std::unique_ptr<Command> makeSetPoseDominance(std::string key, std::optional<Dominance> d);

// Maps letter to an existing pose key (adds or retargets the alias). The letter must not be a
// pose key itself.
std::unique_ptr<Command> makeSetAlias(std::string letter, std::string poseKey);
std::unique_ptr<Command> makeRemoveAlias(std::string letter);

// ---- Head rest net ("grid mode") -------------------------------------------------------------

struct ControlPointEdit {
    int index = 0;    // i + nu*j into head.rest
    Spherical value;  // the new rest position; beta in [-pi/2, pi/2], r > 0, all finite
};

// Sets rest control points (a click, a box-selection drag, a numeric edit). Indices must be
// in range and distinct. Coalesces with the next edit of exactly the same index set.
std::unique_ptr<Command> makeSetControlPoints(std::vector<ControlPointEdit> edits);

// The index of the control point mirroring `index` about the midline: column mirrorColumn(i),
// same row. Throws std::out_of_range for an index outside the net.
int mirrorControlIndex(const HeadModel& head, int index);

// Symmetric editing: edits plus, for each edited point, its mirror partner with alpha
// negated (same beta and r). Explicit edits win: a partner already in `edits` is not added.
// Points on a column that is its own mirror (the midline column, alpha 0, and the seam column
// 0, alpha pi) keep their beta and r and have alpha snapped to their column's symmetric value
// (0 when |alpha| < pi/2, else pi), so the net stays symmetric.
std::vector<ControlPointEdit> withMirroredPartners(const HeadModel& head,
                                                   std::vector<ControlPointEdit> edits);

// ---- Library ---------------------------------------------------------------------------------

// The library's own properties (everything but the head, muscles, poses and aliases).
struct LibraryMetadata {
    std::string name;
    std::string author;
    std::string license;
    std::string language;          // BCP 47 ("ru", "en-GB") or empty
    std::string alphabet;          // UTF-8 letters, for coverage
    double defaultDuration = 0.2;  // seconds, in (0, 60]
    UnknownPolicy unknown = UnknownPolicy::Skip;
    std::string fallbackPose;  // an existing pose key when unknown == Fallback
    Pauses pauses;             // seconds, each in [0, 60]
};
LibraryMetadata metadataOf(const PoseLibrary& library);

// Sets every metadata field at once (the editor edits a copy of metadataOf()). Coalesces.
std::unique_ptr<Command> makeSetLibraryMetadata(LibraryMetadata metadata);

// Replaces the whole library (import/merge/retarget results computed elsewhere), named as
// given. Refuses nothing: the replacement is expected to be validated by whoever built it.
std::unique_ptr<Command> makeReplaceLibrary(std::string name, PoseLibrary replacement);

}  // namespace articula
