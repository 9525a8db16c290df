#pragma once
// The undo history of one document: a list of applied Commands and a position in it.
//
// Steps 0..position()-1 are applied (undoable), steps position()..size()-1 were undone
// (redoable). Pushing a new command drops the redoable steps.
//
// Groups make one user gesture one step, e.g. a slider drag:
//     stack.beginGroup("Change jaw_open α0");          // on mouse down
//     stack.push(lib, makeSetActivation(...));         // every frame the value changes
//     stack.endGroup();                                // on mouse up -> one undo step
// Pushes inside a group are applied at once (the view updates live); consecutive pushes the
// previous command accepts in Command::mergeWith() are coalesced, so a 1000-frame drag keeps
// one command. An empty group adds no step; cancelGroup() reverts the group's pushes (Esc
// during a drag). Outside a group commands are never merged: each push is its own step.
//
// Saved point: markSaved() remembers the position; isDirty() is true when the position
// differs from it. Undoing back to it makes the document clean again; a push made after
// undoing past it (dropping the steps that led to it) makes it unreachable, so the document
// stays dirty until markSaved() is called again.
//
// revision() changes on every change of the library made through the stack (push, merge,
// undo, redo, cancelGroup). Values come from one process-wide counter, so two stacks (e.g.
// the document before and after File > Open) never report the same revision: a view that
// caches "the revision I tessellated" just compares for equality.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "articula/editing/command.hpp"

namespace articula {

inline constexpr std::size_t kDefaultUndoLimit = 1000;

class UndoStack {
  public:
    // limit: the most undo steps kept (0 = unlimited); the oldest are dropped beyond it.
    explicit UndoStack(std::size_t limit = kDefaultUndoLimit);
    UndoStack(UndoStack&&) noexcept;
    UndoStack& operator=(UndoStack&&) noexcept;
    ~UndoStack();

    // Asks command->canRun(library); when it refuses, returns false with the reason in
    // *whyNot and changes nothing. Otherwise applies it to library and records it (in the open
    // group, if any) and returns true. Throws std::invalid_argument for a null command.
    bool push(PoseLibrary& library, std::unique_ptr<Command> command,
              std::string* whyNot = nullptr);

    // Undo/redo are unavailable while a group is open (end or cancel it first).
    bool canUndo() const;
    bool canRedo() const;
    // Return false (and change nothing) when unavailable.
    bool undo(PoseLibrary& library);
    bool redo(PoseLibrary& library);
    // Names of the step undo()/redo() would run; empty when unavailable.
    std::string undoName() const;
    std::string redoName() const;

    // Groups do not nest: beginGroup() while one is open throws std::logic_error, and so do
    // endGroup()/cancelGroup() without one.
    void beginGroup(std::string name);
    // Closes the group; returns true when it became a step (false: it was empty).
    bool endGroup();
    // Reverts the group's pushes (newest first) and closes it without adding a step.
    void cancelGroup(PoseLibrary& library);
    bool inGroup() const { return group_ != nullptr; }

    // Throws std::logic_error while a group is open (the saved state must be a step boundary).
    void markSaved();
    // Makes the saved state unreachable: dirty until the next markSaved() (e.g. a document
    // restored from a recovery file holds changes its file does not have).
    void markUnsaved() { saved_.reset(); }
    bool isDirty() const;
    std::uint64_t revision() const { return revision_; }

    std::size_t size() const { return steps_.size(); }
    std::size_t position() const { return position_; }
    std::size_t limit() const { return limit_; }
    void setLimit(std::size_t limit);  // drops the oldest steps beyond the new limit
    // Forgets all steps (the library is left as it is). A clean stack stays clean.
    // Throws std::logic_error while a group is open.
    void clear();

  private:
    class Group;
    void touch();
    void record(std::unique_ptr<Command> step);
    void enforceLimit();

    std::vector<std::unique_ptr<Command>> steps_;
    std::size_t position_ = 0;
    std::optional<std::size_t> saved_ = 0;  // nullopt: the saved state is unreachable
    std::size_t limit_;
    std::unique_ptr<Group> group_;
    std::uint64_t revision_;
};

}  // namespace articula
