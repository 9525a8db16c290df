#include "articula/editing/recovery.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "articula/editing/library_commands.hpp"
#include "articula/library/library_io.hpp"
#include "editing_test_library.hpp"

namespace articula {
namespace {

using namespace articula::testing;
namespace fs = std::filesystem;

TEST(Recovery, DirectoriesFollowTheOverrideThenXdgThenHome) {
    {
        ScopedEnv s("ARTICULA_STATE_DIR", "/tmp/st");
        EXPECT_EQ(stateDirectory(), "/tmp/st");
        EXPECT_EQ(recoveryDirectory(), "/tmp/st/recovery");
    }
    ScopedEnv s("ARTICULA_STATE_DIR", std::nullopt);
    ScopedEnv home("HOME", "/home/u");
    {
        ScopedEnv x("XDG_STATE_HOME", "/xdg/state");
        EXPECT_EQ(stateDirectory(), "/xdg/state/articula");
    }
    {
        ScopedEnv x("XDG_STATE_HOME", "relative/state");  // ignored, as the XDG spec says
        EXPECT_EQ(stateDirectory(), "/home/u/.local/state/articula");
    }
    ScopedEnv x("XDG_STATE_HOME", std::nullopt);
    EXPECT_EQ(stateDirectory(), "/home/u/.local/state/articula");
    ScopedEnv noHome("HOME", std::nullopt);
    EXPECT_THROW(stateDirectory(), std::runtime_error);
}

TEST(Recovery, OneFilePerDocument) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.path());
    EXPECT_EQ(recoveryPathFor(""), dir.path() + "/recovery/untitled.json");
    const std::string a = recoveryPathFor(dir.file("a.json"));
    EXPECT_TRUE(
        std::regex_match(fs::path(a).filename().string(), std::regex("[0-9a-f]{16}\\.json")))
        << a;
    EXPECT_EQ(a, recoveryPathFor(dir.path() + "/sub/../a.json"));  // the same file
    EXPECT_NE(a, recoveryPathFor(dir.file("b.json")));
}

TEST(Recovery, RoundTripRestoresTheEditedLibraryDirty) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.file("state"));
    const std::string path = dir.file("ru.json");
    saveLibrary(editingTestLibrary(), path);
    Document doc = Document::open(path);
    doc.push(makeSetActivation("а", "jaw", {0.0, -0.45, 0.01, 1.25}));
    doc.push(makeRenamePose("о", "o"));

    EXPECT_FALSE(findRecovery());  // nothing yet, not even the directory
    writeRecovery(doc);
    EXPECT_TRUE(doc.isDirty());
    EXPECT_EQ(fs::status(dir.file("state/recovery")).permissions() & fs::perms::all,
              fs::perms::owner_all);

    const auto found = findRecovery();
    ASSERT_TRUE(found);
    EXPECT_EQ(found->path, recoveryPathFor(path));
    EXPECT_EQ(found->originalPath, path);
    EXPECT_GT(found->writtenAtMs, 0);

    const Document restored = restoreRecovery(*found);
    EXPECT_EQ(restored.path(), path);
    EXPECT_TRUE(restored.isDirty());
    EXPECT_EQ(restored.title(), "\u2022 ru.json \u2014 articula");
    expectSameLibrary(restored.library(), doc.library());
    EXPECT_FALSE(restored.canUndo());  // history is not part of a recovery file

    // The file on disk was not touched by any of this.
    const LoadResult onDisk = loadLibrary(path);
    ASSERT_TRUE(onDisk.ok());
    expectSameLibrary(*onDisk.library, editingTestLibrary());

    discardRecovery(doc);
    EXPECT_FALSE(fs::exists(found->path));
    EXPECT_FALSE(findRecovery());
    EXPECT_NO_THROW(discardRecovery(doc));  // already gone
}

TEST(Recovery, UntitledDocumentsRestoreUntitled) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.path());
    Document doc(editingTestLibrary());
    doc.push(makeSetPoseLabel("а", "A"));
    writeRecovery(doc);
    const auto found = findRecovery();
    ASSERT_TRUE(found);
    EXPECT_EQ(found->originalPath, "");
    const Document restored = restoreRecovery(*found);
    EXPECT_TRUE(restored.isUntitled());
    EXPECT_TRUE(restored.isDirty());
    EXPECT_EQ(restored.library().findPose("а")->label, "A");
}

