#include "articula/editing/document.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "articula/editing/library_commands.hpp"
#include "articula/io/atomic_file.hpp"
#include "articula/library/library_io.hpp"
#include "editing_test_library.hpp"

namespace articula {
namespace {

using namespace articula::testing;

MuscleActivation jawOpen(double beta0) {
    return {0.0, beta0, 0.0, {}};
}

TEST(Document, NewIsUntitledAndClean) {
    Document doc;
    EXPECT_TRUE(doc.isUntitled());
    EXPECT_FALSE(doc.isDirty());
    EXPECT_EQ(doc.title(), "untitled \u2014 articula");
    expectSameLibrary(doc.library(), makeStarterLibrary());
    EXPECT_EQ(doc.save(), "The library has no file yet: use Save As.");
}

TEST(Document, OpenEditSaveUndoRedoTracksDirty) {
    TempDir dir;
    const std::string path = dir.file("ru.json");
    saveLibrary(editingTestLibrary(), path);

    Document doc = Document::open(path);
    EXPECT_EQ(doc.path(), path);
    EXPECT_FALSE(doc.isDirty());
    EXPECT_EQ(doc.title(), "ru.json \u2014 articula");
    EXPECT_TRUE(doc.loadWarnings().empty());

    ASSERT_TRUE(doc.push(makeSetActivation("а", "jaw", jawOpen(-0.4))));
    EXPECT_TRUE(doc.isDirty());
    EXPECT_EQ(doc.title(), "\u2022 ru.json \u2014 articula");
    EXPECT_EQ(doc.undoName(), "Set jaw in а");

    ASSERT_EQ(doc.save(), "");
    EXPECT_FALSE(doc.isDirty());
    // The file holds the change and loads back to the same library.
    const LoadResult reread = loadLibrary(path);
    ASSERT_TRUE(reread.ok()) << reread.formatted();
    EXPECT_EQ(reread.library->findPose("а")->muscles.at("jaw").beta0, -0.4);
    expectSameLibrary(*reread.library, doc.library());

    doc.undo();
    EXPECT_TRUE(doc.isDirty());  // before the saved state
    doc.redo();
    EXPECT_FALSE(doc.isDirty());  // back at it
    doc.undo();
    ASSERT_TRUE(doc.push(makeSetActivation("а", "jaw", jawOpen(-0.2))));
    EXPECT_TRUE(doc.isDirty());  // the saved state is no longer reachable by undo/redo
    EXPECT_FALSE(doc.canRedo());
}

TEST(Document, OpenRefusesABrokenFileWithItsIssuesAndLeavesTheDocument) {
    TempDir dir;
    const std::string good = dir.file("good.json");
    saveLibrary(editingTestLibrary(), good);
    Document doc = Document::open(good);
    doc.push(makeSetPoseLabel("а", "changed"));

    const std::string bad = dir.file("bad.json");
    writeText(bad, "{\n  \"format_version\": 1,\n  \"name\" \"x\"\n}\n");
    try {
        doc = Document::open(bad);
        FAIL() << "opened a broken file";
    } catch (const LibraryLoadError& e) {
        ASSERT_FALSE(e.result().issues.empty());
        EXPECT_EQ(e.result().issues[0].line, 3);
        EXPECT_EQ(std::string(e.what()), e.result().formatted());
        EXPECT_NE(std::string(e.what()).find("bad.json:3:"), std::string::npos) << e.what();
    }
    EXPECT_EQ(doc.path(), good);
    EXPECT_TRUE(doc.isDirty());
    EXPECT_EQ(doc.library().findPose("а")->label, "changed");

    EXPECT_THROW(Document::open(dir.file("missing.json")), LibraryLoadError);
}

TEST(Document, OpenKeepsWarnings) {
    TempDir dir;
    PoseLibrary lib = editingTestLibrary();
    lib.findPose("ь")->muscles["jaw"] = jawOpen(0.1);  // ignored: keeps the previous shape
    const std::string path = dir.file("warn.json");
    saveLibrary(lib, path);
    const Document doc = Document::open(path);
    ASSERT_EQ(doc.loadWarnings().size(), 1u);
    EXPECT_TRUE(doc.loadWarnings()[0].warning);
    EXPECT_EQ(doc.loadWarnings()[0].pointer, "/poses/3/muscles");
}

TEST(Document, SaveAsAdoptsTheNewPath) {
    TempDir dir;
    Document doc(editingTestLibrary());
    doc.push(makeRenameMuscle("brow", "brow_raise"));
    const std::string path = dir.file("new.json");
    ASSERT_EQ(doc.saveAs(path), "");
    EXPECT_EQ(doc.path(), path);
    EXPECT_FALSE(doc.isDirty());
    const LoadResult r = loadLibrary(path);
    ASSERT_TRUE(r.ok()) << r.formatted();
    EXPECT_GE(r.library->muscleIndex("brow_raise"), 0);
}

TEST(Document, FailedSaveChangesNothingAndStaysDirty) {
    TempDir dir;
    const std::string path = dir.file("lib.json");
    saveLibrary(editingTestLibrary(), path);
    const std::string before = readText(path);
    Document doc = Document::open(path);
    doc.push(makeSetPoseLabel("а", "changed"));

    // A crash between writing the temporary file and the rename.
    setAtomicWriteFaultHookForTesting(
        [](const std::string&) { throw std::runtime_error("simulated crash"); });
    const std::string err = doc.save();
    setAtomicWriteFaultHookForTesting({});
    EXPECT_EQ(err, "simulated crash");
    EXPECT_TRUE(doc.isDirty());
    EXPECT_EQ(readText(path), before);

    // A directory that does not exist: the message names the file.
    const std::string elsewhere = dir.file("no/such/dir/lib.json");
    const std::string err2 = doc.saveAs(elsewhere);
    EXPECT_NE(err2.find("cannot write " + elsewhere), std::string::npos) << err2;
    EXPECT_EQ(doc.path(), path);
    EXPECT_TRUE(doc.isDirty());
}

TEST(Document, RefusesToWriteALibraryThatWouldNotLoadBack) {
    TempDir dir;
    Document doc(editingTestLibrary());
    PoseLibrary broken = editingTestLibrary();
    broken.poses.erase(broken.poses.begin());  // no rest pose
    ASSERT_TRUE(doc.push(makeReplaceLibrary("Import", broken)));
    const std::string path = dir.file("x.json");
    const std::string err = doc.saveAs(path);
    EXPECT_EQ(err.rfind("Not saved: the library would not load back:\n", 0), 0u) << err;
    EXPECT_NE(err.find("no \"rest\" pose"), std::string::npos) << err;
    EXPECT_FALSE(std::filesystem::exists(path));
    EXPECT_TRUE(doc.isUntitled());
}

TEST(Document, SaveIsRefusedDuringADrag) {
    TempDir dir;
    Document doc(editingTestLibrary(), dir.file("x.json"));
    doc.beginGroup("Drag");
    doc.push(makeSetActivation("а", "jaw", jawOpen(-0.1)));
    EXPECT_EQ(doc.save(), "Finish the current edit before saving.");
    EXPECT_FALSE(std::filesystem::exists(dir.file("x.json")));
    doc.cancelGroup();
    EXPECT_FALSE(doc.isDirty());
}

TEST(Document, RefusedCommandsChangeNothing) {
    Document doc(editingTestLibrary());
    const auto rev = doc.revision();
    std::string why;
    const auto cmd = makeDeletePose(kRestPoseKey);
    EXPECT_FALSE(doc.canRun(*cmd, &why));
    EXPECT_EQ(why, "The rest pose cannot be deleted: every phrase starts and ends with it.");
    why.clear();
    EXPECT_FALSE(doc.push(makeDeletePose(kRestPoseKey), &why));
    EXPECT_FALSE(why.empty());
    EXPECT_EQ(doc.revision(), rev);
    EXPECT_FALSE(doc.isDirty());
    EXPECT_FALSE(doc.canUndo());
}

TEST(Document, RevisionsDifferAcrossDocuments) {
    Document a(editingTestLibrary());
    Document b(editingTestLibrary());
    EXPECT_NE(a.revision(), b.revision());
    const auto before = a.revision();
    a.push(makeSetPoseLabel("а", "x"));
    EXPECT_NE(a.revision(), before);
    EXPECT_NE(a.revision(), b.revision());
}

// A short authoring session on the default head, undone to the start and redone to the end.
TEST(Document, AuthoringSessionUndoesToTheStartAndRedoesToTheEnd) {
    TempDir dir;
    Document doc;  // the starter library: default head, rest pose only
    const std::string start = serializeLibrary(doc.library());
    const int nu = doc.library().head.spec.nu;
    auto push = [&](std::unique_ptr<Command> c) {
        std::string why;
        ASSERT_TRUE(doc.push(std::move(c), &why)) << why;
    };
    push(makeAddMuscle({"jaw", "", nu / 2.0, 6, 2.0, {}, ""}));
    push(makeAddMuscle({"corner_L", "", nu / 2.0 + 4, 10, 1.5, {}, ""}));
    push(makeCreateMirror("corner_L", mirrorMuscleName("corner_L")));
    Pose a;
    a.key = "а";
    push(makeAddPose(a));
    doc.beginGroup("Change jaw beta0");
    for (int k = 1; k <= 30; ++k) push(makeSetActivation("а", "jaw", jawOpen(-0.01 * k)));
    doc.endGroup();
    push(makeRecordFaceAsPose("о", {{"corner_L", {-0.05, 0.0, 0.02, {}}}}));
    push(makeSetAlias("ё", "о"));
    LibraryMetadata m = metadataOf(doc.library());
    m.language = "ru";
    push(makeSetLibraryMetadata(m));
    push(makeSetControlPoints(
        withMirroredPartners(doc.library().head, {{nu / 2 + 3 + nu * 20, {0.4, 0.3, 1.05}}})));
    push(makeDeleteMuscle("corner_L"));  // bakes corner_R
    EXPECT_EQ(doc.history().size(), 10u);

    ASSERT_EQ(doc.saveAs(dir.file("session.json")), "");
    const std::string end = serializeLibrary(doc.library());
    const Document reopened = Document::open(dir.file("session.json"));
    EXPECT_EQ(serializeLibrary(reopened.library()), end);
    EXPECT_GE(reopened.library().muscleIndex("corner_R"), 0);
    EXPECT_EQ(reopened.library().muscles[1].mirrorOf, "");

    while (doc.undo()) {
    }
    EXPECT_EQ(serializeLibrary(doc.library()), start);
    EXPECT_TRUE(doc.isDirty());
    while (doc.redo()) {
    }
    EXPECT_EQ(serializeLibrary(doc.library()), end);
    EXPECT_FALSE(doc.isDirty());
}

}  // namespace
}  // namespace articula
