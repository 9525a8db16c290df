#include "articula/character/gltf_document.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/common.hpp>
#include <limits>

#include "character/gltf_test_files.hpp"
#include "test_files.hpp"

namespace articula::character {
namespace {

using test::QuadGltf;
using test::quadGltf;

int meshNamed(const GltfDocument& doc, const std::string& name) {
    for (std::size_t i = 0; i < doc.model.meshes.size(); ++i)
        if (doc.model.meshes[i].name == name) return int(i);
    return -1;
}

TEST(GltfDocument, ValidAvatarIsDecodedFromMeshoptAndKeepsQuantization) {
    const GltfDocument doc = readGltfDocument(test::validAvatar());
    EXPECT_TRUE(doc.binary);
    ASSERT_EQ(doc.decoded, std::vector<std::string>{"EXT_meshopt_compression"});
    const auto& required = doc.json["extensionsRequired"];
    EXPECT_EQ(std::count(required.begin(), required.end(), "EXT_meshopt_compression"), 0);
    EXPECT_EQ(std::count(required.begin(), required.end(), "KHR_mesh_quantization"), 1);
    EXPECT_EQ(std::count(required.begin(), required.end(), "EXT_texture_webp"), 1);
    for (const auto& view : doc.json["bufferViews"]) EXPECT_FALSE(view.contains("extensions"));

    const int skin = meshNamed(doc, "H_DDS_HighRes");
    ASSERT_GE(skin, 0);
    const tinygltf::Primitive& prim = doc.model.meshes[std::size_t(skin)].primitives[0];
    const int position = prim.attributes.at("POSITION");
    const std::vector<glm::vec3> p = readVec3Accessor(doc, position);
    ASSERT_EQ(p.size(), 22102u);
    // Decoded values lie inside the accessor's declared bounds (wrong decoding would not).
    const tinygltf::Accessor& a = doc.model.accessors[std::size_t(position)];
    ASSERT_EQ(a.minValues.size(), 3u);
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const glm::vec3& v : p) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    // min and max are in the accessor's own units: normalized shorts here (quantization).
    ASSERT_TRUE(a.normalized);
    ASSERT_EQ(a.componentType, TINYGLTF_COMPONENT_TYPE_SHORT);
    const float scale = 1.0f / 32767.0f;
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(lo[k], float(a.minValues[std::size_t(k)]) * scale, 1e-6f);
        EXPECT_NEAR(hi[k], float(a.maxValues[std::size_t(k)]) * scale, 1e-6f);
        EXPECT_LT(lo[k], hi[k]);
    }
    const std::vector<std::uint32_t> tris = readIndices(doc, prim);
    EXPECT_EQ(tris.size() % 3, 0u);
    EXPECT_GT(tris.size(), 3u * 20000);
    // The artist's targets are read too (65 on the skin).
    EXPECT_EQ(prim.targets.size(), 65u);
    EXPECT_EQ(readVec3Accessor(doc, prim.targets[0].at("POSITION")).size(), 22102u);
}

class GltfDocumentHostile : public test::ScratchDirTest {
  protected:
    // Reading `q` as .gltf must fail with a message naming the file and `place`.
    void expectError(const QuadGltf& q, const std::string& place, const std::string& what = "") {
        const std::filesystem::path file = std::filesystem::path(dir_) / "bad.gltf";
        test::writeGltfText(file, q);
        try {
            readGltfDocument(file);
            ADD_FAILURE() << "no error, expected one at " << place;
        } catch (const CharacterFileError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find(file.string() + ": " + place), std::string::npos) << message;
            EXPECT_NE(message.find(what), std::string::npos) << message;
        }
    }
};

TEST_F(GltfDocumentHostile, TheQuadItselfReads) {
    const std::filesystem::path file = std::filesystem::path(dir_) / "quad.gltf";
    test::writeGltfText(file, quadGltf());
    const GltfDocument doc = readGltfDocument(file);
    EXPECT_FALSE(doc.binary);
    EXPECT_EQ(readIndices(doc, doc.model.meshes[0].primitives[0]).size(), 6u);
    EXPECT_EQ(readVec3Accessor(doc, 0)[2], glm::vec3(1, 1, 0));
    const std::filesystem::path glb = std::filesystem::path(dir_) / "quad.glb";
    test::writeBytes(glb, test::glbBytes(quadGltf()));
    EXPECT_TRUE(readGltfDocument(glb).binary);
}

