#include "articula/editing/undo_stack.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>

namespace articula {
namespace {

// Appends a suffix to the library's name; merges with the next append of the same tag.
class AppendToName final : public Command {
  public:
    AppendToName(std::string text, std::string tag = {}) : text_(std::move(text)), tag_(tag) {}
    std::string name() const override { return "Append " + text_; }
    bool canRun(const PoseLibrary&, std::string* whyNot) const override {
        if (text_.empty()) return cannotRun(whyNot, "Nothing to append.");
        return true;
    }
    void apply(PoseLibrary& lib) override {
        before_ = lib.name;
        lib.name += text_;
    }
    void revert(PoseLibrary& lib) override { lib.name = before_; }
    bool mergeWith(const Command& next) override {
        auto* n = dynamic_cast<const AppendToName*>(&next);
        if (!n || tag_.empty() || n->tag_ != tag_) return false;
        text_ += n->text_;
        return true;
    }

  private:
    std::string text_, tag_, before_;
};

std::unique_ptr<Command> append(std::string text, std::string tag = {}) {
    return std::make_unique<AppendToName>(std::move(text), std::move(tag));
}

TEST(UndoStack, PushUndoRedoRestoreEachState) {
    PoseLibrary lib;
    UndoStack stack;
    EXPECT_FALSE(stack.canUndo());
    EXPECT_FALSE(stack.canRedo());
    EXPECT_EQ(stack.undoName(), "");
    ASSERT_TRUE(stack.push(lib, append("a")));
    ASSERT_TRUE(stack.push(lib, append("b")));
    EXPECT_EQ(lib.name, "ab");
    EXPECT_EQ(stack.undoName(), "Append b");
    ASSERT_TRUE(stack.undo(lib));
    EXPECT_EQ(lib.name, "a");
    EXPECT_EQ(stack.redoName(), "Append b");
    EXPECT_EQ(stack.undoName(), "Append a");
    ASSERT_TRUE(stack.undo(lib));
    EXPECT_EQ(lib.name, "");
    EXPECT_FALSE(stack.undo(lib));
    ASSERT_TRUE(stack.redo(lib));
    ASSERT_TRUE(stack.redo(lib));
    EXPECT_EQ(lib.name, "ab");
    EXPECT_FALSE(stack.redo(lib));
    // A push after an undo drops the redoable step.
    stack.undo(lib);
    ASSERT_TRUE(stack.push(lib, append("c")));
    EXPECT_EQ(lib.name, "ac");
    EXPECT_FALSE(stack.canRedo());
    EXPECT_EQ(stack.size(), 2u);
}

TEST(UndoStack, RefusedPushChangesNothingAndGivesTheReason) {
    PoseLibrary lib;
    UndoStack stack;
    const auto rev = stack.revision();
    std::string why;
    EXPECT_FALSE(stack.push(lib, append(""), &why));
    EXPECT_EQ(why, "Nothing to append.");
    EXPECT_EQ(stack.size(), 0u);
    EXPECT_EQ(stack.revision(), rev);
    EXPECT_FALSE(stack.isDirty());
    EXPECT_THROW(stack.push(lib, nullptr), std::invalid_argument);
}

TEST(UndoStack, ThirtyPushesInAGroupAreOneStep) {
    PoseLibrary lib;
    UndoStack stack;
    stack.push(lib, append("x"));
    stack.beginGroup("Drag");
    for (int k = 0; k < 30; ++k) ASSERT_TRUE(stack.push(lib, append("-", "drag")));
    EXPECT_TRUE(stack.inGroup());
    EXPECT_FALSE(stack.canUndo());  // not while the drag is in progress
    EXPECT_TRUE(stack.endGroup());
    EXPECT_EQ(stack.size(), 2u);
    EXPECT_EQ(stack.undoName(), "Drag");
    EXPECT_EQ(lib.name, "x" + std::string(30, '-'));
    stack.undo(lib);
    EXPECT_EQ(lib.name, "x");
    stack.redo(lib);
    EXPECT_EQ(lib.name, "x" + std::string(30, '-'));
}

TEST(UndoStack, UnmergeableGroupRevertsInReverseOrder) {
    PoseLibrary lib;
    UndoStack stack;
    stack.beginGroup("Type");
    stack.push(lib, append("a"));
    stack.push(lib, append("b"));
    stack.push(lib, append("c"));
    stack.endGroup();
    EXPECT_EQ(lib.name, "abc");
    stack.undo(lib);
    EXPECT_EQ(lib.name, "");
    stack.redo(lib);
    EXPECT_EQ(lib.name, "abc");
}

TEST(UndoStack, OutsideAGroupNothingMerges) {
    PoseLibrary lib;
    UndoStack stack;
    stack.push(lib, append("a", "t"));
    stack.push(lib, append("b", "t"));
    EXPECT_EQ(stack.size(), 2u);
}

TEST(UndoStack, EmptyGroupLeavesNoStep) {
    PoseLibrary lib;
    UndoStack stack;
    const auto rev = stack.revision();
    stack.beginGroup("Nothing");
    EXPECT_FALSE(stack.endGroup());
    EXPECT_EQ(stack.size(), 0u);
    EXPECT_FALSE(stack.isDirty());
    EXPECT_EQ(stack.revision(), rev);
}

TEST(UndoStack, CancelGroupRevertsItsPushes) {
    PoseLibrary lib;
    lib.name = "n";
    UndoStack stack;
    stack.beginGroup("Drag");
    stack.push(lib, append("1", "d"));
    stack.push(lib, append("2", "d"));
    EXPECT_TRUE(stack.isDirty());
    const auto rev = stack.revision();
    stack.cancelGroup(lib);
    EXPECT_EQ(lib.name, "n");
    EXPECT_FALSE(stack.inGroup());
    EXPECT_EQ(stack.size(), 0u);
    EXPECT_FALSE(stack.isDirty());
    EXPECT_NE(stack.revision(), rev);
}

TEST(UndoStack, GroupsDoNotNest) {
    PoseLibrary lib;
    UndoStack stack;
    EXPECT_THROW(stack.endGroup(), std::logic_error);
    EXPECT_THROW(stack.cancelGroup(lib), std::logic_error);
    stack.beginGroup("A");
    EXPECT_THROW(stack.beginGroup("B"), std::logic_error);
    EXPECT_THROW(stack.markSaved(), std::logic_error);
}

TEST(UndoStack, DirtyFollowsTheSavedPosition) {
    PoseLibrary lib;
    UndoStack stack;
    EXPECT_FALSE(stack.isDirty());
    stack.push(lib, append("a"));
    EXPECT_TRUE(stack.isDirty());
    stack.markSaved();
    EXPECT_FALSE(stack.isDirty());
    stack.push(lib, append("b"));
    EXPECT_TRUE(stack.isDirty());
    stack.undo(lib);  // back at the saved point
    EXPECT_FALSE(stack.isDirty());
    stack.undo(lib);  // before it
    EXPECT_TRUE(stack.isDirty());
    stack.redo(lib);
    EXPECT_FALSE(stack.isDirty());
    stack.redo(lib);
    EXPECT_TRUE(stack.isDirty());
}

TEST(UndoStack, EditAfterUndoingPastTheSavedPointKeepsItDirty) {
    PoseLibrary lib;
    UndoStack stack;
    stack.push(lib, append("a"));
    stack.push(lib, append("b"));
    stack.markSaved();  // saved "ab" at position 2
    stack.undo(lib);
    stack.undo(lib);
    stack.push(lib, append("c"));  // "c": the steps leading to "ab" are gone
    EXPECT_TRUE(stack.isDirty());
    stack.push(lib, append("d"));  // position 2 again, but not the saved state
    EXPECT_TRUE(stack.isDirty());
    stack.undo(lib);
    stack.undo(lib);  // back at the start: also not the saved state
    EXPECT_EQ(lib.name, "");
    EXPECT_TRUE(stack.isDirty());
    stack.markSaved();
    EXPECT_FALSE(stack.isDirty());
}

TEST(UndoStack, RevisionChangesOnEveryChangeAndNeverRepeatsAcrossStacks) {
    PoseLibrary lib;
    UndoStack stack;
    auto last = stack.revision();
    auto changed = [&] {
        const bool c = stack.revision() != last;
        last = stack.revision();
        return c;
    };
    stack.push(lib, append("a"));
    EXPECT_TRUE(changed());
    stack.undo(lib);
    EXPECT_TRUE(changed());
    stack.redo(lib);
    EXPECT_TRUE(changed());
    stack.beginGroup("g");
    stack.push(lib, append("b", "t"));
    EXPECT_TRUE(changed());
    stack.push(lib, append("c", "t"));  // merged, still a change
    EXPECT_TRUE(changed());
    stack.endGroup();
    EXPECT_FALSE(changed());  // closing the group changes nothing
    stack.markSaved();
    EXPECT_FALSE(changed());
    UndoStack other;
    EXPECT_NE(other.revision(), stack.revision());
}

TEST(UndoStack, LimitDropsTheOldestSteps) {
    PoseLibrary lib;
    UndoStack stack(3);
    stack.markSaved();
    for (const char* s : {"a", "b", "c", "d"}) stack.push(lib, append(s));
    EXPECT_EQ(stack.size(), 3u);
    while (stack.undo(lib)) {
    }
    EXPECT_EQ(lib.name, "a");      // the first step can no longer be undone
    EXPECT_TRUE(stack.isDirty());  // the saved (empty) state was dropped with it
    stack.setLimit(1);             // only redoable steps: drops the newest
    EXPECT_EQ(stack.size(), 1u);
    stack.redo(lib);
    EXPECT_EQ(lib.name, "ab");
}

TEST(UndoStack, ClearKeepsCleanliness) {
    PoseLibrary lib;
    UndoStack stack;
    stack.push(lib, append("a"));
    stack.markSaved();
    stack.clear();
    EXPECT_FALSE(stack.isDirty());
    EXPECT_FALSE(stack.canUndo());
    stack.push(lib, append("b"));
    stack.clear();
    EXPECT_TRUE(stack.isDirty());
}

}  // namespace
}  // namespace articula
