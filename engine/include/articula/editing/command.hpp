#pragma once
// An undoable edit of a pose library (the editor changes a document only through these), or of
// the state the editor keeps beside it (the character's setup: character_commands.hpp).
//
// Contract between a command and the UndoStack that runs it:
// - canRun() is asked first (Blender's "poll"); when it returns false it must leave the
//   reason, a full sentence a UI can show as is, in *whyNot (when whyNot is not null).
// - apply() is only called when canRun() just returned true for the same library state; it
//   records whatever revert() needs (the previous values), then changes the library.
// - revert() is only called on the library state apply() left, and restores the state apply()
//   found exactly (field for field, including container order).
// - A reverted command may be applied again (redo), on the same state it was first applied to.
// - apply() and revert() must not throw for a library canRun() accepted (except bad_alloc).
#include <string>
#include <utility>

#include "articula/head/pose_library.hpp"

namespace articula {

class Command {
  public:
    virtual ~Command() = default;

    // Shown in the Edit menu as "Undo <name>", e.g. "Rename muscle jaw_open".
    virtual std::string name() const = 0;

    virtual bool canRun(const PoseLibrary& library, std::string* whyNot) const = 0;
    virtual void apply(PoseLibrary& library) = 0;
    virtual void revert(PoseLibrary& library) = 0;

    // Coalescing: `next` has just been applied on top of this (already applied) command.
    // Return true when this command absorbed it, i.e. reverting this alone now restores the
    // state before both, and re-applying this alone reproduces the state after both; the
    // stack then discards `next`. Default: never merge.
    virtual bool mergeWith(const Command& next) {
        (void)next;
        return false;
    }
};

// Sets *whyNot (when not null) and returns false: the usual tail of a failing canRun().
inline bool cannotRun(std::string* whyNot, std::string reason) {
    if (whyNot) *whyNot = std::move(reason);
    return false;
}

}  // namespace articula
