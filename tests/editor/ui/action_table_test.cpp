// The editor's action table (editor/ui/action_table.hpp): one check guards the run, the shortcut
// finds the action with exactly its modifiers, text fields keep the keys but the file commands'.
#include "ui/action_table.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace articula::editor {
namespace {

constexpr int kKeyS = 83, kKeyZ = 90, kKeySpace = 32;

Shortcut shortcut(int key, const char* label, bool ctrl = false, bool shift = false,
                  bool whileTyping = false) {
    Shortcut s;
    s.key = key;
    s.label = label;
    s.ctrl = ctrl;
    s.shift = shift;
    s.whileTyping = whileTyping;
    return s;
}

struct Fixture {
    ActionTable table;
    int saved = 0, savedAs = 0, undone = 0, played = 0;
    bool canUndo = false;
    Fixture() {
        table.add({.id = "file.save",
                   .name = "Save",
                   .menu = "File",
                   .shortcuts = {shortcut(kKeyS, "Ctrl+S", true, false, true)},
                   .run = [this] { ++saved; }});
        table.add({.id = "file.saveAs",
                   .name = "Save As…",
                   .menu = "File",
                   .shortcuts = {shortcut(kKeyS, "Ctrl+Shift+S", true, true, true)},
                   .run = [this] { ++savedAs; }});
        table.add({.id = "edit.undo",
                   .name = "Undo",
                   .menu = "Edit",
                   .shortcuts = {shortcut(kKeyZ, "Ctrl+Z", true)},
                   .enabled = [this] { return canUndo; },
                   .run = [this] { ++undone; }});
        table.add({.id = "play.toggle",
                   .name = "Play / pause",
                   .shortcuts = {shortcut(kKeySpace, "Space")},
                   .run = [this] { ++played; }});
    }
};

TEST(ActionTable, TheEnabledCheckGuardsTheRun) {
    Fixture f;
    EXPECT_FALSE(f.table.get("edit.undo").canRun());
    EXPECT_FALSE(f.table.run("edit.undo"));
    EXPECT_EQ(f.undone, 0);
    f.canUndo = true;
    EXPECT_TRUE(f.table.get("edit.undo").canRun());
    EXPECT_TRUE(f.table.run("edit.undo"));
    EXPECT_EQ(f.undone, 1);
    EXPECT_TRUE(f.table.run("file.save"));  // no check: always
    EXPECT_EQ(f.saved, 1);
}

TEST(ActionTable, AShortcutNeedsExactlyItsModifiers) {
    Fixture f;
    EXPECT_EQ(f.table.forKey(kKeyS, true, false, false), f.table.find("file.save"));
    EXPECT_EQ(f.table.forKey(kKeyS, true, true, false), f.table.find("file.saveAs"));
    EXPECT_EQ(f.table.forKey(kKeyS, false, false, false), nullptr);
    EXPECT_EQ(f.table.forKey(kKeySpace, false, false, false), f.table.find("play.toggle"));
    EXPECT_EQ(f.table.forKey(kKeySpace, true, false, false), nullptr);
}

TEST(ActionTable, TextFieldsKeepTheKeysButTheFileCommands) {
    Fixture f;
    EXPECT_EQ(f.table.forKey(kKeySpace, false, false, true), nullptr);
    EXPECT_EQ(f.table.forKey(kKeyZ, true, false, true), nullptr);  // the field's own undo
    EXPECT_EQ(f.table.forKey(kKeyS, true, false, true), f.table.find("file.save"));
}

TEST(ActionTable, MenusInTheOrderTheyCame) {
    Fixture f;
    EXPECT_EQ(f.table.menus(), (std::vector<std::string>{"File", "Edit"}));
    ASSERT_EQ(f.table.inMenu("File").size(), 2u);
    EXPECT_EQ(f.table.inMenu("File")[1]->name, "Save As…");
    EXPECT_EQ(f.table.get("file.saveAs").shortcutText(), "Ctrl+Shift+S");
    EXPECT_EQ(f.table.get("play.toggle").shownName(), "Play / pause");
}

TEST(ActionTable, RefusesDuplicatesAndActionsThatDoNothing) {
    Fixture f;
    EXPECT_THROW(f.table.add({.id = "file.save", .name = "Again", .run = [] {}}), std::logic_error);
    EXPECT_THROW(f.table.add({.id = "nothing", .name = "Nothing"}), std::logic_error);
    EXPECT_THROW(f.table.get("no.such"), std::out_of_range);
    EXPECT_EQ(f.table.find("no.such"), nullptr);
}

}  // namespace
}  // namespace articula::editor
