#pragma once
// The small popup that asks for a name (a new pose's key, a pose's or a muscle's new name):
// a prompt, a text field holding the keyboard, and one button; Enter is the button. The
// caller tries the name and the popup closes when that worked (else it stays, and the status
// line says why).
#include <functional>
#include <string>

namespace articula::editor {

class NamePrompt {
  public:
    // The popup's name (its ui-map path segment), the prompt above the field (may be ""), the
    // field's and the button's labels.
    NamePrompt(std::string title, std::string prompt, std::string field, std::string button);
    // Opens it on the next draw with `initial` in the field.
    void open(std::string initial);
    // Draws it when open; accept(name) is called on Enter or the button and returns whether
    // the name was taken (the popup then closes). `openModal` is set to the title while open.
    void draw(const std::function<bool(const std::string&)>& accept, std::string* openModal);
    const std::string& text() const { return text_; }

  private:
    std::string title_, prompt_, field_, button_;
    std::string text_;
    bool opening_ = false;
};

}  // namespace articula::editor
