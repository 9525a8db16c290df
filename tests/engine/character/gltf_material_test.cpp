#include "articula/character/gltf_material.hpp"

#include <gtest/gtest.h>

#include "character/gltf_test_files.hpp"
#include "test_files.hpp"

namespace articula::character {
namespace {

TEST(GltfMaterial, ValidAvatarSkinHasItsWebpBaseColourUndecoded) {
    const GltfDocument doc = readGltfDocument(test::validAvatar());
    const tinygltf::Primitive& skin = doc.model.meshes[0].primitives[0];
    ASSERT_EQ(doc.model.meshes[0].name, "H_DDS_HighRes");
    const GltfBaseColor colour = baseColorOf(doc, skin.material);
    ASSERT_GE(colour.image, 0);
    EXPECT_EQ(colour.mimeType, "image/webp");
    const std::vector<unsigned char> bytes = imageBytes(doc, colour.image);
    ASSERT_GT(bytes.size(), 12u);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "RIFF");
    EXPECT_EQ(std::string(bytes.begin() + 8, bytes.begin() + 12), "WEBP");
}

class GltfMaterialFiles : public test::ScratchDirTest {};

TEST_F(GltfMaterialFiles, TextureTransformAndDataUriImage) {
    test::QuadGltf q = test::quadGltf();
    const std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', 13, 10, 26, 10};
    q.json["extensionsUsed"] = {"KHR_texture_transform"};
    q.json["images"] = {{{"uri", "data:image/png;base64," + test::base64(png)}}};
    q.json["textures"] = {{{"source", 0}}};
    q.json["materials"] = {{{"pbrMetallicRoughness",
                             {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}},
                              {"baseColorTexture",
                               {{"index", 0},
                                {"extensions",
                                 {{"KHR_texture_transform",
                                   {{"offset", {0.5, 0.25}},
                                    {"scale", {2.0, 3.0}},
                                    {"rotation", 0.5},
                                    {"texCoord", 1}}}}}}}}}}};
    q.json["meshes"][0]["primitives"][0]["material"] = 0;
    const std::filesystem::path file = std::filesystem::path(dir_) / "textured.gltf";
    test::writeGltfText(file, q);
    const GltfDocument doc = readGltfDocument(file);
    const GltfBaseColor c = baseColorOf(doc, 0);
    EXPECT_EQ(c.factor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
    EXPECT_EQ(c.image, 0);
    EXPECT_EQ(c.mimeType, "image/png");
    EXPECT_EQ(c.offset, glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(c.scale, glm::vec2(2.0f, 3.0f));
    EXPECT_FLOAT_EQ(c.rotation, 0.5f);
    EXPECT_EQ(c.texCoord, 1);
    EXPECT_EQ(imageBytes(doc, 0), png);
    EXPECT_THROW(baseColorOf(doc, 3), CharacterFileError);
}

}  // namespace
}  // namespace articula::character
