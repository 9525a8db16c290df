#pragma once
// The editor's commands as one table: each action has a name, an optional shortcut, a check
// of whether it can run now and what it does. Menus, keyboard shortcuts, buttons and the Help
// window are all drawn from it, so a greyed-out button and a refused shortcut are the same
// check, and the Help window lists exactly what the keys do.
#include <functional>
#include <string>
#include <vector>

namespace articula::editor {

// A key with modifiers. `key` is the window system's key code (GLFW_KEY_*); label is how
// menus and Help write it ("Ctrl+Shift+S").
struct Shortcut {
    int key = -1;  // -1: none
    bool ctrl = false, shift = false;
    std::string label{};
    bool repeats = false;  // fires again while held (frame steps)
    // Also while a text field holds the keyboard (file commands); others leave keys to it.
    bool whileTyping = false;
    bool empty() const { return key < 0; }
};

struct Action {
    std::string id{};    // stable ("file.save"): buttons and tests find it by this
    std::string name{};  // as menus and Help say it ("Save As…")
    std::string menu{};  // the menu it is in ("File"); "" = none (a panel button, a key)
    std::vector<Shortcut> shortcuts{};     // the first is the one menus show
    std::function<bool()> enabled{};       // null: always
    std::function<void()> run{};           // null only for a submenu
    std::function<void()> submenu{};       // a menu entry drawn as a submenu of its own
    std::function<std::string()> why{};    // when it cannot run: why (a tooltip); null: nothing
    std::function<bool()> checked{};       // a toggle's state (null: not a toggle)
    std::function<std::string()> label{};  // a name that changes ("Undo Change …"); null: name
    bool separatorBefore = false;          // in its menu
    std::string help{};                    // what it does, for the Help window ("" = the name)

    bool canRun() const { return !enabled || enabled(); }
    std::string shownName() const { return label ? label() : name; }
    // "Ctrl+Shift+Z, Ctrl+Y"; "" without a shortcut.
    std::string shortcutText() const;
};

class ActionTable {
  public:
    // Adds an action (ids must be unique, and it must do something: else std::logic_error).
    void add(Action action);
    const Action* find(const std::string& id) const;
    const Action& get(const std::string& id) const;  // throws std::out_of_range
    const std::vector<Action>& all() const { return actions_; }
    std::vector<const Action*> inMenu(const std::string& menu) const;
    // The menus in the order their first action was added.
    std::vector<std::string> menus() const;

    // Runs the action when it can run now; returns whether it ran.
    bool run(const std::string& id) const;
    // The action whose shortcut is this key with exactly these modifiers (typing: a text
    // field has the keyboard), or null.
    const Action* forKey(int key, bool ctrl, bool shift, bool typing) const;

  private:
    std::vector<Action> actions_;
};

}  // namespace articula::editor