// A character's unsaved parts and landmarks (the editor's JSON) are kept with the library and
// read back as they were; a recovery file without them gives "", and text that is not an
// object is refused before anything is written.
TEST(Recovery, KeepsACharacterSetupWithTheLibrary) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.path());
    Document doc(editingTestLibrary(), dir.file("hero.char.json"));
    doc.push(makeSetPoseLabel("а", "A"));
    writeRecovery(doc, R"({"roles": ["skin", "eyes"], "landmarks": {"chin": [0, -6, 11]}})");
    auto found = findRecovery();
    ASSERT_TRUE(found);
    const auto setup = nlohmann::json::parse(recoveredCharacterSetup(*found));
    EXPECT_EQ(setup["roles"][1], "eyes");
    EXPECT_EQ(setup["landmarks"]["chin"][1], -6);
    EXPECT_EQ(restoreRecovery(*found).library().findPose("а")->label, "A");
    writeRecovery(doc);
    found = findRecovery();
    ASSERT_TRUE(found);
    EXPECT_EQ(recoveredCharacterSetup(*found), "");
    EXPECT_THROW(writeRecovery(doc, "[1, 2]"), std::runtime_error);
    EXPECT_THROW(writeRecovery(doc, "{not json"), std::runtime_error);
}

TEST(Recovery, FindsTheNewestAndSkipsOtherFiles) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.path());
    Document a(editingTestLibrary(), dir.file("a.json"));
    Document b(editingTestLibrary(), dir.file("b.json"));
    writeRecovery(a);
    writeRecovery(b);
    // Set the times explicitly: two writes may fall in the same millisecond.
    auto setTime = [](const std::string& file, std::int64_t ms) {
        nlohmann::json j = nlohmann::json::parse(readText(file));
        j["written_at_ms"] = ms;
        writeText(file, j.dump());
    };
    setTime(recoveryPathFor(a.path()), 2000);
    setTime(recoveryPathFor(b.path()), 1000);
    writeText(dir.file("recovery/notes.txt"), "not json");
    writeText(dir.file("recovery/garbage.json"), "{ not json");
    writeText(dir.file("recovery/other.json"), "{\"articula_recovery\": 99, \"library\": {}}");

    const auto all = listRecoveries();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].originalPath, a.path());
    EXPECT_EQ(all[1].originalPath, b.path());
    EXPECT_EQ(findRecovery()->originalPath, a.path());
    discardRecoveryFile(all[0]);
    EXPECT_EQ(findRecovery()->originalPath, b.path());
}

TEST(Recovery, ABrokenRecoveryFileIsReportedNotRestored) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.path());
    Document doc(editingTestLibrary(), dir.file("a.json"));
    writeRecovery(doc);
    const std::string file = recoveryPathFor(doc.path());
    nlohmann::json j = nlohmann::json::parse(readText(file));
    j["library"]["muscles"][0]["sigma"] = -1;
    writeText(file, j.dump());
    const auto found = findRecovery();
    ASSERT_TRUE(found);
    try {
        restoreRecovery(*found);
        FAIL() << "restored a library with an error";
    } catch (const LibraryLoadError& e) {
        EXPECT_NE(std::string(e.what()).find(file + ": /muscles/0/sigma: must be > 0, got -1"),
                  std::string::npos)
            << e.what();
    }
    writeText(file, "{\"articula_recovery\": 1}");
    RecoveryFile f{file, "", 0};
    EXPECT_THROW(restoreRecovery(f), LibraryLoadError);
}

// A hostile file in the state directory: a "library" nested a million levels deep once passed
// nlohmann's parser and then overflowed the stack when written out again for the library
// reader (fuzz_recovery). It is not offered; restoring it directly is refused.
TEST(Recovery, ADeeplyNestedRecoveryFileIsNotOfferedAndDoesNotCrash) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.path());
    const std::size_t depth = 1000000;
    fs::create_directories(dir.file("recovery"));
    const std::string file = dir.file("recovery/0123456789abcdef.json");
    writeText(file, "{\"articula_recovery\": 1, \"written_at_ms\": 1, \"library\": " +
                        std::string(depth, '[') + std::string(depth, ']') + "}");
    EXPECT_TRUE(listRecoveries().empty());
    EXPECT_THROW(restoreRecovery(RecoveryFile{file, "", 1}), LibraryLoadError);
}

// A file too large to be a recovery file is not read into memory whole.
TEST(Recovery, AHugeFileIsNotOffered) {
    TempDir dir;
    ScopedEnv s("ARTICULA_STATE_DIR", dir.path());
    Document doc(editingTestLibrary(), dir.file("a.json"));
    writeRecovery(doc);
    ASSERT_EQ(listRecoveries().size(), 1u);
    fs::resize_file(recoveryPathFor(doc.path()), std::uintmax_t(1) << 40);  // sparse: 1 TiB
    EXPECT_TRUE(listRecoveries().empty());
}

}  // namespace
}  // namespace articula
