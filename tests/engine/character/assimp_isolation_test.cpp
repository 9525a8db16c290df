// Assimp in its own process (character/assimp_mesh.hpp): a real file read by
// articula-assimp-reader, from several threads at once, and every way the child can go wrong
// (stand-in readers) turned into an error naming the file, in bounded time.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include "articula/character/assimp_mesh.hpp"
#include "character_test_heads.hpp"
#include "test_files.hpp"

using namespace articula::character;

namespace {

class AssimpIsolation : public articula::test::ScratchDirTest {
  protected:
    void SetUp() override {
        ScratchDirTest::SetUp();
        obj_ = dir_ + "/tri.obj";
        std::ofstream(obj_) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
    }
    // A stand-in reader: a shell script with this body.
    std::string reader(const std::string& name, const std::string& body) {
        const std::string path = dir_ + "/" + name;
        std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
        ::chmod(path.c_str(), 0755);
        return path;
    }
    std::string errorOf(const AssimpReadOptions& options) {
        try {
            readAssimpMesh(obj_, options);
        } catch (const CharacterError& e) {
            return e.what();
        }
        return "(read)";
    }
    std::string obj_;
};

}  // namespace

TEST_F(AssimpIsolation, TheReaderProgramReadsARealFile) {
    const CharacterMesh mesh = readAssimpMesh(obj_);
    ASSERT_EQ(mesh.primitives.size(), 1u);
    EXPECT_EQ(mesh.path, obj_);
    EXPECT_EQ(mesh.primitives[0].positions.size(), 4u);
    EXPECT_EQ(mesh.primitives[0].triangles.size(), 6u);
}

TEST_F(AssimpIsolation, SeveralThreadsReadAtOnce) {
    const std::string head = articula::test::ictHeadPath();
    const CharacterMesh one = readAssimpMesh(head);
    std::vector<std::future<CharacterMesh>> reads;
    for (int k = 0; k < 4; ++k)
        reads.push_back(std::async(std::launch::async, [&] { return readAssimpMesh(head); }));
    for (auto& r : reads) {
        const CharacterMesh mesh = r.get();
        ASSERT_EQ(mesh.primitives.size(), one.primitives.size());
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
            EXPECT_EQ(mesh.primitives[p].positions, one.primitives[p].positions);
            EXPECT_EQ(mesh.primitives[p].triangles, one.primitives[p].triangles);
        }
    }
}

TEST_F(AssimpIsolation, AChildThatDiesOrFailsIsAnErrorAboutTheFile) {
    AssimpReadOptions o;
    o.reader = reader("segv", "kill -SEGV $$");
    EXPECT_EQ(errorOf(o).rfind(obj_ + ": Assimp crashed reading it (signal 11, SIGSEGV)", 0), 0u)
        << errorOf(o);
    o.reader = reader("abort", "kill -ABRT $$");
    EXPECT_EQ(errorOf(o).rfind(obj_ + ": Assimp crashed reading it (signal 6, SIGABRT)", 0), 0u)
        << errorOf(o);
    o.reader = reader("exit", "exit 3");
    EXPECT_EQ(errorOf(o), obj_ + ": the Assimp reader failed (exit 3)");
    o.reader = reader("nothing", "exit 0");
    EXPECT_EQ(errorOf(o), obj_ +
                              ": the Assimp reader's reply is malformed at byte 0: 0 bytes, "
                              "shorter than its 24-byte header");
    o.reader = dir_ + "/absent";
    EXPECT_EQ(errorOf(o), obj_ + ": cannot read it: cannot run the Assimp reader " + dir_ +
                              "/absent: No such file or directory");
}

TEST_F(AssimpIsolation, AChildThatHangsIsStoppedAtTheTimeout) {
    AssimpReadOptions o;
    o.reader = reader("hang", "exec sleep 60");
    o.timeout = std::chrono::milliseconds(300);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(errorOf(o), obj_ + ": Assimp did not finish reading it in 0.3 s (stopped)");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
    // A child that keeps writing but never ends is stopped the same way.
    o.reader = reader("endless", "while :; do echo x; sleep 0.05; done");
    EXPECT_EQ(errorOf(o), obj_ + ": Assimp did not finish reading it in 0.3 s (stopped)");
}

TEST_F(AssimpIsolation, CancelStopsTheChild) {
    AssimpReadOptions o;
    o.reader = reader("hang", "exec sleep 60");
    int asked = 0;
    o.keepGoing = [&] { return ++asked < 3; };
    const auto start = std::chrono::steady_clock::now();
    EXPECT_THROW(readAssimpMesh(obj_, o), AssimpReadCancelled);
    EXPECT_EQ(asked, 3);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

// The editor's Cancel during the read: the fit's progress callback is asked while the child
// reads, and saying no is FitCancelled, not an error about the file.
TEST_F(AssimpIsolation, TheFitIsCancelledWhileAssimpReads) {
    ::setenv("ARTICULA_ASSIMP_READER", reader("hang", "exec sleep 60").c_str(), 1);
    FitOptions o;
    int asked = 0;
    o.progress = [&](double, std::string_view step) {
        EXPECT_EQ(step, "reading the mesh");
        return ++asked < 3;
    };
    EXPECT_THROW(fitCharacter(obj_, articula::test::shippedRussian(), o), FitCancelled);
    ::unsetenv("ARTICULA_ASSIMP_READER");
    EXPECT_EQ(asked, 3);
}

TEST(AssimpTimeout, GrowsWithTheFile) {
    EXPECT_EQ(assimpReadTimeout(0), std::chrono::seconds(60));
    EXPECT_EQ(assimpReadTimeout(kMaxMeshFileBytes), std::chrono::seconds(60 + 512));
}
