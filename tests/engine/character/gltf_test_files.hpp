#pragma once
// Small glTF files built in the tests: a two-triangle quad (4 vertices) as .gltf JSON with
// its buffer as a data URI, or as .glb, which each hostile-file test spoils in one place.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace articula::test {

inline std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = unsigned(bytes[i]) << 16 | unsigned(bytes[i + 1]) << 8 | bytes[i + 2];
        for (int k = 3; k >= 0; --k) out.push_back(digits[(v >> (6 * k)) & 63]);
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = unsigned(bytes[i]) << 16;
        out += std::string{digits[(v >> 18) & 63], digits[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = unsigned(bytes[i]) << 16 | unsigned(bytes[i + 1]) << 8;
        out +=
            std::string{digits[(v >> 18) & 63], digits[(v >> 12) & 63], digits[(v >> 6) & 63], '='};
    }
    return out;
}

struct QuadGltf {
    nlohmann::json json;
    std::vector<unsigned char> bin;  // positions (4 x vec3 float), normals, indices (6 x u16)
};

inline QuadGltf quadGltf() {
    QuadGltf q;
    const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    const float normals[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
    q.bin.resize(48 + 48 + 12);
    std::memcpy(q.bin.data(), positions, 48);
    std::memcpy(q.bin.data() + 48, normals, 48);
    std::memcpy(q.bin.data() + 96, indices, 12);
    q.json = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}, {"name", "Quad"}, {"extras", {{"kept", true}}}}}},
        {"meshes",
         {{{"name", "QuadMesh"},
           {"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}}}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", 4},
           {"type", "VEC3"},
           {"min", {0, 0, 0}},
           {"max", {1, 1, 0}}},
          {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
          {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 48}, {"target", 34962}},
          {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 48}, {"target", 34962}},
          {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 12}, {"target", 34963}}}},
        {"buffers", {{{"byteLength", 108}}}},
    };
    return q;
}

inline void writeGltfText(const std::filesystem::path& path, QuadGltf q) {
    q.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(q.bin);
    std::ofstream(path, std::ios::binary) << q.json.dump();
}

inline std::vector<unsigned char> glbBytes(const QuadGltf& q) {
    std::string text = q.json.dump();
    while (text.size() % 4) text.push_back(' ');
    std::vector<unsigned char> bin = q.bin;
    while (bin.size() % 4) bin.push_back(0);
    std::vector<unsigned char> out;
    out.reserve(28 + text.size() + bin.size());
    auto put32 = [&](std::uint32_t v) {
        for (int k = 0; k < 4; ++k) out.push_back(static_cast<unsigned char>(v >> (8 * k)));
    };
    for (char c : std::string("glTF")) out.push_back(static_cast<unsigned char>(c));
    put32(2);
    put32(std::uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    put32(std::uint32_t(text.size()));
    put32(0x4E4F534Au);
    for (char c : text) out.push_back(static_cast<unsigned char>(c));
    put32(std::uint32_t(bin.size()));
    put32(0x004E4942u);
    for (unsigned char c : bin) out.push_back(c);
    return out;
}

inline void writeBytes(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

inline std::filesystem::path validAvatar() {
    return std::filesystem::path(ARTICULA_TEST_DATA) / "heads/valid-avatar/White_M_1_Casual.glb";
}

}  // namespace articula::test
