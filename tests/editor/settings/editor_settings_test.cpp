#include "settings/editor_settings.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "editing_test_library.hpp"

namespace articula {
namespace {

using namespace articula::testing;

void expectSameSettings(const EditorSettings& a, const EditorSettings& b) {
    EXPECT_EQ(a.recentFiles, b.recentFiles);
    EXPECT_EQ(a.window.x, b.window.x);
    EXPECT_EQ(a.window.y, b.window.y);
    EXPECT_EQ(a.window.positioned, b.window.positioned);
    EXPECT_EQ(a.window.width, b.window.width);
    EXPECT_EQ(a.window.height, b.window.height);
    EXPECT_EQ(a.window.maximized, b.window.maximized);
    EXPECT_EQ(a.lastLibrary, b.lastLibrary);
    EXPECT_EQ(a.uiScale, b.uiScale);
    EXPECT_EQ(a.imguiLayout, b.imguiLayout);
    EXPECT_EQ(a.speakPlays, b.speakPlays);
}

TEST(EditorSettings, RoundTripThroughTheFile) {
    TempDir dir;
    EditorSettings s;
    s.addRecentFile("/data/ru.json");
    s.addRecentFile("/data/en.json");
    s.window = {-40, 25, true, 1600, 900, true};
    s.lastLibrary = "/data/en.json";
    s.uiScale = 1.5;
    s.imguiLayout = "[Window][Poses]\nPos=0,0\nSize=300,700\n";
    EXPECT_FALSE(s.speakPlays);  // Speak does not start playback unless asked to
    s.speakPlays = true;
    const std::string path = dir.file("config/editor.json");  // the directory is created
    saveEditorSettings(s, path);
    const std::string first = readText(path);
    const EditorSettingsLoad loaded = loadEditorSettings(path);
    EXPECT_TRUE(loaded.warnings.empty());
    expectSameSettings(loaded.settings, s);
    EXPECT_EQ(loaded.settings.recentFiles[0], "/data/en.json");
    saveEditorSettings(loaded.settings, path);
    EXPECT_EQ(readText(path), first);  // deterministic
}

TEST(EditorSettings, UnpositionedWindowStaysUnpositioned) {
    EditorSettings s;
    s.window.width = 800;
    const auto loaded = parseEditorSettings(serializeEditorSettings(s), "e.json");
    EXPECT_FALSE(loaded.settings.window.positioned);
    EXPECT_EQ(loaded.settings.window.width, 800);
}

TEST(EditorSettings, RecentFilesAreUniqueNewestFirstAndCapped) {
    EditorSettings s;
    for (int k = 0; k < 12; ++k) s.addRecentFile("/lib/" + std::to_string(k) + ".json");
    ASSERT_EQ(s.recentFiles.size(), kMaxRecentFiles);
    EXPECT_EQ(s.recentFiles.front(), "/lib/11.json");
    EXPECT_EQ(s.recentFiles.back(), "/lib/2.json");
    s.addRecentFile("/lib/x/../5.json");  // the same file spelled differently moves to the front
    EXPECT_EQ(s.recentFiles.size(), kMaxRecentFiles);
    EXPECT_EQ(s.recentFiles.front(), "/lib/5.json");
    EXPECT_EQ(std::count(s.recentFiles.begin(), s.recentFiles.end(), "/lib/5.json"), 1);
    s.removeRecentFile("/lib/5.json");
    EXPECT_EQ(s.recentFiles.front(), "/lib/11.json");
    s.addRecentFile("");
    EXPECT_EQ(s.recentFiles.front(), "/lib/11.json");
    s.addRecentFile("relative.json");
    EXPECT_TRUE(std::filesystem::path(s.recentFiles.front()).is_absolute());
}

TEST(EditorSettings, MissingFileGivesDefaultsSilently) {
    TempDir dir;
    const auto loaded = loadEditorSettings(dir.file("none.json"));
    EXPECT_TRUE(loaded.warnings.empty());
    expectSameSettings(loaded.settings, EditorSettings{});
}

TEST(EditorSettings, BadContentGivesDefaultsWithWarnings) {
    auto loaded = parseEditorSettings("{ \"ui_scale\": ", "editor.json");
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0],
              "editor.json:1:15: syntax error: unexpected end of input; expected '[', '{', or a "
              "literal; using the default settings");
    expectSameSettings(loaded.settings, EditorSettings{});

