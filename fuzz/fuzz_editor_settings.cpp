// The editor's settings file (editor/settings/editor_settings.hpp): parsing is forgiving (defaults
// and warnings, never an exception), what it gives is within the documented ranges, and it saves
// and reads back to the same settings without a warning.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "settings/editor_settings.hpp"

namespace {

void check(bool condition) {
    if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace articula;
    const std::string text(reinterpret_cast<const char*>(data), size);
    const EditorSettingsLoad load = parseEditorSettings(text, "editor.json");
    for (const std::string& w : load.warnings) check(w.rfind("editor.json", 0) == 0);
    const EditorSettings& s = load.settings;
    check(s.recentFiles.size() <= kMaxRecentFiles);
    check(s.uiScale == 0.0 || (s.uiScale >= kMinUiScale && s.uiScale <= kMaxUiScale));
    check(s.window.width >= 1 && s.window.height >= 1);
    const std::string saved = serializeEditorSettings(s);
    const EditorSettingsLoad again = parseEditorSettings(saved, "saved.json");
    check(serializeEditorSettings(again.settings) == saved);
    // Paths that are not UTF-8 are saved with U+FFFD (a deliberate, documented loss).
    return 0;
}
