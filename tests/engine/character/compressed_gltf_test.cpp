// Compressed glTF made in the test with the encoders of the same Debian libraries (draco,
// meshoptimizer), read back by readGltfDocument: the decoded quad must be the quad.
#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include "articula/character/gltf_document.hpp"
#include "character/gltf_test_files.hpp"
#include "test_files.hpp"

namespace articula::character {
namespace {

const glm::vec3 kQuad[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

// The quad with its geometry in a KHR_draco_mesh_compression stream (positions only).
test::QuadGltf dracoQuad() {
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(2);
    const int att = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int faces[2][3] = {{0, 1, 2}, {0, 2, 3}};
    for (int f = 0; f < 2; ++f)
        builder.SetAttributeValuesForFace(att, draco::FaceIndex(f), &kQuad[faces[f][0]],
                                          &kQuad[faces[f][1]], &kQuad[faces[f][2]]);
    std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    encoder.SetSpeedOptions(5, 5);
    draco::EncoderBuffer encoded;
    EXPECT_TRUE(encoder.EncodeMeshToBuffer(*mesh, &encoded).ok());
    const std::uint32_t uniqueId = mesh->attribute(att)->unique_id();

    test::QuadGltf q;
    q.bin.assign(encoded.data(), encoded.data() + encoded.size());
    q.json = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_draco_mesh_compression"}},
        {"extensionsRequired", {"KHR_draco_mesh_compression"}},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}}},
              {"indices", 1},
              {"extensions",
               {{"KHR_draco_mesh_compression",
                 {{"bufferView", 0}, {"attributes", {{"POSITION", uniqueId}}}}}}}}}}}}},
        {"accessors",
         {{{"componentType", 5126},
           {"count", mesh->num_points()},
           {"type", "VEC3"},
           {"min", {0, 0, 0}},
           {"max", {1, 1, 0}}},
          {{"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
        {"bufferViews", {{{"buffer", 0}, {"byteLength", q.bin.size()}}}},
        {"buffers", {{{"byteLength", q.bin.size()}}}},
    };
    return q;
}

// The quad with its positions and indices in EXT_meshopt_compression streams.
test::QuadGltf meshoptQuad() {
    test::QuadGltf q = test::quadGltf();
    std::vector<unsigned char> vertices(meshopt_encodeVertexBufferBound(4, 12));
    vertices.resize(meshopt_encodeVertexBuffer(vertices.data(), vertices.size(), kQuad, 4, 12));
    const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
    std::vector<unsigned char> index(meshopt_encodeIndexBufferBound(6, 4));
    index.resize(meshopt_encodeIndexBuffer(index.data(), index.size(), indices, 6));
    // Buffer 0: the streams; buffer 1: the fallback the views' plain layout refers to.
    q.bin = vertices;
    while (q.bin.size() % 4) q.bin.push_back(0);
    const std::size_t indexAt = q.bin.size();
    q.bin.insert(q.bin.end(), index.begin(), index.end());
    q.json["extensionsUsed"] = {"EXT_meshopt_compression"};
    q.json["extensionsRequired"] = {"EXT_meshopt_compression"};
    q.json["buffers"] = {
        {{"byteLength", q.bin.size()}},
        {{"byteLength", 108}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}};
    auto& views = q.json["bufferViews"];
    views[0]["buffer"] = 1;
    views[0]["extensions"]["EXT_meshopt_compression"] = {{"buffer", 0},
                                                         {"byteLength", vertices.size()},
                                                         {"byteStride", 12},
                                                         {"count", 4},
                                                         {"mode", "ATTRIBUTES"}};
    views[0]["byteStride"] = 12;
    views[1]["buffer"] = 1;  // normals: left plain-less zeros are fine for this test
    views[1]["extensions"]["EXT_meshopt_compression"] = {{"buffer", 0},
                                                         {"byteLength", vertices.size()},
                                                         {"byteStride", 12},
                                                         {"count", 4},
                                                         {"mode", "ATTRIBUTES"}};
    views[1]["byteStride"] = 12;
    views[2]["buffer"] = 1;
    views[2]["extensions"]["EXT_meshopt_compression"] = {
        {"buffer", 0}, {"byteOffset", indexAt}, {"byteLength", index.size()}, {"byteStride", 2},
        {"count", 6},  {"mode", "TRIANGLES"}};
    return q;
}

class CompressedGltf : public test::ScratchDirTest {
  protected:
    GltfDocument write(const test::QuadGltf& q, const std::string& name) {
        const std::filesystem::path file = std::filesystem::path(dir_) / name;
        test::writeBytes(file, test::glbBytes(q));
        // ARTICULA_WRITE_FUZZ_SEEDS=DIR keeps the file as a seed for fuzz/corpus/fuzz_mesh.
        if (const char* seeds = std::getenv("ARTICULA_WRITE_FUZZ_SEEDS"))
            std::filesystem::copy_file(file, std::filesystem::path(seeds) / name,
                                       std::filesystem::copy_options::overwrite_existing);
        return readGltfDocument(file);
    }
};

// The triangles as sets of corner positions, independent of vertex order.
std::multiset<std::vector<float>> corners(const GltfDocument& doc) {
    const std::vector<glm::vec3> p = readVec3Accessor(doc, 0);
    const std::vector<std::uint32_t> t = readIndices(doc, doc.model.meshes[0].primitives[0]);
    std::multiset<std::vector<float>> out;
    for (std::size_t i = 0; i < t.size(); i += 3) {
        std::vector<std::vector<float>> tri;
        for (int k = 0; k < 3; ++k) tri.push_back({p[t[i + k]].x, p[t[i + k]].y, p[t[i + k]].z});
        std::sort(tri.begin(), tri.end());
        out.insert({tri[0][0], tri[0][1], tri[0][2], tri[1][0], tri[1][1], tri[1][2], tri[2][0],
                    tri[2][1], tri[2][2]});
    }
    return out;
}

TEST_F(CompressedGltf, DracoQuadDecodesToTheQuad) {
    const GltfDocument doc = write(dracoQuad(), "draco_quad.glb");
    EXPECT_EQ(doc.decoded, std::vector<std::string>{"KHR_draco_mesh_compression"});
    EXPECT_FALSE(doc.json.contains("extensionsRequired"));
    EXPECT_FALSE(doc.json["meshes"][0]["primitives"][0].contains("extensions"));
    const GltfDocument plain = write(test::quadGltf(), "plain_quad.glb");
    EXPECT_EQ(corners(doc), corners(plain));
}

TEST_F(CompressedGltf, MeshoptQuadDecodesToTheQuad) {
    const GltfDocument doc = write(meshoptQuad(), "meshopt_quad.glb");
    EXPECT_EQ(doc.decoded, std::vector<std::string>{"EXT_meshopt_compression"});
    EXPECT_EQ(readVec3Accessor(doc, 0), std::vector<glm::vec3>(kQuad, kQuad + 4));
    EXPECT_EQ(readIndices(doc, doc.model.meshes[0].primitives[0]),
              (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST_F(CompressedGltf, CorruptStreamsAreLocatedErrors) {
    test::QuadGltf q = meshoptQuad();
    q.bin[1] ^= 0xFF;  // inside the vertex stream's header
    q.bin[0] = 0x00;   // not the vertex codec's version byte
    try {
        write(q, "bad_meshopt.glb");
        ADD_FAILURE() << "no error";
    } catch (const CharacterFileError& e) {
        EXPECT_NE(std::string(e.what()).find("/bufferViews/0/extensions/EXT_meshopt_compression"),
                  std::string::npos)
            << e.what();
    }
    test::QuadGltf d = dracoQuad();
    std::fill(d.bin.begin(), d.bin.end(), 0x5A);
    try {
        write(d, "bad_draco.glb");
        ADD_FAILURE() << "no error";
    } catch (const CharacterFileError& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "/meshes/0/primitives/0/extensions/KHR_draco_mesh_compression"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace articula::character
