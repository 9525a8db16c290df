#include "articula/character/character_export.hpp"

#include <gtest/gtest.h>

#include "character/gltf_test_files.hpp"
#include "test_files.hpp"

namespace articula::character {
namespace {

int meshNamed(const GltfDocument& doc, const std::string& name) {
    for (std::size_t i = 0; i < doc.model.meshes.size(); ++i)
        if (doc.model.meshes[i].name == name) return int(i);
    return -1;
}

std::vector<std::string> namesOf(const nlohmann::json& mesh) {
    std::vector<std::string> out;
    for (const auto& n : mesh["extras"]["targetNames"]) out.push_back(n.get<std::string>());
    return out;
}

// Synthetic targets: viseme_aa moves every 7th skin vertex down by 1 cm and the lower teeth
// by 5 mm; viseme_sil moves nothing.
MorphTargets syntheticTargets(const GltfDocument& doc) {
    MorphTargets t;
    t.names = {"viseme_sil", "viseme_aa"};
    for (const char* name : {"H_DDS_HighRes", "h_TeethDown"}) {
        const int mesh = meshNamed(doc, name);
        PrimitiveTargets p;
        p.mesh = mesh;
        p.primitive = 0;
        const std::size_t n =
            doc.model
                .accessors[std::size_t(
                    doc.model.meshes[std::size_t(mesh)].primitives[0].attributes.at("POSITION"))]
                .count;
        p.deltas.assign(2, std::vector<glm::vec3>(n, glm::vec3(0.0f)));
        for (std::size_t i = 0; i < n; i += 7)
            p.deltas[1][i] = glm::vec3(0.0f, name[0] == 'H' ? -0.01f : -0.005f, 0.0f);
        t.primitives.push_back(std::move(p));
    }
    return t;
}

class CharacterExport : public test::ScratchDirTest {
  protected:
    std::filesystem::path out(const std::string& name) const {
        return std::filesystem::path(dir_) / name;
    }
};

TEST_F(CharacterExport, ValidAvatarKeepsEverythingAndGainsTheTargets) {
    const GltfDocument in = readGltfDocument(test::validAvatar());
    const MorphTargets targets = syntheticTargets(in);
    WeightAnimation anim;
    anim.times = {0.0f, 0.5f, 1.0f};
    anim.weights = {0, 0, 0, 1, 0, 0};
    const CharacterExportSummary summary =
        writeCharacterGltf(in, targets, anim, CharacterExportOptions{}, out("avatar.glb"));
    EXPECT_EQ(summary.writtenPlain, std::vector<std::string>{"EXT_meshopt_compression"});
    EXPECT_EQ(summary.primitives.size(), 2u);
    EXPECT_EQ(summary.keys, 3u);

    const GltfDocument back = readGltfDocument(out("avatar.glb"));
    EXPECT_TRUE(back.decoded.empty());  // written plain
    EXPECT_EQ(back.json["extensionsRequired"], in.json["extensionsRequired"]);
    // Everything else kept.
    EXPECT_EQ(back.model.nodes.size(), in.model.nodes.size());
    EXPECT_EQ(back.model.skins.size(), in.model.skins.size());
    EXPECT_EQ(back.json["skins"], in.json["skins"]);
    EXPECT_EQ(back.json["nodes"], in.json["nodes"]);
    EXPECT_EQ(back.json["materials"], in.json["materials"]);
    EXPECT_EQ(back.json["textures"], in.json["textures"]);
    EXPECT_EQ(back.model.images.size(), in.model.images.size());
    for (std::size_t i = 0; i < in.model.images.size(); ++i) {
        const auto bytesOf = [](const GltfDocument& d, std::size_t image) {
            const tinygltf::BufferView& v =
                d.model.bufferViews[std::size_t(d.model.images[image].bufferView)];
            const auto& b = d.model.buffers[std::size_t(v.buffer)].data;
            return std::vector<unsigned char>(
                b.begin() + std::ptrdiff_t(v.byteOffset),
                b.begin() + std::ptrdiff_t(v.byteOffset + v.byteLength));
        };
        EXPECT_EQ(bytesOf(back, i), bytesOf(in, i)) << "image " << i;
    }
    EXPECT_EQ(back.model.animations.size(), in.model.animations.size() + 1);
    for (std::size_t m = 0; m < in.model.meshes.size(); ++m) {
        const tinygltf::Primitive& a = in.model.meshes[m].primitives[0];
        const tinygltf::Primitive& b = back.model.meshes[m].primitives[0];
        // The base mesh (every attribute) is unchanged: no weights set, same positions.
        for (const auto& [attr, acc] : a.attributes) {
            EXPECT_EQ(back.model.accessors[std::size_t(b.attributes.at(attr))].componentType,
                      in.model.accessors[std::size_t(acc)].componentType);
            if (attr == "POSITION" || attr == "NORMAL") {
                EXPECT_EQ(readVec3Accessor(back, b.attributes.at(attr)), readVec3Accessor(in, acc))
                    << m << attr;
            }
        }
        EXPECT_EQ(readIndices(back, b), readIndices(in, a));
        // The artist's targets are still there, unchanged.
        ASSERT_GE(b.targets.size(), a.targets.size());
        for (std::size_t t = 0; t < a.targets.size(); ++t)
            EXPECT_EQ(readVec3Accessor(back, b.targets[t].at("POSITION")),
                      readVec3Accessor(in, a.targets[t].at("POSITION")));
    }
    for (const PrimitiveTargets& p : targets.primitives) {
        const auto& mesh = back.json["meshes"][std::size_t(p.mesh)];
        const std::vector<std::string> names = namesOf(mesh);
        const std::size_t before =
            in.model.meshes[std::size_t(p.mesh)].primitives[0].targets.size();
        ASSERT_EQ(names.size(), before + 2);
        EXPECT_EQ(names[before], "viseme_sil");
        EXPECT_EQ(names[before + 1], "viseme_aa");
        for (const auto& w : mesh["weights"]) EXPECT_EQ(w.get<double>(), 0.0);
        const tinygltf::Primitive& prim = back.model.meshes[std::size_t(p.mesh)].primitives[0];
        ASSERT_EQ(prim.targets.size(), before + 2);
        EXPECT_EQ(readVec3Accessor(back, prim.targets[before].at("POSITION")), p.deltas[0]);
        EXPECT_EQ(readVec3Accessor(back, prim.targets[before + 1].at("POSITION")), p.deltas[1]);
        // min / max as the validator checks them.
        const tinygltf::Accessor& a =
            back.model.accessors[std::size_t(prim.targets[before + 1].at("POSITION"))];
        EXPECT_FLOAT_EQ(float(a.minValues[1]),
                        p.mesh == meshNamed(in, "H_DDS_HighRes") ? -0.01f : -0.005f);
        EXPECT_FLOAT_EQ(float(a.maxValues[1]), 0.0f);
    }
    // The animation drives the skin's node through its mesh's full weight list.
    const tinygltf::Animation& speech = back.model.animations.back();
    EXPECT_EQ(speech.name, "speech");
    ASSERT_EQ(speech.channels.size(), 2u);
    EXPECT_EQ(speech.channels[0].target_path, "weights");
    const int skin = meshNamed(in, "H_DDS_HighRes");
    EXPECT_EQ(back.model.nodes[std::size_t(speech.channels[0].target_node)].mesh, skin);
    const tinygltf::Accessor& output = back.model.accessors[std::size_t(speech.samplers[0].output)];
    EXPECT_EQ(output.count, 3 * (65u + 2u));
    // The plain file is larger than the compressed one, and says so.
    EXPECT_GT(summary.bytes, std::filesystem::file_size(test::validAvatar()));
}

TEST_F(CharacterExport, ATargetNameAlreadyThereIsRefusedUnlessReplace) {
    const GltfDocument in = readGltfDocument(test::validAvatar());
    MorphTargets targets = syntheticTargets(in);
    writeCharacterGltf(in, targets, std::nullopt, {}, out("once.glb"));
    const GltfDocument once = readGltfDocument(out("once.glb"));
    try {
        writeCharacterGltf(once, targets, std::nullopt, {}, out("twice.glb"));
        ADD_FAILURE() << "no error";
    } catch (const CharacterError& e) {
        EXPECT_NE(std::string(e.what()).find("already has a morph target \"viseme_sil\""),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("--replace"), std::string::npos);
    }
    EXPECT_FALSE(std::filesystem::exists(out("twice.glb")));
    // An artist's name is protected the same way.
    targets.names[0] = "h_expressions.AE_AA_h";
    EXPECT_THROW(writeCharacterGltf(in, targets, std::nullopt, {}, out("artist.glb")),
                 CharacterError);

    targets = syntheticTargets(in);
    for (auto& p : targets.primitives) p.deltas[1][0] = glm::vec3(0.0f, 0.02f, 0.0f);
    CharacterExportOptions replace;
    replace.replace = true;
    const CharacterExportSummary s =
        writeCharacterGltf(once, targets, std::nullopt, replace, out("twice.glb"));
    EXPECT_EQ(s.replaced, 4u);  // two names on two meshes
    const GltfDocument twice = readGltfDocument(out("twice.glb"));
    const int skin = meshNamed(in, "H_DDS_HighRes");
    const auto& prim = twice.model.meshes[std::size_t(skin)].primitives[0];
    EXPECT_EQ(prim.targets.size(), 67u);
    EXPECT_EQ(readVec3Accessor(twice, prim.targets[66].at("POSITION"))[0],
              glm::vec3(0.0f, 0.02f, 0.0f));
}

TEST_F(CharacterExport, OutputKeepsTheFormatFamilyAndGltfTextWorks) {
    const GltfDocument in = readGltfDocument(test::validAvatar());
    const MorphTargets targets = syntheticTargets(in);
    EXPECT_THROW(writeCharacterGltf(in, targets, std::nullopt, {}, out("avatar.vrm")),
                 CharacterError);
    EXPECT_THROW(writeCharacterGltf(in, targets, std::nullopt, {}, out("avatar.obj")),
                 CharacterError);
    writeCharacterGltf(in, targets, std::nullopt, {}, out("avatar.gltf"));
    const GltfDocument text = readGltfDocument(out("avatar.gltf"));
    EXPECT_FALSE(text.binary);
    // No animation asked, none in the input: no (empty, hence invalid) animations array.
    EXPECT_FALSE(text.json.contains("animations"));
    const int skin = meshNamed(in, "H_DDS_HighRes");
    EXPECT_EQ(
        readVec3Accessor(
            text, text.model.meshes[std::size_t(skin)].primitives[0].targets[66].at("POSITION")),
        targets.primitives[0].deltas[1]);
}

TEST_F(CharacterExport, BadTargetsAreRefused) {
    const GltfDocument in = readGltfDocument(test::validAvatar());
    MorphTargets targets = syntheticTargets(in);
    targets.primitives[0].deltas[1].pop_back();
    EXPECT_THROW(writeCharacterGltf(in, targets, std::nullopt, {}, out("a.glb")), CharacterError);
    targets = syntheticTargets(in);
    targets.primitives[0].deltas[1][3].x = std::nanf("");
    EXPECT_THROW(writeCharacterGltf(in, targets, std::nullopt, {}, out("a.glb")), CharacterError);
    targets = syntheticTargets(in);
    targets.names[1] = "viseme_sil";
    EXPECT_THROW(writeCharacterGltf(in, targets, std::nullopt, {}, out("a.glb")), CharacterError);
    targets = syntheticTargets(in);
    WeightAnimation anim;
    anim.times = {0.0f, 1.0f};
    anim.weights = {0, 1};  // 2 keys x 2 targets needed
    EXPECT_THROW(writeCharacterGltf(in, targets, anim, {}, out("a.glb")), CharacterError);
    EXPECT_FALSE(std::filesystem::exists(out("a.glb")));
}

// A VRM (GLB with the VRM extension) made from the quad.
GltfDocument quadVrm(const std::filesystem::path& path, bool version1) {
    test::QuadGltf q = test::quadGltf();
    if (version1) {
        q.json["extensionsUsed"] = {"VRMC_vrm"};
        q.json["extensions"]["VRMC_vrm"] = {
            {"specVersion", "1.0"},
            {"expressions",
             {{"preset",
               {{"aa", {{"isBinary", false}, {"morphTargetBinds", nlohmann::json::array()}}},
                {"happy", {{"isBinary", false}}}}}}}};
    } else {
        q.json["extensionsUsed"] = {"VRM"};
        q.json["extensions"]["VRM"] = {
            {"blendShapeMaster",
             {{"blendShapeGroups",
               {{{"name", "A"}, {"presetName", "a"}, {"binds", nlohmann::json::array()}}}}}}};
    }
    test::writeBytes(path, test::glbBytes(q));
    return readGltfDocument(path);
}

MorphTargets quadTargets() {
    MorphTargets t;
    t.names = {"viseme_aa", "viseme_I", "viseme_U", "viseme_E", "viseme_O"};
    PrimitiveTargets p;
    p.mesh = 0;
    p.primitive = 0;
    p.deltas.assign(5, std::vector<glm::vec3>(4, glm::vec3(0.0f, -0.1f, 0.0f)));
    t.primitives.push_back(p);
    return t;
}

TEST_F(CharacterExport, Vrm1ExpressionsAreBoundToTheNewTargets) {
    const GltfDocument in = quadVrm(out("quad.vrm"), true);
    const CharacterExportSummary s =
        writeCharacterGltf(in, quadTargets(), std::nullopt, {}, out("talking.vrm"));
    EXPECT_EQ(s.vrmExpressions.size(), 5u);
    const GltfDocument back = readGltfDocument(out("talking.vrm"));
    const auto& preset = back.json["extensions"]["VRMC_vrm"]["expressions"]["preset"];
    const std::vector<std::pair<const char*, int>> expected = {
        {"aa", 0}, {"ih", 1}, {"ou", 2}, {"ee", 3}, {"oh", 4}};
    for (const auto& [name, index] : expected) {
        ASSERT_TRUE(preset.contains(name)) << name;
        EXPECT_EQ(preset[name]["morphTargetBinds"],
                  nlohmann::json::array({{{"node", 0}, {"index", index}, {"weight", 1.0}}}))
            << name;
    }
    EXPECT_EQ(preset["happy"], in.json["extensions"]["VRMC_vrm"]["expressions"]["preset"]["happy"]);
    EXPECT_EQ(preset["aa"]["isBinary"], false);  // the expression's other fields kept
}

TEST_F(CharacterExport, Vrm0BlendShapeGroupsAreBoundToTheNewTargets) {
    const GltfDocument in = quadVrm(out("quad.vrm"), false);
    writeCharacterGltf(in, quadTargets(), std::nullopt, {}, out("talking.vrm"));
    const GltfDocument back = readGltfDocument(out("talking.vrm"));
    const auto& groups = back.json["extensions"]["VRM"]["blendShapeMaster"]["blendShapeGroups"];
    ASSERT_EQ(groups.size(), 5u);  // a kept, i u e o added
    EXPECT_EQ(groups[0]["name"], "A");
    EXPECT_EQ(groups[0]["binds"],
              nlohmann::json::array({{{"mesh", 0}, {"index", 0}, {"weight", 100}}}));
    for (std::size_t g = 1; g < 5; ++g) EXPECT_EQ(groups[g]["binds"][0]["index"], int(g));
}

TEST_F(CharacterExport, AMeshFromAssimpBecomesANewGltf) {
    CharacterMesh mesh;
    mesh.path = "head.obj";
    CharacterPrimitive p;
    p.mesh = 0;
    p.primitive = 0;
    p.name = "Face";
    p.material = "Skin";
    p.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    p.triangles = {0, 1, 2, 0, 2, 3};
    p.uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};  // OBJ's v up
    mesh.primitives.push_back(p);
    const GltfDocument doc = gltfDocumentFromMesh(mesh);
    writeCharacterGltf(doc, quadTargets(), std::nullopt, {}, out("head.glb"));
    const GltfDocument back = readGltfDocument(out("head.glb"));
    EXPECT_EQ(back.model.meshes[0].name, "Face");
    EXPECT_EQ(readVec3Accessor(back, back.model.meshes[0].primitives[0].attributes.at("POSITION")),
              p.positions);
    EXPECT_EQ(namesOf(back.json["meshes"][0]).size(), 5u);
    // Normals made from the triangles (the quad faces +z); UVs with t down the image.
    const auto& attributes = back.model.meshes[0].primitives[0].attributes;
    EXPECT_EQ(readVec3Accessor(back, attributes.at("NORMAL")),
              std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
    EXPECT_EQ(readVec2Accessor(back, attributes.at("TEXCOORD_0")),
              (std::vector<glm::vec2>{{0, 1}, {1, 1}, {1, 0}, {0, 0}}));
}

}  // namespace
}  // namespace articula::character

