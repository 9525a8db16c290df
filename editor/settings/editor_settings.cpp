#include "settings/editor_settings.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "articula/io/atomic_file.hpp"
#include "articula/io/json_reader.hpp"
#include "articula/io/strict_json.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/io/user_dirs.hpp"

namespace articula {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

void EditorSettings::addRecentFile(const std::string& path) {
    if (path.empty()) return;
    const std::string abs = detail::absolutePath(path);
    removeRecentFile(abs);
    recentFiles.insert(recentFiles.begin(), abs);
    if (recentFiles.size() > kMaxRecentFiles) recentFiles.resize(kMaxRecentFiles);
}

void EditorSettings::removeRecentFile(const std::string& path) {
    const std::string abs = detail::absolutePath(path);
    std::erase_if(recentFiles,
                  [&](const std::string& p) { return detail::absolutePath(p) == abs; });
}

std::string editorSettingsPath() {
    const std::string dir =
        detail::userDirectory("ARTICULA_CONFIG_DIR", "XDG_CONFIG_HOME", ".config", "config");
    return (fs::path(dir) / "editor.json").string();
}

namespace {

// Reads fields into settings, leaving the default for each bad one; every problem the JSON
// reader reports (io/json_reader.hpp) becomes a warning naming the file and the JSON pointer.
class SettingsReader {
  public:
    explicit SettingsReader(EditorSettings& s) : s_(s) {}

    void read(const OrderedJson& doc) {
        if (!doc.is_object()) {
            r_.error("", "must be a JSON object; using the default settings");
            return;
        }
        JsonFields f;
        // Unknown fields are ignored: a newer editor may have written them.
        r_.object(doc, "",
                  {"version", "recent_files", "window", "last_library", "ui_scale", "imgui_layout",
                   "speak_plays"},
                  f, JsonReader::Unknown::Ignore);
        long long version = 0;
        if (auto* v = f.get("version"); v && r_.integer(*v, "/version", version) && version < 1)
            r_.error("/version", "must be >= 1, got " + std::to_string(version));
        if (auto* v = f.get("recent_files")) readRecentFiles(*v);
        if (auto* v = f.get("window")) readWindow(*v);
        if (auto* v = f.get("last_library")) r_.string(*v, "/last_library", s_.lastLibrary);
        double scale = 0.0;
        if (auto* v = f.get("ui_scale"); v && r_.number(*v, "/ui_scale", scale)) {
            if (scale == 0.0 || (scale >= kMinUiScale && scale <= kMaxUiScale))
                s_.uiScale = scale;
            else
                r_.error("/ui_scale", "must be 0 (automatic) or a number in [" +
                                          jsonNumberText(kMinUiScale) + ", " +
                                          jsonNumberText(kMaxUiScale) + "], got " +
                                          jsonNumberText(scale));
        }
        if (auto* v = f.get("imgui_layout")) r_.string(*v, "/imgui_layout", s_.imguiLayout);
        if (auto* v = f.get("speak_plays")) r_.boolean(*v, "/speak_plays", s_.speakPlays);
    }

    JsonReader& reader() { return r_; }

  private:
    void readRecentFiles(const OrderedJson& v) {
        if (!v.is_array()) {
            r_.error("/recent_files", "must be an array of paths, got " + describeJson(v));
            return;
        }
        std::vector<std::string> paths;
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::string ptr = pointerAt("/recent_files", k);
            std::string path;
            if (!r_.string(v[k], ptr, path)) continue;
            if (path.empty())
                r_.error(ptr, "must be a path, got \"\"");
            else
                paths.push_back(path);
        }
        // Oldest first through addRecentFile keeps the order, uniqueness and the cap.
        for (auto it = paths.rbegin(); it != paths.rend(); ++it) s_.addRecentFile(*it);
    }

    void readWindow(const OrderedJson& v) {
        JsonFields f;
        if (!r_.object(v, "/window", {"x", "y", "width", "height", "maximized"}, f,
                       JsonReader::Unknown::Ignore))
            return;
        WindowPlacement& p = s_.window;
        constexpr int kFar = 1 << 20;  // any plausible screen coordinate
        auto integer = [&](const char* name, int lo, int hi, int& out) {
            const OrderedJson* x = f.get(name);
            return x && r_.integerIn(*x, pointerAt("/window", name), lo, hi, out);
        };
        int x = 0, y = 0;
        const bool hasX = integer("x", -kFar, kFar, x);
        const bool hasY = integer("y", -kFar, kFar, y);
        if (hasX && hasY) {
            p.x = x;
            p.y = y;
            p.positioned = true;
        }
        integer("width", 1, kFar, p.width);
        integer("height", 1, kFar, p.height);
        if (auto* m = f.get("maximized")) r_.boolean(*m, "/window/maximized", p.maximized);
    }

    EditorSettings& s_;
    JsonReader r_;
};

// "<file>: <pointer>: <message>", or "<file>:<line>:<column>: <message>" for syntax errors.
// Shown on stderr and in the window: the pointer and the message may quote the file's text.
std::string located(const std::string& file, const JsonProblem& p) {
    std::string out = printable(file);
    if (p.line > 0) out += ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
    out += ": ";
    if (!p.pointer.empty()) out += printable(p.pointer) + ": ";
    return out + printable(p.message);
}

}  // namespace

EditorSettingsLoad parseEditorSettings(const std::string& text, const std::string& displayName) {
    EditorSettingsLoad out;
    const StrictJson doc = parseStrictJson(text);
    if (!doc.ok()) {  // nothing of the file is usable
        for (const JsonProblem& p : doc.problems)
            if (p.fatal)
                out.warnings.push_back(located(displayName, p) + "; using the default settings");
        return out;
    }
    SettingsReader reader(out.settings);
    reader.reader().addParseProblems(doc.problems);  // duplicate keys: the last one is used
    reader.read(doc.value);
    for (const JsonProblem& p : reader.reader().problems())
        out.warnings.push_back(located(displayName, p));
    return out;
}

EditorSettingsLoad loadEditorSettings(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) return {};
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    if (in) text << in.rdbuf();
    if (!in || in.bad()) {
        EditorSettingsLoad out;
        out.warnings.push_back(path + ": cannot read: " + std::strerror(errno) +
                               "; using the default settings");
        return out;
    }
    return parseEditorSettings(text.str(), path);
}

std::string serializeEditorSettings(const EditorSettings& s) {
    ordered_json j;
    j["version"] = kEditorSettingsVersion;
    j["recent_files"] = s.recentFiles;
    ordered_json w;
    if (s.window.positioned) {
        w["x"] = s.window.x;
        w["y"] = s.window.y;
    }
    w["width"] = s.window.width;
    w["height"] = s.window.height;
    w["maximized"] = s.window.maximized;
    j["window"] = w;
    j["last_library"] = s.lastLibrary;
    j["ui_scale"] = s.uiScale;
    j["imgui_layout"] = s.imguiLayout;
    j["speak_plays"] = s.speakPlays;
    // Paths are bytes on Linux; ones that are not UTF-8 are written with U+FFFD, not refused.
    return j.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

void saveEditorSettings(const EditorSettings& settings, const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) detail::ensurePrivateDirectory(parent.string());
    writeFileAtomically(path, serializeEditorSettings(settings));
}

}  // namespace articula
