// The character file (round trip, located errors, a changed mesh), the landmarks file, a mesh
// with no face, and a sealed mouth.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "articula/character/character.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/character/mesh_reader.hpp"
#include "articula/character/parts.hpp"
#include "character_test_heads.hpp"
#include "test_files.hpp"

namespace articula::character {
namespace {

class CharacterFileTest : public test::ScratchDirTest {
  protected:
    std::string write(const std::string& name, const std::string& text) {
        const std::string path = dir_ + "/" + name;
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }
};

TEST_F(CharacterFileTest, RoundTripKeepsEverything) {
    const CharacterFile& c = test::fittedHead(test::ictHeadPath()).fitted.file;
    const std::string text = serializeCharacterFile(c);
    EXPECT_TRUE(isCharacterText(text));
    const CharacterFile back = parseCharacterFile(text, dir_ + "/x.json");
    EXPECT_EQ(serializeCharacterFile(back), text);
    EXPECT_EQ(back.meshSha256, c.meshSha256);
    EXPECT_EQ(back.parts.size(), c.parts.size());
    EXPECT_DOUBLE_EQ(back.figures.meanPercent, c.figures.meanPercent);
    EXPECT_EQ(back.library.head.rest.size(), c.library.head.rest.size());
}

TEST_F(CharacterFileTest, BadValuesAreNamedByTheirPointer) {
    auto doc = nlohmann::json::parse(
        serializeCharacterFile(test::fittedHead(test::ictHeadPath()).fitted.file));
    auto expectError = [&](nlohmann::json d, const std::string& where) {
        const std::string path = write("bad.json", d.dump());
        try {
            readCharacterFile(path);
            ADD_FAILURE() << "no error for " << where;
        } catch (const CharacterError& e) {
            EXPECT_NE(std::string(e.what()).find(path + ": " + where), std::string::npos)
                << e.what();
        }
    };
    auto d = doc;
    d["fit"]["mean_percent"] = "small";
    expectError(d, "/fit/mean_percent");
    d = doc;
    d["parts"][0]["role"] = "hair";
    expectError(d, "/parts/0/role");
    d = doc;
    d["mesh"]["sha256"] = "xyz";
    expectError(d, "/mesh/sha256");
    d = doc;
    d["landmarks"].erase("chin");
    expectError(d, "/landmarks/chin");
    d = doc;
    d["library"]["head"]["orders"] = "cubic";
    expectError(d, "/library");
    d = doc;
    d["version"] = 7;
    expectError(d, "/version");
    const std::string path = write("truncated.json", doc.dump().substr(0, 100));
    EXPECT_THROW(readCharacterFile(path), CharacterError);
}

TEST_F(CharacterFileTest, AChangedMeshIsRefused) {
    const std::string mesh = dir_ + "/head.obj";
    std::filesystem::copy_file(test::ictHeadPath(), mesh);
    CharacterFile c = test::fittedHead(test::ictHeadPath()).fitted.file;
    c.meshPath = "head.obj";
    const std::string file = dir_ + "/head.char.json";
    saveCharacterFile(c, file);
    const CharacterFile back = readCharacterFile(file);
    EXPECT_NO_THROW(loadCharacterMesh(back, file));
    std::ofstream(mesh, std::ios::app) << "# changed\n";
    try {
        loadCharacterMesh(back, file);
        ADD_FAILURE() << "a changed mesh was taken";
    } catch (const CharacterError& e) {
        EXPECT_NE(std::string(e.what()).find("changed since the fit"), std::string::npos)
            << e.what();
    }
}

TEST_F(CharacterFileTest, Sha256OfKnownBytes) {
    EXPECT_EQ(sha256File(write("abc", "abc")),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256File(write("empty", "")),
              "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_F(CharacterFileTest, ALandmarksFileOverridesTheFoundOnes) {
    CharacterMesh mesh = readCharacterMeshFile(test::ictHeadPath());
    classifyByName(mesh, {});
    const FaceLandmarks found = findLandmarks(mesh);
    const std::string path =
        write("marks.json", R"({"nose_tip": [0, 0.2, 13.1], "chin": [0, -6.3, 11.0]})");
    const FaceLandmarks l = readLandmarksFile(path, mesh, &found);
    EXPECT_DOUBLE_EQ(l.noseTip.y, 0.2);
    EXPECT_DOUBLE_EQ(l.chin.y, -6.3);
    EXPECT_DOUBLE_EQ(l.mouthCornerLeft.x, found.mouthCornerLeft.x);
    // Without found landmarks every name is needed; bad values are located.
    EXPECT_THROW(readLandmarksFile(path, mesh, nullptr), CharacterError);
    try {
        readLandmarksFile(write("bad.json", R"({"nose_tip": [0, "up", 1]})"), mesh, &found);
        ADD_FAILURE();
    } catch (const CharacterError& e) {
        EXPECT_NE(std::string(e.what()).find("/nose_tip"), std::string::npos) << e.what();
    }
    EXPECT_THROW(readLandmarksFile(write("u.json", R"({"nose": [0, 0, 0]})"), mesh, &found),
                 CharacterError);
}

// A smooth ball: skin, but no face.
CharacterMesh ball() {
    CharacterMesh mesh;
    mesh.path = "ball";
    CharacterPrimitive p;
    p.name = "skin";
    p.role = PartRole::Skin;
    const int nu = 64, nv = 32;
    for (int j = 0; j <= nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const double b = M_PI * (double(j) / nv - 0.5), a = 2 * M_PI * i / nu;
            p.positions.push_back(
                glm::vec3(std::cos(b) * std::sin(a), std::sin(b), std::cos(b) * std::cos(a)));
        }
    for (int j = 0; j < nv; ++j)
        for (int i = 0; i < nu; ++i) {
            const std::uint32_t a = std::uint32_t(j * nu + i),
                                b = std::uint32_t(j * nu + (i + 1) % nu);
            p.triangles.insert(p.triangles.end(), {a, b, a + nu, b, b + nu, a + nu});
        }
    mesh.primitives.push_back(p);
    return mesh;
}

TEST(CharacterLandmarks, AMeshWithNoFaceGetsAClearMessage) {
    try {
        findLandmarks(ball());
        ADD_FAILURE() << "a ball has a face?";
    } catch (const CharacterError& e) {
        EXPECT_NE(std::string(e.what()).find("no face found"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("--landmarks"), std::string::npos) << e.what();
    }
}

TEST(CharacterLandmarks, ASealedMouthIsDetected) {
    CharacterMesh mesh = readCharacterMeshFile(test::ictHeadPath());
    classifyByName(mesh, {});
    const FaceLandmarks l = findLandmarks(mesh);
    EXPECT_FALSE(mouthSealed(mesh, l));
    // Fuse the lips at the midline: a strip of skin from the upper lip to the lower.
    const std::size_t mid = l.seamUpper.size() / 2;
    CharacterPrimitive bridge;
    bridge.name = "bridge";
    bridge.role = PartRole::Skin;
    auto nearestOn = [&](const glm::dvec3& q) {
        glm::vec3 best{};
        double bestD = 1e300;
        for (const auto& p : mesh.primitives)
            if (p.role == PartRole::Skin)
                for (const auto& v : p.positions)
                    if (glm::length(glm::dvec3(v) - q) < bestD)
                        bestD = glm::length(glm::dvec3(v) - q), best = v;
        return best;
    };
    for (int k = -2; k <= 2; ++k) {
        const std::size_t s = std::size_t(int(mid) + k);
        const glm::vec3 up = nearestOn(l.seamUpper[s] + 0.3 * (l.upperLip - l.seamUpper[s]));
        const glm::vec3 down = nearestOn(l.seamLower[s] + 0.3 * (l.lowerLip - l.seamLower[s]));
        const std::uint32_t b = std::uint32_t(bridge.positions.size());
        bridge.positions.insert(bridge.positions.end(),
                                {up, down, 0.5f * (up + down) + glm::vec3(0.01f, 0, 0)});
        bridge.triangles.insert(bridge.triangles.end(), {b, b + 1, b + 2});
    }
    mesh.primitives.push_back(bridge);
    EXPECT_TRUE(mouthSealed(mesh, l));
}

}  // namespace
}  // namespace articula::character
