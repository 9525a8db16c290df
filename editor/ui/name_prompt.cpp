#include "ui/name_prompt.hpp"

#include <imgui.h>

#include "ui/widgets.hpp"

namespace articula::editor {

NamePrompt::NamePrompt(std::string title, std::string prompt, std::string field, std::string button)
    : title_(std::move(title)),
      prompt_(std::move(prompt)),
      field_(std::move(field)),
      button_(std::move(button)) {}

void NamePrompt::open(std::string initial) {
    text_ = std::move(initial);
    opening_ = true;
}

void NamePrompt::draw(const std::function<bool(const std::string&)>& accept,
                      std::string* openModal) {
    if (opening_) {
        ImGui::OpenPopup(title_.c_str());
        opening_ = false;
    }
    if (!ui::beginPopup(title_.c_str())) return;
    if (openModal) *openModal = title_;
    if (!prompt_.empty()) ImGui::TextUnformatted(prompt_.c_str());
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool enter = ui::inputText(field_.c_str(), &text_, ImGuiInputTextFlags_EnterReturnsTrue);
    if ((ui::button(button_.c_str()) || enter) && accept(text_)) ImGui::CloseCurrentPopup();
    ui::endPopup();
}

}  // namespace articula::editor
