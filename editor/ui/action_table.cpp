#include "ui/action_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace articula::editor {

std::string Action::shortcutText() const {
    std::string out;
    for (const Shortcut& s : shortcuts) {
        if (s.empty()) continue;
        if (!out.empty()) out += ", ";
        out += s.label;
    }
    return out;
}

void ActionTable::add(Action action) {
    if (find(action.id)) throw std::logic_error("the action " + action.id + " is already there");
    if (!action.run && !action.submenu)
        throw std::logic_error("the action " + action.id + " does nothing");
    actions_.push_back(std::move(action));
}

const Action* ActionTable::find(const std::string& id) const {
    for (const Action& a : actions_)
        if (a.id == id) return &a;
    return nullptr;
}

const Action& ActionTable::get(const std::string& id) const {
    const Action* a = find(id);
    if (!a) throw std::out_of_range("no action " + id);
    return *a;
}

std::vector<const Action*> ActionTable::inMenu(const std::string& menu) const {
    std::vector<const Action*> out;
    for (const Action& a : actions_)
        if (a.menu == menu) out.push_back(&a);
    return out;
}

std::vector<std::string> ActionTable::menus() const {
    std::vector<std::string> out;
    for (const Action& a : actions_)
        if (!a.menu.empty() && std::find(out.begin(), out.end(), a.menu) == out.end())
            out.push_back(a.menu);
    return out;
}

bool ActionTable::run(const std::string& id) const {
    const Action& a = get(id);
    if (!a.run || !a.canRun()) return false;
    a.run();
    return true;
}

const Action* ActionTable::forKey(int key, bool ctrl, bool shift, bool typing) const {
    for (const Action& a : actions_)
        for (const Shortcut& s : a.shortcuts) {
            if (s.empty() || s.key != key || s.ctrl != ctrl || s.shift != shift) continue;
            if (typing && !s.whileTyping) continue;
            return &a;
        }
    return nullptr;
}

}  // namespace articula::editor