    loaded = parseEditorSettings(R"({"version": 1, "ui_scale": 9, "recent_files": ["/a.json", 3],
        "window": {"width": -5, "height": 500, "x": 10}, "last_library": "/a.json",
        "speak_plays": "yes", "future_field": {"x": 1}})",
                                 "editor.json");
    ASSERT_EQ(loaded.warnings.size(), 4u);
    EXPECT_EQ(loaded.warnings[0], "editor.json: /recent_files/1: must be a string, got 3");
    EXPECT_EQ(loaded.warnings[1], "editor.json: /window/width: must be in 1..1048576, got -5");
    EXPECT_EQ(loaded.warnings[2],
              "editor.json: /ui_scale: must be 0 (automatic) or a number in "
              "[0.5, 4], got 9");
    EXPECT_EQ(loaded.warnings[3], "editor.json: /speak_plays: must be true or false, got \"yes\"");
    EXPECT_FALSE(loaded.settings.speakPlays);
    // What was valid is kept.
    EXPECT_EQ(loaded.settings.uiScale, 0.0);
    EXPECT_EQ(loaded.settings.recentFiles, std::vector<std::string>{"/a.json"});
    EXPECT_EQ(loaded.settings.window.width, 1280);
    EXPECT_EQ(loaded.settings.window.height, 500);
    EXPECT_FALSE(loaded.settings.window.positioned);  // x without y
    EXPECT_EQ(loaded.settings.lastLibrary, "/a.json");

    loaded = parseEditorSettings("[1, 2]", "editor.json");
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0], "editor.json: must be a JSON object; using the default settings");
}

// The settings are read with the pose libraries' strict reader: every bad value is named by
// the file and its JSON pointer (syntax errors by line:column), and what is valid is kept.
TEST(EditorSettings, BadFilesGiveLocatedWarnings) {
    auto loaded = parseEditorSettings(
        "{\n  \"version\": 1,\n  \"window\": {\"width\": 800,\n    \"height\": 600 600}\n}",
        "/cfg/editor.json");
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0],
              "/cfg/editor.json:4:19: syntax error: unexpected number literal; expected '}'; "
              "using the default settings");
    expectSameSettings(loaded.settings, EditorSettings{});

    loaded = parseEditorSettings(R"({"version": "one", "recent_files": {"a": 1},
        "window": {"x": 1.5, "y": 2, "height": "tall", "maximized": 1, "tiling": true},
        "last_library": ["/a.json"], "ui_scale": "big", "imgui_layout": null,
        "ui_scale": 2})",
                                 "editor.json");
    const std::vector<std::string> expected = {
        "editor.json: /ui_scale: duplicate key \"ui_scale\" (the last one is used)",
        "editor.json: /version: must be an integer, got \"one\"",
        "editor.json: /recent_files: must be an array of paths, got an object",
        "editor.json: /window/x: must be an integer, got 1.5",
        "editor.json: /window/height: must be an integer, got \"tall\"",
        "editor.json: /window/maximized: must be true or false, got 1",
        "editor.json: /last_library: must be a string, got an array",
        "editor.json: /imgui_layout: must be a string, got null",
    };
    EXPECT_EQ(loaded.warnings, expected);
    EXPECT_EQ(loaded.settings.uiScale, 2.0);          // the last of the duplicates, and valid
    EXPECT_FALSE(loaded.settings.window.positioned);  // y without a valid x
    EXPECT_EQ(loaded.settings.window.height, 720);

    loaded = parseEditorSettings(R"({"version": 0, "recent_files": ["", "/b.json"]})", "e.json");
    const std::vector<std::string> expected2 = {
        "e.json: /version: must be >= 1, got 0",
        "e.json: /recent_files/0: must be a path, got \"\""};
    EXPECT_EQ(loaded.warnings, expected2);
    EXPECT_EQ(loaded.settings.recentFiles, std::vector<std::string>{"/b.json"});
}

TEST(EditorSettings, BadFileOnDiskIsNamedByItsPath) {
    TempDir dir;
    const std::string path = dir.file("editor.json");
    writeText(path, "{\"ui_scale\": 9}");
    const auto loaded = loadEditorSettings(path);
    ASSERT_EQ(loaded.warnings.size(), 1u);
    EXPECT_EQ(loaded.warnings[0],
              path + ": /ui_scale: must be 0 (automatic) or a number in [0.5, 4], got 9");
}

TEST(EditorSettings, PathFollowsTheOverride) {
    {
        ScopedEnv c("ARTICULA_CONFIG_DIR", "/tmp/cfg");
        EXPECT_EQ(editorSettingsPath(), "/tmp/cfg/editor.json");
    }
    ScopedEnv c("ARTICULA_CONFIG_DIR", std::nullopt);
    ScopedEnv x("XDG_CONFIG_HOME", "/xdg/cfg");
    EXPECT_EQ(editorSettingsPath(), "/xdg/cfg/articula/editor.json");
    ScopedEnv x2("XDG_CONFIG_HOME", std::nullopt);
    ScopedEnv h("HOME", "/home/u");
    EXPECT_EQ(editorSettingsPath(), "/home/u/.config/articula/editor.json");
}

TEST(EditorSettings, SaveFailureThrowsNamingTheFile) {
    TempDir dir;
    writeText(dir.file("blocker"), "a file, not a directory");
    const std::string path = dir.file("blocker/editor.json");
    try {
        saveEditorSettings(EditorSettings{}, path);
        FAIL() << "saved under a file";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(dir.file("blocker")), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace articula
