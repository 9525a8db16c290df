#include "ui/ui_map.hpp"

#include "articula/io/atomic_file.hpp"

namespace articula::editor {
namespace {
UiMap* gMap = nullptr;
}

UiMap* currentUiMap() {
    return gMap;
}
void setCurrentUiMap(UiMap* map) {
    gMap = map;
}

void UiMap::beginFrame() {
    widgets_ = nlohmann::json::object();
}

void UiMap::add(const std::string& id, const std::string& label, const char* kind,
                const std::string& window, float x, float y, float w, float h, bool visible,
                nlohmann::json value, bool active, const std::string& missingGlyphs) {
    nlohmann::json entry = {{"label", label},
                            {"kind", kind},
                            {"window", window},
                            {"rect", {int(x + 0.5f), int(y + 0.5f), int(w + 0.5f), int(h + 0.5f)}},
                            {"visible", visible},
                            {"active", active}};
    if (!value.is_null()) entry["value"] = std::move(value);
    if (!missingGlyphs.empty()) entry["missing_glyphs"] = missingGlyphs;
    // The same ID twice in a frame (ImGui would warn too): keep the first, number the rest.
    std::string key = id;
    for (int n = 2; widgets_.contains(key); ++n) key = id + "#" + std::to_string(n);
    widgets_[key] = std::move(entry);
}

std::string UiMap::endFrame(double now, int width, int height, const std::string& title, bool force,
                            double interval) {
    ++frame_;
    if (!enabled() || (!force && now - lastWrite_ < interval)) return {};
    lastWrite_ = now;
    const nlohmann::json doc = {
        {"format", "articula-ui-map"},
        {"version", 1},
        {"frame", frame_},
        {"time", now},
        {"window", {{"width", width}, {"height", height}, {"title", title}}},
        {"widgets", widgets_},
        {"state", state_}};
    try {
        writeFileAtomically(
            path_, doc.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

}  // namespace articula::editor
