#pragma once
// Undoable edits of a take (take.hpp), for the editor's waveform and the CLI. The contract
// is the pose library's Command (editing/command.hpp), on a Take: canRun() explains a
// refusal, apply() records what revert() needs, revert() restores the take exactly.
// TakeHistory is the take's undo stack (groups: one drag = one step; the saved point).
//
//   TakeHistory history;
//   history.beginGroup("Move boundary");                        // mouse down on a boundary
//   history.push(take, makeMoveBoundary(k, Edge::Start, t));     // every frame of the drag
//   history.endGroup();                                         // mouse up: one undo step
//   history.push(take, makeRealign(take, clip, options));        // "Re-align around fixes"
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "articula/align/take.hpp"
#include "articula/audio/audio_clip.hpp"

namespace articula {

class TakeCommand {
  public:
    virtual ~TakeCommand() = default;
    virtual std::string name() const = 0;
    virtual bool canRun(const Take& take, std::string* whyNot) const = 0;
    virtual void apply(Take& take) = 0;
    virtual void revert(Take& take) = 0;
    // `next` was just applied on top of this: absorb it (true) or not.
    virtual bool mergeWith(const TakeCommand& next) {
        (void)next;
        return false;
    }
};

// Moves phoneme `phoneme`'s start or end to `time` (moveBoundary, take.hpp) and records the
// correction (replacing an earlier one of the same edge). Consecutive moves of the same edge
// in a group merge into one step. Refused without an alignment or for a phoneme past the end.
std::unique_ptr<TakeCommand> makeMoveBoundary(std::size_t phoneme, BoundaryCorrection::Edge edge,
                                              double time);
// Moves word `word`'s start or end (moveWordBoundary, take.hpp: its phonemes and a touching
// neighbour word's scale along) and records the correction of that edge's phoneme (its first
// phoneme's start, its last one's end) as makeMoveBoundary would; corrections of phonemes it
// rescaled follow them. Consecutive moves of the same word edge in a group merge. Refused
// without an alignment, for a word past the end or one without phonemes of its own.
std::unique_ptr<TakeCommand> makeMoveWordBoundary(std::size_t word, BoundaryCorrection::Edge edge,
                                                  double time);
// Removes every correction (the boundaries stay where they are until the next re-align).
std::unique_ptr<TakeCommand> makeClearCorrections();
// Replaces the alignment (e.g. the first Align) and drops corrections that no longer name a
// phoneme.
std::unique_ptr<TakeCommand> makeSetAlignment(Alignment alignment);
// Aligns `recording` to take.transcript with take.voice now (this call is the slow part,
// and throws what alignRecording throws) passing through the take's start corrections, then
// applies its end corrections: the command sets that result.
// Its undo name is "Align" for a take not aligned yet, "Re-align" without corrections and
// "Re-align around corrections" with them.
std::unique_ptr<TakeCommand> makeRealign(const Take& take, const AudioClip& recording,
                                         AlignOptions options);
// Aligns `recording` to a new `transcript` (the editor's text field, edited after the take
// was opened or aligned): the command sets the transcript and the alignment and drops every
// correction (they name phonemes of the old transcript); revert() restores all three. Its
// undo name is "Align" for a take not aligned yet, else "Align the edited transcript". Throws
// what alignRecording throws (an empty transcript: "nothing to say").
std::unique_ptr<TakeCommand> makeAlignTranscript(const Take& take, std::string transcript,
                                                 const AudioClip& recording, AlignOptions options);

class TakeHistory {
  public:
    bool push(Take& take, std::unique_ptr<TakeCommand> command, std::string* whyNot = nullptr);
    bool canUndo() const { return !group_ && position_ > 0; }
    bool canRedo() const { return !group_ && position_ < steps_.size(); }
    bool undo(Take& take);
    bool redo(Take& take);
    std::string undoName() const;
    std::string redoName() const;
    // Groups do not nest (std::logic_error).
    void beginGroup(std::string name);
    bool endGroup();
    // Esc during a drag: reverts what the open group applied and drops it (no step left).
    void cancelGroup(Take& take);
    bool inGroup() const { return group_ != nullptr; }
    void markSaved() { saved_ = static_cast<long long>(position_); }
    // No position is the saved one (a take restored from a recovery file: not on disk).
    void markUnsaved() { saved_ = -1; }
    bool isDirty() const { return saved_ != static_cast<long long>(position_); }

  private:
    struct Step {
        std::string name;
        std::vector<std::unique_ptr<TakeCommand>> commands;
    };
    std::vector<Step> steps_;
    std::size_t position_ = 0;
    long long saved_ = 0;
    std::unique_ptr<Step> group_;
};

}  // namespace articula
