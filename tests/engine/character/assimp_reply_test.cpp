// The reply of the Assimp reader process (character/assimp_reply.hpp), decoded as the parent
// does: a mesh comes back as it went, and every malformed or out-of-limit reply is an error
// naming the file and the byte, never a crash or a large allocation.
#include "articula/character/assimp_reply.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

using namespace articula::character;

namespace {

CharacterMesh quad() {
    CharacterMesh mesh;
    CharacterPrimitive p;
    p.mesh = 0;
    p.primitive = 0;
    p.name = "Face";
    p.material = "Skin";
    p.materialIndex = 1;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    p.uv = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    p.triangles = {0, 1, 2, 0, 2, 3};
    mesh.primitives.push_back(p);
    p.mesh = 3;
    p.name = "Teeth";
    p.material.clear();
    p.materialIndex = -1;
    p.uv.clear();
    p.triangles = {1, 2, 3};
    mesh.primitives.push_back(p);
    return mesh;
}

std::string errorOf(const std::string& reply) {
    try {
        decodeAssimpReply(reply, "head.obj");
    } catch (const CharacterError& e) {
        return e.what();
    }
    return "(decoded)";
}

template <typename T>
void poke(std::string& bytes, std::size_t at, T value) {
    std::memcpy(bytes.data() + at, &value, sizeof(T));
}

// Byte offsets in the reply of quad(): header 24, mesh count 4, mesh index, material index,
// name length + "Face", material length + "Skin", then the vertex count.
constexpr std::size_t kMeshCount = 24, kFirstMesh = 28, kFirstVertexCount = 28 + 8 + 8 + 8;

}  // namespace

TEST(AssimpReply, AMeshComesBackAsItWent) {
    const CharacterMesh back = decodeAssimpReply(encodeAssimpMesh(quad()), "head.obj");
    EXPECT_EQ(back.path, "head.obj");
    ASSERT_EQ(back.primitives.size(), 2u);
    const CharacterMesh sent = quad();
    for (std::size_t k = 0; k < 2; ++k) {
        const CharacterPrimitive &a = sent.primitives[k], &b = back.primitives[k];
        EXPECT_EQ(b.mesh, a.mesh);
        EXPECT_EQ(b.primitive, 0);
        EXPECT_EQ(b.name, a.name);
        EXPECT_EQ(b.material, a.material);
        EXPECT_EQ(b.materialIndex, a.materialIndex);
        EXPECT_EQ(b.positions, a.positions);
        EXPECT_EQ(b.uv, a.uv);
        EXPECT_EQ(b.triangles, a.triangles);
        EXPECT_EQ(b.role, PartRole::Other);
    }
}

TEST(AssimpReply, AFailureIsTheChildsReasonAfterTheFileName) {
    EXPECT_EQ(errorOf(encodeAssimpFailure("cannot read the mesh: bad\nXML\x1b[31m")),
              "head.obj: cannot read the mesh: bad?XML?[31m");
    // A reason longer than the limit is cut, not refused.
    const std::string said = errorOf(encodeAssimpFailure(std::string(10000, 'x')));
    EXPECT_EQ(said.size(), std::string("head.obj: ").size() + kMaxAssimpReasonBytes);
}

TEST(AssimpReply, EveryCutOfAReplyIsALocatedError) {
    const std::string reply = encodeAssimpMesh(quad());
    for (std::size_t n = 0; n < reply.size(); ++n) {
        const std::string said = errorOf(reply.substr(0, n));
        EXPECT_EQ(said.rfind("head.obj: the Assimp reader's reply is malformed at byte ", 0), 0u)
            << n << ": " << said;
    }
    EXPECT_EQ(errorOf(reply + "x"),
              "head.obj: the Assimp reader's reply is malformed at byte 16: the header says " +
                  std::to_string(reply.size() - 24) + " bytes follow, " +
                  std::to_string(reply.size() - 23) + " do");
}