TEST_F(GltfDocumentHostile, TruncatedGlbNamesTheByte) {
    const std::filesystem::path file = std::filesystem::path(dir_) / "cut.glb";
    std::vector<unsigned char> bytes = test::glbBytes(quadGltf());
    bytes.resize(bytes.size() - 10);
    test::writeBytes(file, bytes);
    try {
        readGltfDocument(file);
        ADD_FAILURE() << "no error";
    } catch (const CharacterFileError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string() + ": byte 8: truncated GLB"),
                  std::string::npos)
            << e.what();
    }
}

TEST_F(GltfDocumentHostile, WrongAccessorCount) {
    QuadGltf q = quadGltf();
    q.json["accessors"][1]["count"] = 3;
    expectError(q, "/meshes/0/primitives/0/attributes/NORMAL", "POSITION has 4");
}

TEST_F(GltfDocumentHostile, AccessorPastItsBufferView) {
    QuadGltf q = quadGltf();
    q.json["accessors"][0]["byteOffset"] = 12;
    expectError(q, "/accessors/0", "do not fit in bufferView 0");
}

TEST_F(GltfDocumentHostile, IndexOutOfRange) {
    QuadGltf q = quadGltf();
    const std::uint16_t bad = 7;
    std::memcpy(q.bin.data() + 96 + 4, &bad, 2);
    expectError(q, "/accessors/2", "index 7");
}

TEST_F(GltfDocumentHostile, NanPosition) {
    QuadGltf q = quadGltf();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(q.bin.data() + 16, &nan, 4);
    expectError(q, "/accessors/0", "element 1 is not a finite number");
}

TEST_F(GltfDocumentHostile, NoTriangles) {
    QuadGltf q = quadGltf();
    q.json["meshes"][0]["primitives"][0]["mode"] = 0;
    expectError(q, "/meshes", "no triangles");
}

TEST_F(GltfDocumentHostile, HundredMillionVerticesRefusedBeforeAllocating) {
    QuadGltf q = quadGltf();
    q.json["accessors"][0]["count"] = 100000000;
    expectError(q, "/accessors/0/count", "exceeds the limit");
}

TEST_F(GltfDocumentHostile, UnknownRequiredExtension) {
    QuadGltf q = quadGltf();
    q.json["extensionsUsed"] = {"KHR_texture_transform", "ACME_teleport"};
    q.json["extensionsRequired"] = {"KHR_texture_transform", "ACME_teleport"};
    expectError(q, "/extensionsRequired/1", "ACME_teleport");
}

TEST_F(GltfDocumentHostile, HugeBufferRefusedBeforeAllocating) {
    QuadGltf q = quadGltf();
    q.json["buffers"][0]["byteLength"] = 1ull << 40;
    expectError(q, "/buffers/0/byteLength", "exceed the limit");
}

TEST_F(GltfDocumentHostile, NotJson) {
    const std::filesystem::path file = std::filesystem::path(dir_) / "bad.gltf";
    std::ofstream(file) << "{\"asset\": {\"version\": \"2.0\"},,}";
    try {
        readGltfDocument(file);
        ADD_FAILURE() << "no error";
    } catch (const CharacterFileError& e) {
        EXPECT_NE(std::string(e.what()).find(file.string() + ": byte "), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace articula::character

namespace articula::character {
namespace {

// tests/data/gltf/quantized_sparse.gltf: positions as normalized shorts (stride 8, padded),
// node scale 0.01, one morph target as a sparse accessor moving vertices 1 and 2 by 0.1 in z.
TEST(GltfDocument, QuantizedPositionsAndSparseTargetsAreRead) {
    const GltfDocument doc =
        readGltfDocument(std::filesystem::path(ARTICULA_TEST_DATA) / "gltf/quantized_sparse.gltf");
    const std::vector<glm::vec3> p = readVec3Accessor(doc, 0);
    ASSERT_EQ(p.size(), 4u);
    EXPECT_EQ(p[2], glm::vec3(1.0f, 1.0f, 0.0f));  // 32767 / 32767
    const std::vector<glm::vec3> t = readVec3Accessor(doc, 2);
    EXPECT_EQ(t, (std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0.1f}, {0, 0, 0.1f}, {0, 0, 0}}));
    EXPECT_EQ(doc.json["extensionsRequired"], nlohmann::json::array({"KHR_mesh_quantization"}));
}

}  // namespace
}  // namespace articula::character
