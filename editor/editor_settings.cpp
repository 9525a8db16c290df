#include "editor_settings.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "articula/io/atomic_file.hpp"
#include "articula/io/user_dirs.hpp"

namespace articula {

namespace fs = std::filesystem;
using nlohmann::json;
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

// Reads fields into settings, leaving the default and adding a warning for each bad one.
class SettingsReader {
  public:
    SettingsReader(std::string file, EditorSettingsLoad& out) : file_(std::move(file)), out_(out) {}

    void warn(const std::string& pointer, const std::string& what) {
        out_.warnings.push_back(file_ + ": " + (pointer.empty() ? "" : pointer + ": ") + what);
    }

    void read(const json& doc) {
        if (!doc.is_object()) {
            warn("", "must be a JSON object; using the default settings");
            return;
        }
        auto& s = out_.settings;
        if (auto it = doc.find("version");
            it != doc.end() && (!it->is_number_integer() || it->get<int>() < 1))
            warn("/version", "must be an integer >= 1");
        if (auto it = doc.find("recent_files"); it != doc.end()) {
            if (!it->is_array()) {
                warn("/recent_files", "must be an array of paths");
            } else {
                for (std::size_t k = 0; k < it->size(); ++k) {
                    const json& p = (*it)[k];
                    if (!p.is_string() || p.get<std::string>().empty()) {
                        warn("/recent_files/" + std::to_string(k), "must be a non-empty path");
                    }
                }
                // Oldest first through addRecentFile keeps the order, uniqueness and the cap.
                for (std::size_t k = it->size(); k-- > 0;)
                    if ((*it)[k].is_string()) s.addRecentFile((*it)[k].get<std::string>());
            }
        }
        if (auto it = doc.find("window"); it != doc.end()) readWindow(*it);
        if (auto it = doc.find("last_library"); it != doc.end()) {
            if (it->is_string())
                s.lastLibrary = it->get<std::string>();
            else
                warn("/last_library", "must be a path (a string)");
        }
        if (auto it = doc.find("ui_scale"); it != doc.end()) {
            const bool ok =
                it->is_number() && (it->get<double>() == 0.0 || (it->get<double>() >= kMinUiScale &&
                                                                 it->get<double>() <= kMaxUiScale));
            if (ok)
                s.uiScale = it->get<double>();
            else
                warn("/ui_scale",
                     "must be 0 (automatic) or a number in [0.5, 4], got " + it->dump());
        }
        if (auto it = doc.find("imgui_layout"); it != doc.end()) {
            if (it->is_string())
                s.imguiLayout = it->get<std::string>();
            else
                warn("/imgui_layout", "must be a string");
        }
    }

  private:
    bool integer(const json& w, const char* key, int lo, int hi, int& out) {
        auto it = w.find(key);
        if (it == w.end()) return false;
        if (!it->is_number_integer() || it->get<long long>() < lo || it->get<long long>() > hi) {
            warn(std::string("/window/") + key, "must be an integer in [" + std::to_string(lo) +
                                                    ", " + std::to_string(hi) + "], got " +
                                                    it->dump());
            return false;
        }
        out = it->get<int>();
        return true;
    }

    void readWindow(const json& w) {
        if (!w.is_object()) {
            warn("/window", "must be an object");
            return;
        }
        WindowPlacement& p = out_.settings.window;
        constexpr int kFar = 1 << 20;  // any plausible screen coordinate
        int x = 0, y = 0;
        const bool hasX = integer(w, "x", -kFar, kFar, x);
        const bool hasY = integer(w, "y", -kFar, kFar, y);
        if (hasX && hasY) {
            p.x = x;
            p.y = y;
            p.positioned = true;
        }
        integer(w, "width", 1, kFar, p.width);
        integer(w, "height", 1, kFar, p.height);
        if (auto it = w.find("maximized"); it != w.end()) {
            if (it->is_boolean())
                p.maximized = it->get<bool>();
            else
                warn("/window/maximized", "must be true or false");
        }
    }

    std::string file_;
    EditorSettingsLoad& out_;
};

}  // namespace

EditorSettingsLoad parseEditorSettings(const std::string& text, const std::string& displayName) {
    EditorSettingsLoad out;
    SettingsReader reader(displayName, out);
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::parse_error& e) {
        reader.warn("",
                    std::string("not valid JSON (") + e.what() + "); using the default settings");
        return out;
    }
    reader.read(doc);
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
    // Paths are bytes on Linux; ones that are not UTF-8 are written with U+FFFD, not refused.
    return j.dump(2, ' ', false, ordered_json::error_handler_t::replace) + "\n";
}

void saveEditorSettings(const EditorSettings& settings, const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) detail::ensurePrivateDirectory(parent.string());
    writeFileAtomically(path, serializeEditorSettings(settings));
}

}  // namespace articula