TEST(AssimpReply, TheHeaderIsChecked) {
    std::string reply = encodeAssimpMesh(quad());
    std::string bad = reply;
    bad[0] = 'X';
    EXPECT_EQ(errorOf(bad),
              "head.obj: the Assimp reader's reply is malformed at byte 0: it does "
              "not start with \"ARTASSIM\"");
    bad = reply;
    poke<std::uint32_t>(bad, 8, 2);
    EXPECT_EQ(errorOf(bad),
              "head.obj: the Assimp reader's reply is malformed at byte 8: version "
              "2, this articula reads 1 (a reader from another build of articula?)");
    bad = reply;
    poke<std::uint32_t>(bad, 12, 7);
    EXPECT_EQ(errorOf(bad),
              "head.obj: the Assimp reader's reply is malformed at byte 12: kind 7 "
              "(0 mesh, 1 failure)");
    bad = encodeAssimpFailure("x");
    bad.resize(24 + 5000, 'x');
    poke<std::uint64_t>(bad, 16, 5000);
    EXPECT_EQ(errorOf(bad),
              "head.obj: the Assimp reader's reply is malformed at byte 16: a "
              "reason of 5000 bytes (at most 4096)");
}

TEST(AssimpReply, CountsAreCheckedBeforeAnythingIsAllocated) {
    const std::string reply = encodeAssimpMesh(quad());
    std::string bad = reply;
    poke<std::uint32_t>(bad, kMeshCount, 0xffffffffu);
    EXPECT_EQ(errorOf(bad),
              "head.obj: the Assimp reader's reply is malformed at byte 24: mesh "
              "count 4294967295 exceeds the limit 16384");
    bad = reply;
    poke<std::uint32_t>(bad, kMeshCount, 16384);
    EXPECT_NE(errorOf(bad).find("at byte 24: mesh count 16384 needs 458752 bytes"),
              std::string::npos)
        << errorOf(bad);
    bad = reply;
    poke<std::uint32_t>(bad, kFirstVertexCount, 4000000);  // within the limit, not in the reply
    EXPECT_NE(errorOf(bad).find("vertex count 4000000 needs 48000000 bytes"), std::string::npos)
        << errorOf(bad);
    bad = reply;
    poke<std::uint32_t>(bad, kFirstVertexCount, 5000000);
    EXPECT_NE(errorOf(bad).find("vertex count 5000000 exceeds the limit 4194304"),
              std::string::npos)
        << errorOf(bad);
    bad = reply;
    poke<std::uint32_t>(bad, kFirstMesh + 8, 2000);  // the name's length
    EXPECT_NE(errorOf(bad).find("at byte 36: mesh name length 2000 exceeds the limit 1024"),
              std::string::npos)
        << errorOf(bad);
}

TEST(AssimpReply, TheMeshIsChecked) {
    CharacterMesh mesh = quad();
    mesh.primitives[0].positions[2].y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(errorOf(encodeAssimpMesh(mesh)),
              "head.obj: mesh 0 (Face): vertex 2 is not a finite position");
    mesh = quad();
    mesh.primitives[1].triangles[2] = 4;
    EXPECT_EQ(errorOf(encodeAssimpMesh(mesh)),
              "head.obj: mesh 3 (Teeth): triangle 0 names vertex 4 of 4");
    mesh = quad();
    mesh.primitives[1].mesh = 0;
    EXPECT_NE(errorOf(encodeAssimpMesh(mesh)).find("mesh index 0 after 0 (not increasing)"),
              std::string::npos);
    mesh = quad();
    mesh.primitives[0].materialIndex = -2;
    EXPECT_NE(errorOf(encodeAssimpMesh(mesh)).find("material index -2"), std::string::npos);
    // A mesh without triangles is dropped; none at all is said.
    mesh = quad();
    mesh.primitives[0].triangles.clear();
    EXPECT_EQ(decodeAssimpReply(encodeAssimpMesh(mesh), "head.obj").primitives.size(), 1u);
    mesh.primitives[1].triangles.clear();
    EXPECT_EQ(errorOf(encodeAssimpMesh(mesh)), "head.obj: no triangles in the mesh");
}