namespace articula::character {
namespace {

// The quad with an artist's target "lift" and an animation of its weight (keys 0, 1 s:
// weights 0.25, 0.75): after the export the animation drives lift as before and the new
// targets stay 0 (its output widened from 1 to 3 values a key, as glTF requires).
TEST_F(CharacterExport, TheFilesOwnWeightAnimationsAreWidened) {
    test::QuadGltf q = test::quadGltf();
    const float lift[12] = {0, 0, 0.1f, 0, 0, 0.1f, 0, 0, 0.1f, 0, 0, 0.1f};
    const float times[2] = {0.0f, 1.0f};
    const float weights[2] = {0.25f, 0.75f};
    const std::size_t at = q.bin.size();  // 108
    q.bin.resize(at + 48 + 8 + 8);
    std::memcpy(q.bin.data() + at, lift, 48);
    std::memcpy(q.bin.data() + at + 48, times, 8);
    std::memcpy(q.bin.data() + at + 56, weights, 8);
    q.json["buffers"][0]["byteLength"] = q.bin.size();
    q.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at}, {"byteLength", 48}});
    q.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at + 48}, {"byteLength", 8}});
    q.json["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", at + 56}, {"byteLength", 8}});
    q.json["accessors"].push_back({{"bufferView", 3},
                                   {"componentType", 5126},
                                   {"count", 4},
                                   {"type", "VEC3"},
                                   {"min", {0, 0, 0.1}},
                                   {"max", {0, 0, 0.1}}});
    q.json["accessors"].push_back({{"bufferView", 4},
                                   {"componentType", 5126},
                                   {"count", 2},
                                   {"type", "SCALAR"},
                                   {"min", {0.0}},
                                   {"max", {1.0}}});
    q.json["accessors"].push_back(
        {{"bufferView", 5}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"}});
    q.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", 3}}};
    q.json["meshes"][0]["extras"] = {{"targetNames", {"lift"}}};
    q.json["animations"] = {
        {{"name", "blink"},
         {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}}},
         {"samplers", {{{"input", 4}, {"output", 5}}}}}};
    test::writeBytes(out("lift.glb"), test::glbBytes(q));
    const GltfDocument in = readGltfDocument(out("lift.glb"));
    MorphTargets targets;
    targets.names = {"viseme_aa", "viseme_PP"};
    targets.primitives.push_back({0,
                                  0,
                                  {std::vector<glm::vec3>(4, glm::vec3(0, -0.1f, 0)),
                                   std::vector<glm::vec3>(4, glm::vec3(0))}});
    writeCharacterGltf(in, targets, std::nullopt, {}, out("talking.glb"));
    const GltfDocument back = readGltfDocument(out("talking.glb"));
    ASSERT_EQ(back.model.animations.size(), 1u);
    const int output = back.model.animations[0].samplers[0].output;
    EXPECT_EQ(readScalarAccessor(back, output), (std::vector<float>{0.25f, 0, 0, 0.75f, 0, 0}));
    EXPECT_EQ(namesOf(back.json["meshes"][0]),
              (std::vector<std::string>{"lift", "viseme_aa", "viseme_PP"}));
    EXPECT_EQ(back.json["meshes"][0]["weights"], nlohmann::json::array({0.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace articula::character

namespace articula::character {
namespace {

TEST_F(CharacterExport, MeshoptRecompressionIsLosslessAndSmaller) {
    const GltfDocument in = readGltfDocument(test::validAvatar());
    const MorphTargets targets = syntheticTargets(in);
    writeCharacterGltf(in, targets, std::nullopt, {}, out("plain.glb"));
    CharacterExportOptions compress;
    compress.compress = GltfCompression::Meshopt;
    const CharacterExportSummary s =
        writeCharacterGltf(in, targets, std::nullopt, compress, out("small.glb"));
    EXPECT_EQ(s.recompressed, "EXT_meshopt_compression");
    EXPECT_TRUE(s.writtenPlain.empty());
    const auto plainBytes = std::filesystem::file_size(out("plain.glb"));
    EXPECT_LT(s.bytes * 4, plainBytes) << s.bytes << " vs " << plainBytes;
    const GltfDocument plain = readGltfDocument(out("plain.glb"));
    const GltfDocument small = readGltfDocument(out("small.glb"));
    EXPECT_EQ(small.decoded, std::vector<std::string>{"EXT_meshopt_compression"});
    const auto& required = small.json["extensionsRequired"];
    EXPECT_EQ(std::count(required.begin(), required.end(), "KHR_mesh_quantization"), 1);
    ASSERT_EQ(small.model.meshes.size(), plain.model.meshes.size());
    for (std::size_t m = 0; m < plain.model.meshes.size(); ++m) {
        const tinygltf::Primitive& a = plain.model.meshes[m].primitives[0];
        const tinygltf::Primitive& b = small.model.meshes[m].primitives[0];
        EXPECT_EQ(readIndices(small, b), readIndices(plain, a)) << m;
        for (const auto& [attr, acc] : a.attributes)
            if (attr == "POSITION" || attr == "NORMAL") {
                EXPECT_EQ(readVec3Accessor(small, b.attributes.at(attr)),
                          readVec3Accessor(plain, acc))
                    << m;
            }
        ASSERT_EQ(b.targets.size(), a.targets.size());
        for (std::size_t t = 0; t < a.targets.size(); ++t)
            EXPECT_EQ(readVec3Accessor(small, b.targets[t].at("POSITION")),
                      readVec3Accessor(plain, a.targets[t].at("POSITION")))
                << m << " " << t;
    }
    // The images are untouched.
    EXPECT_EQ(small.model.images.size(), plain.model.images.size());
}

}  // namespace
}  // namespace articula::character
