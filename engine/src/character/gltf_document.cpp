#include "articula/character/gltf_document.hpp"

#include <draco/compression/decode.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <set>

namespace articula::character {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& place,
                       const std::string& what) {
    throw CharacterFileError(path.string() + ": " + place + ": " + what);
}

// Extensions whose meaning the reader either decodes or may pass through untouched (they
// change how materials and textures look, never where vertices are).
const std::set<std::string>& understoodExtensions() {
    static const std::set<std::string> names = {"EXT_meshopt_compression",
                                                "KHR_draco_mesh_compression",
                                                "KHR_mesh_quantization",
                                                "KHR_texture_transform",
                                                "EXT_texture_webp",
                                                "KHR_texture_basisu",
                                                "EXT_texture_avif",
                                                "KHR_materials_unlit",
                                                "KHR_materials_emissive_strength",
                                                "KHR_materials_clearcoat",
                                                "KHR_materials_transmission",
                                                "KHR_materials_volume",
                                                "KHR_materials_ior",
                                                "KHR_materials_specular",
                                                "KHR_materials_sheen",
                                                "KHR_materials_iridescence",
                                                "KHR_materials_variants",
                                                "KHR_lights_punctual",
                                                "KHR_materials_pbrSpecularGlossiness"};
    return names;
}

std::size_t componentSize(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
            return 2;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return 4;
        default:
            return 0;
    }
}

std::size_t componentCount(const std::string& type) {
    static const std::map<std::string, std::size_t> counts = {
        {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4},
        {"MAT2", 4},   {"MAT3", 9}, {"MAT4", 16}};
    auto it = counts.find(type);
    return it == counts.end() ? 0 : it->second;
}

// The document's JSON with the checks every reader of an index needs.
class Checker {
  public:
    Checker(const std::filesystem::path& path, const json& root) : path_(path), root_(root) {}

    [[noreturn]] void error(const std::string& place, const std::string& what) const {
        fail(path_, place, what);
    }

    const json& array(const std::string& name) const {
        static const json empty = json::array();
        auto it = root_.find(name);
        if (it == root_.end()) return empty;
        if (!it->is_array()) error("/" + name, "must be an array");
        if (it->size() > kMaxGltfObjects)
            error("/" + name, std::to_string(it->size()) + " entries exceed the limit " +
                                  std::to_string(kMaxGltfObjects));
        return *it;
    }

    // obj[key] as a count or offset: a non-negative integer (missing: `fallback`, or an error
    // when fallback < 0).
    std::size_t unsignedAt(const json& obj, const std::string& key, const std::string& place,
                           long long fallback = -1) const {
        auto it = obj.find(key);
        if (it == obj.end()) {
            if (fallback < 0) error(place, "\"" + key + "\" is missing");
            return std::size_t(fallback);
        }
        if (!it->is_number_integer() || it->get<long long>() < 0)
            error(place + "/" + key, "must be a non-negative integer");
        return it->get<std::size_t>();
    }

    // obj[key] as an index into the top-level array `into`; -1 when absent and optional.
    int indexAt(const json& obj, const std::string& key, const std::string& into,
                const std::string& place, bool required) const {
        auto it = obj.find(key);
        if (it == obj.end()) {
            if (required) error(place, "\"" + key + "\" is missing");
            return -1;
        }
        const json& target = array(into);
        if (!it->is_number_integer() || it->get<long long>() < 0 ||
            it->get<long long>() >= static_cast<long long>(target.size()))
            error(place + "/" + key, "refers to /" + into + "/" + it->dump() +
                                         ", which does not exist (" +
                                         std::to_string(target.size()) + " " + into + ")");
        return it->get<int>();
    }

  private:
    const std::filesystem::path& path_;
    const json& root_;
};

std::vector<unsigned char> readFileBytes(const std::filesystem::path& path,
                                         const std::filesystem::path& reportAs,
                                         const std::string& place, std::uintmax_t limit) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) fail(reportAs, place, "is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(reportAs, place, "cannot open " + path.string() + ": " + std::strerror(errno));
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) fail(reportAs, place, "cannot read " + path.string());
    if (std::uintmax_t(size) > limit)
        fail(reportAs, place,
             path.filename().string() + " has " + std::to_string(size) + " bytes, over the limit " +
                 std::to_string(limit));
    in.seekg(0);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
        fail(reportAs, place, "cannot read " + path.string());
    return bytes;
}

std::uint32_t le32(const unsigned char* p) {
    return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
           std::uint32_t(p[3]) << 24;
}

struct Container {
    std::string jsonText;
    std::vector<unsigned char> bin;
    bool hasBin = false;
    bool binary = false;
};

Container splitContainer(const std::filesystem::path& path, std::vector<unsigned char>&& bytes) {
    Container c;
    if (bytes.size() < 4 || std::memcmp(bytes.data(), "glTF", 4) != 0) {
        c.jsonText.assign(bytes.begin(), bytes.end());
        return c;
    }
    c.binary = true;
    if (bytes.size() < 12)
        fail(path, "byte 0",
             "truncated GLB: " + std::to_string(bytes.size()) + " bytes, the header alone is 12");
    const std::uint32_t version = le32(&bytes[4]);
    const std::uint32_t length = le32(&bytes[8]);
    if (version != 2)
        fail(path, "byte 4", "GLB version " + std::to_string(version) + ", only 2 is read");
    if (length > bytes.size())
        fail(path, "byte 8",
             "truncated GLB: the header says " + std::to_string(length) + " bytes, the file has " +
                 std::to_string(bytes.size()));
    std::size_t offset = 12;
    int chunk = 0;
    while (offset < length) {
        if (length - offset < 8)
            fail(path, "byte " + std::to_string(offset), "truncated GLB chunk header");
        const std::uint32_t chunkLength = le32(&bytes[offset]);
        const std::uint32_t chunkType = le32(&bytes[offset + 4]);
        if (chunkLength > length - offset - 8)
            fail(path, "byte " + std::to_string(offset),
                 "truncated GLB: chunk " + std::to_string(chunk) + " says " +
                     std::to_string(chunkLength) + " bytes, " +
                     std::to_string(length - offset - 8) + " are left");
        const unsigned char* data = &bytes[offset + 8];
        if (chunk == 0) {
            if (chunkType != 0x4E4F534Au)
                fail(path, "byte " + std::to_string(offset + 4), "the first GLB chunk is not JSON");
            c.jsonText.assign(data, data + chunkLength);
        } else if (chunk == 1 && chunkType == 0x004E4942u) {
            c.bin.assign(data, data + chunkLength);
            c.hasBin = true;
        }
        offset += 8 + std::size_t(chunkLength);
        ++chunk;
    }
    if (chunk == 0) fail(path, "byte 12", "GLB without a JSON chunk");
    return c;
}

bool base64Decode(const std::string& text, std::vector<unsigned char>& out) {
    auto value = [](char ch) -> int {
        if (ch >= 'A' && ch <= 'Z') return ch - 'A';
        if (ch >= 'a' && ch <= 'z') return ch - 'a' + 26;
        if (ch >= '0' && ch <= '9') return ch - '0' + 52;
        if (ch == '+' || ch == '-') return 62;
        if (ch == '/' || ch == '_') return 63;
        return -1;
    };
    out.clear();
    out.reserve(text.size() / 4 * 3);
    unsigned bits = 0;
    int count = 0;
    for (char ch : text) {
        if (ch == '=') break;
        const int v = value(ch);
        if (v < 0) return false;
        bits = (bits << 6) | unsigned(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(static_cast<unsigned char>((bits >> count) & 0xFF));
        }
    }
    return true;
}

std::string percentDecode(const std::string& uri) {
    std::string out;
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out.push_back(static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16)));
            i += 2;
        } else {
            out.push_back(uri[i]);
        }
    }
    return out;
}

// Buffers' bytes as declared: the GLB's BIN chunk, a data URI, an external file, or (for an
// EXT_meshopt_compression fallback buffer without a URI) zeros the decoder fills.
std::vector<std::vector<unsigned char>> loadBuffers(const std::filesystem::path& path,
                                                    const Checker& check, json& root,
                                                    Container& container) {
    json& buffers = root["buffers"];
    if (buffers.is_null()) buffers = json::array();
    check.array("buffers");
    std::vector<std::vector<unsigned char>> data(buffers.size());
    std::size_t total = 0;
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const std::string place = "/buffers/" + std::to_string(i);
        json& buffer = buffers[i];
        if (!buffer.is_object()) check.error(place, "must be an object");
        const std::size_t byteLength = check.unsignedAt(buffer, "byteLength", place);
        if (byteLength > kMaxGltfBufferBytes)
            check.error(place + "/byteLength", std::to_string(byteLength) +
                                                   " bytes exceed the limit " +
                                                   std::to_string(kMaxGltfBufferBytes));
        total += byteLength;
        if (total > kMaxGltfDecodedBytes)
            check.error(place, "all buffers together exceed the limit " +
                                   std::to_string(kMaxGltfDecodedBytes) + " bytes");
        const bool fallback = buffer.contains("extensions") && buffer["extensions"].is_object() &&
                              buffer["extensions"].contains("EXT_meshopt_compression");
        auto uri = buffer.find("uri");
        std::vector<unsigned char> bytes;
        if (uri == buffer.end()) {
            if (container.binary && i == 0 && container.hasBin) {
                bytes = std::move(container.bin);
            } else if (fallback) {
                bytes.assign(byteLength, 0);
            } else {
                check.error(place, container.binary && i == 0
                                       ? "the GLB has no BIN chunk"
                                       : "no \"uri\" and not the GLB's BIN chunk");
            }
        } else {
            if (!uri->is_string()) check.error(place + "/uri", "must be a string");
            const std::string text = uri->get<std::string>();
            if (text.rfind("data:", 0) == 0) {
                const auto comma = text.find(";base64,");
                if (comma == std::string::npos || !base64Decode(text.substr(comma + 8), bytes))
                    check.error(place + "/uri", "not a base64 data URI");
            } else {
                const std::filesystem::path file = path.parent_path() / percentDecode(text);
                bytes = readFileBytes(file, path, place + "/uri", kMaxGltfBufferBytes);
            }
        }
        if (bytes.size() < byteLength)
            check.error(place, "byteLength is " + std::to_string(byteLength) + " but only " +
                                   std::to_string(bytes.size()) + " bytes are there");
        bytes.resize(byteLength);
        data[i] = std::move(bytes);
    }
    return data;
}

struct ViewInfo {
    std::size_t buffer = 0, offset = 0, length = 0, stride = 0;
};

ViewInfo checkBufferView(const Checker& check, const json& root, std::size_t i) {
    const std::string place = "/bufferViews/" + std::to_string(i);
    const json& view = check.array("bufferViews")[i];
    if (!view.is_object()) check.error(place, "must be an object");
    ViewInfo v;
    v.buffer = std::size_t(check.indexAt(view, "buffer", "buffers", place, true));
    v.offset = check.unsignedAt(view, "byteOffset", place, 0);
    v.length = check.unsignedAt(view, "byteLength", place);
    v.stride = check.unsignedAt(view, "byteStride", place, 0);
    if (view.contains("byteStride") && (v.stride < 4 || v.stride > 252 || v.stride % 4 != 0))
        check.error(place + "/byteStride", "must be a multiple of 4 in [4, 252]");
    const std::size_t bufferLength = root["buffers"][v.buffer]["byteLength"].get<std::size_t>();
    if (v.offset > bufferLength || v.length > bufferLength - v.offset)
        check.error(place, "bytes [" + std::to_string(v.offset) + ", " + std::to_string(v.offset) +
                               "+" + std::to_string(v.length) + ") reach past the end of buffer " +
                               std::to_string(v.buffer) + " (" + std::to_string(bufferLength) +
                               " bytes)");
    return v;
}

void checkAccessors(const Checker& check, const std::vector<ViewInfo>& views) {
    const json& accessors = check.array("accessors");
    for (std::size_t i = 0; i < accessors.size(); ++i) {
        const std::string place = "/accessors/" + std::to_string(i);
        const json& a = accessors[i];
        if (!a.is_object()) check.error(place, "must be an object");
        const std::size_t count = check.unsignedAt(a, "count", place);
        if (count == 0) check.error(place + "/count", "must be at least 1");
        if (count > kMaxGltfAccessorCount)
            check.error(place + "/count", std::to_string(count) + " exceeds the limit " +
                                              std::to_string(kMaxGltfAccessorCount));
        const int componentType = int(check.unsignedAt(a, "componentType", place));
        const std::size_t csize = componentSize(componentType);
        if (csize == 0)
            check.error(place + "/componentType",
                        "unknown component type " + std::to_string(componentType));
        if (!a.contains("type") || !a["type"].is_string() ||
            componentCount(a["type"].get<std::string>()) == 0)
            check.error(place + "/type", "must be SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3 or MAT4");
        const std::size_t element = csize * componentCount(a["type"].get<std::string>());
        const int view = check.indexAt(a, "bufferView", "bufferViews", place, false);
        const std::size_t offset = check.unsignedAt(a, "byteOffset", place, 0);
        if (view >= 0) {
            const ViewInfo& v = views[std::size_t(view)];
            const std::size_t stride = v.stride ? v.stride : element;
            if (offset % csize != 0)
                check.error(place + "/byteOffset", "not a multiple of the component size");
            if (offset > v.length || element > v.length - offset ||
                (count - 1) > (v.length - offset - element) / stride)
                check.error(place,
                            std::to_string(count) + " elements of " + std::to_string(element) +
                                " bytes (stride " + std::to_string(stride) + ") from byte " +
                                std::to_string(offset) + " do not fit in bufferView " +
                                std::to_string(view) + " (" + std::to_string(v.length) + " bytes)");
        }
        if (a.contains("sparse")) {
            const json& s = a["sparse"];
            const std::string sp = place + "/sparse";
            const std::size_t scount = check.unsignedAt(s, "count", sp);
            if (scount == 0 || scount > count)
                check.error(sp + "/count", "must be in [1, accessor count]");
            for (const char* part : {"indices", "values"}) {
                if (!s.contains(part) || !s[part].is_object())
                    check.error(sp, std::string("\"") + part + "\" is missing");
                const json& p = s[part];
                const int pv = check.indexAt(p, "bufferView", "bufferViews", sp + "/" + part, true);
                const std::size_t po = check.unsignedAt(p, "byteOffset", sp + "/" + part, 0);
                std::size_t esize = element;
                if (std::string(part) == "indices") {
                    esize =
                        componentSize(int(check.unsignedAt(p, "componentType", sp + "/" + part)));
                    if (esize == 0 ||
                        (esize == 4 && p["componentType"] != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
                        check.error(sp + "/indices/componentType",
                                    "must be an unsigned integer type");
                }
                const ViewInfo& v = views[std::size_t(pv)];
                if (po > v.length || scount > (v.length - po) / esize)
                    check.error(sp + "/" + part,
                                "does not fit in bufferView " + std::to_string(pv));
            }
        }
    }
}

// Decompresses every EXT_meshopt_compression buffer view into its (fallback) buffer and
// drops the extension.
bool decodeMeshopt(const Checker& check, json& root,
                   std::vector<std::vector<unsigned char>>& buffers,
                   const std::vector<ViewInfo>& views) {
    bool any = false;
    json& bufferViews = root["bufferViews"];
    for (std::size_t i = 0; i < views.size(); ++i) {
        json& view = bufferViews[i];
        if (!view.contains("extensions") || !view["extensions"].is_object()) continue;
        auto ext = view["extensions"].find("EXT_meshopt_compression");
        if (ext == view["extensions"].end()) continue;
        const std::string place =
            "/bufferViews/" + std::to_string(i) + "/extensions/EXT_meshopt_compression";
        const json& e = *ext;
        if (!e.is_object()) check.error(place, "must be an object");
        const std::size_t source = std::size_t(check.indexAt(e, "buffer", "buffers", place, true));
        const std::size_t offset = check.unsignedAt(e, "byteOffset", place, 0);
        const std::size_t length = check.unsignedAt(e, "byteLength", place);
        const std::size_t stride = check.unsignedAt(e, "byteStride", place);
        const std::size_t count = check.unsignedAt(e, "count", place);
        const std::string mode = e.value("mode", std::string());
        const std::string filter = e.value("filter", std::string("NONE"));
        if (offset > buffers[source].size() || length > buffers[source].size() - offset)
            check.error(place,
                        "compressed bytes reach past the end of buffer " + std::to_string(source));
        if (count > kMaxGltfAccessorCount)
            check.error(place + "/count", std::to_string(count) + " exceeds the limit " +
                                              std::to_string(kMaxGltfAccessorCount));
        if (stride == 0 || stride > 256 || count * stride > views[i].length)
            check.error(place, "count " + std::to_string(count) + " x byteStride " +
                                   std::to_string(stride) + " does not fit the bufferView's " +
                                   std::to_string(views[i].length) + " bytes");
        const ViewInfo& target = views[i];
        if (buffers[target.buffer].size() < target.offset + count * stride)
            check.error(place,
                        "the decoded bytes do not fit buffer " + std::to_string(target.buffer));
        // Decode into a separate array: source and target may be the same buffer.
        std::vector<unsigned char> out(count * stride);
        const unsigned char* in = buffers[source].data() + offset;
        int rc = -1;
        if (mode == "ATTRIBUTES") {
            if (stride % 4 != 0)
                check.error(place + "/byteStride", "must be a multiple of 4 for ATTRIBUTES");
            rc = meshopt_decodeVertexBuffer(out.data(), count, stride, in, length);
        } else if (mode == "TRIANGLES") {
            if ((stride != 2 && stride != 4) || count % 3 != 0)
                check.error(place, "TRIANGLES needs byteStride 2 or 4 and a count divisible by 3");
            rc = meshopt_decodeIndexBuffer(out.data(), count, stride, in, length);
        } else if (mode == "INDICES") {
            if (stride != 2 && stride != 4)
                check.error(place + "/byteStride", "INDICES needs byteStride 2 or 4");
            rc = meshopt_decodeIndexSequence(out.data(), count, stride, in, length);
        } else {
            check.error(place + "/mode", "unknown mode \"" + mode + "\"");
        }
        if (rc != 0)
            check.error(place, "meshopt data do not decode (code " + std::to_string(rc) + ")");
        if (filter == "OCTAHEDRAL") {
            if (stride != 4 && stride != 8)
                check.error(place + "/filter", "OCTAHEDRAL needs byteStride 4 or 8");
            meshopt_decodeFilterOct(out.data(), count, stride);
        } else if (filter == "QUATERNION") {
            if (stride != 8) check.error(place + "/filter", "QUATERNION needs byteStride 8");
            meshopt_decodeFilterQuat(out.data(), count, stride);
        } else if (filter == "EXPONENTIAL") {
            if (stride % 4 != 0)
                check.error(place + "/filter", "EXPONENTIAL needs a byteStride multiple of 4");
            meshopt_decodeFilterExp(out.data(), count, stride);
        } else if (filter != "NONE") {
            check.error(place + "/filter", "unknown filter \"" + filter + "\"");
        }
        std::copy(out.begin(), out.end(),
                  buffers[target.buffer].begin() + std::ptrdiff_t(target.offset));
        view["extensions"].erase("EXT_meshopt_compression");
        if (view["extensions"].empty()) view.erase("extensions");
        any = true;
    }
    for (json& buffer : root["buffers"]) {
        if (buffer.contains("extensions") && buffer["extensions"].is_object()) {
            buffer["extensions"].erase("EXT_meshopt_compression");
            if (buffer["extensions"].empty()) buffer.erase("extensions");
        }
    }
    return any;
}

template <typename T>
void convertDraco(const draco::PointAttribute& attribute, std::size_t points,
                  std::size_t components, unsigned char* out) {
    std::vector<T> value(components);
    for (std::size_t p = 0; p < points; ++p) {
        const auto index = attribute.mapped_index(draco::PointIndex(std::uint32_t(p)));
        attribute.ConvertValue<T>(index, static_cast<std::int8_t>(components), value.data());
        std::memcpy(out + p * components * sizeof(T), value.data(), components * sizeof(T));
    }
}

// Decodes every KHR_draco_mesh_compression primitive into new plain buffer views of one
// extra buffer, points the primitive's accessors at them and drops the extension.
bool decodeDraco(const Checker& check, json& root, std::vector<std::vector<unsigned char>>& buffers,
                 const std::vector<ViewInfo>& views) {
    std::vector<unsigned char> extra;
    const std::size_t extraIndex = buffers.size();
    const std::size_t firstNewView =
        root["bufferViews"].is_array() ? root["bufferViews"].size() : 0;
    json newViews = json::array();
    auto append = [&](std::size_t bytes) {
        extra.resize((extra.size() + 3) / 4 * 4);
        const std::size_t at = extra.size();
        if (at + bytes > kMaxGltfBufferBytes)
            check.error("/buffers", "decoded draco data exceed the buffer limit");
        extra.resize(at + bytes);
        newViews.push_back({{"buffer", extraIndex}, {"byteOffset", at}, {"byteLength", bytes}});
        return at;
    };
    json& accessors = root["accessors"];
    const json& meshes = check.array("meshes");
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const json& prims = meshes[m].value("primitives", json::array());
        for (std::size_t p = 0; p < prims.size(); ++p) {
            const json& prim = prims[p];
            if (!prim.contains("extensions") ||
                !prim["extensions"].contains("KHR_draco_mesh_compression"))
                continue;
            const std::string place = "/meshes/" + std::to_string(m) + "/primitives/" +
                                      std::to_string(p) + "/extensions/KHR_draco_mesh_compression";
            const json& e = prim["extensions"]["KHR_draco_mesh_compression"];
            if (!e.is_object()) check.error(place, "must be an object");
            const std::size_t v =
                std::size_t(check.indexAt(e, "bufferView", "bufferViews", place, true));
            const ViewInfo& view = views[v];
            draco::DecoderBuffer input;
            input.Init(reinterpret_cast<const char*>(buffers[view.buffer].data() + view.offset),
                       view.length);
            draco::Decoder decoder;
            auto decodedMesh = decoder.DecodeMeshFromBuffer(&input);
            if (!decodedMesh.ok())
                check.error(place,
                            "draco data do not decode: " + decodedMesh.status().error_msg_string());
            const std::unique_ptr<draco::Mesh> mesh = std::move(decodedMesh).value();
            const std::size_t points = mesh->num_points();
            if (!e.contains("attributes") || !e["attributes"].is_object())
                check.error(place, "\"attributes\" is missing");
            for (auto& [name, id] : e["attributes"].items()) {
                const std::string ap = place + "/attributes/" + name;
                if (!prim["attributes"].contains(name))
                    check.error(ap, "names an attribute the primitive does not have");
                const int acc = check.indexAt(prim["attributes"], name, "accessors", ap, true);
                json& a = accessors[std::size_t(acc)];
                if (!id.is_number_unsigned()) check.error(ap, "must be an attribute id");
                const draco::PointAttribute* attribute =
                    mesh->GetAttributeByUniqueId(id.get<std::uint32_t>());
                if (!attribute) check.error(ap, "no draco attribute has id " + id.dump());
                if (a["count"].get<std::size_t>() != points)
                    check.error("/accessors/" + std::to_string(acc) + "/count",
                                "is " + a["count"].dump() + " but the draco data have " +
                                    std::to_string(points) + " points");
                const std::size_t components = componentCount(a["type"].get<std::string>());
                const int type = a["componentType"].get<int>();
                const std::size_t at = append(points * components * componentSize(type));
                unsigned char* out = extra.data() + at;
                switch (type) {
                    case TINYGLTF_COMPONENT_TYPE_FLOAT:
                        convertDraco<float>(*attribute, points, components, out);
                        break;
                    case TINYGLTF_COMPONENT_TYPE_BYTE:
                        convertDraco<std::int8_t>(*attribute, points, components, out);
                        break;
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
                        convertDraco<std::uint8_t>(*attribute, points, components, out);
                        break;
                    case TINYGLTF_COMPONENT_TYPE_SHORT:
                        convertDraco<std::int16_t>(*attribute, points, components, out);
                        break;
                    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
                        convertDraco<std::uint16_t>(*attribute, points, components, out);
                        break;
                    default:
                        convertDraco<std::uint32_t>(*attribute, points, components, out);
                        break;
                }
                a["bufferView"] = firstNewView + newViews.size() - 1;
                a.erase("byteOffset");
            }
            if (prim.contains("indices")) {
                const int acc = check.indexAt(prim, "indices", "accessors", place, true);
                json& a = accessors[std::size_t(acc)];
                const std::size_t count = std::size_t(mesh->num_faces()) * 3;
                if (a["count"].get<std::size_t>() != count)
                    check.error("/accessors/" + std::to_string(acc) + "/count",
                                "is " + a["count"].dump() + " but the draco data have " +
                                    std::to_string(count) + " indices");
                const int type = a["componentType"].get<int>();
                const std::size_t size = componentSize(type);
                const std::size_t at = append(count * size);
                for (std::size_t f = 0; f < mesh->num_faces(); ++f) {
                    const auto& face = mesh->face(draco::FaceIndex(std::uint32_t(f)));
                    for (int k = 0; k < 3; ++k) {
                        const std::uint32_t index = face[k].value();
                        if (size < 4 && index >= (1u << (8 * size)))
                            check.error("/accessors/" + std::to_string(acc),
                                        "a draco index does not fit the component type");
                        std::memcpy(extra.data() + at + (f * 3 + std::size_t(k)) * size, &index,
                                    size);  // little-endian
                    }
                }
                a["bufferView"] = firstNewView + newViews.size() - 1;
                a.erase("byteOffset");
            }
        }
    }
    if (newViews.empty()) return false;
    for (json& mesh : root["meshes"])
        for (json& prim : mesh["primitives"])
            if (prim.contains("extensions")) {
                prim["extensions"].erase("KHR_draco_mesh_compression");
                if (prim["extensions"].empty()) prim.erase("extensions");
            }
    if (!root["bufferViews"].is_array()) root["bufferViews"] = json::array();
    for (json& view : newViews) root["bufferViews"].push_back(std::move(view));
    root["buffers"].push_back({{"byteLength", extra.size()}});
    buffers.push_back(std::move(extra));
    return true;
}

void dropExtension(json& root, const std::string& name) {
    for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
        auto it = root.find(list);
        if (it == root.end() || !it->is_array()) continue;
        it->erase(std::remove(it->begin(), it->end(), json(name)), it->end());
        if (it->empty()) root.erase(list);
    }
}

// Counts agree inside each primitive; there is at least one triangle.
void checkMeshes(const Checker& check) {
    const json& meshes = check.array("meshes");
    const json& accessors = check.array("accessors");
    std::size_t triangles = 0;
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const std::string mp = "/meshes/" + std::to_string(m);
        const json& mesh = meshes[m];
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array() ||
            mesh["primitives"].empty())
            check.error(mp + "/primitives", "must be a non-empty array");
        for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
            const std::string pp = mp + "/primitives/" + std::to_string(p);
            const json& prim = mesh["primitives"][p];
            if (!prim.is_object() || !prim.contains("attributes") ||
                !prim["attributes"].is_object())
                check.error(pp + "/attributes", "is missing");
            const int position = check.indexAt(prim["attributes"], "POSITION", "accessors",
                                               pp + "/attributes", false);
            std::size_t count =
                position >= 0 ? accessors[std::size_t(position)]["count"].get<std::size_t>() : 0;
            for (auto& [name, value] : prim["attributes"].items()) {
                const int acc =
                    check.indexAt(prim["attributes"], name, "accessors", pp + "/attributes", true);
                (void)value;
                const std::size_t c = accessors[std::size_t(acc)]["count"].get<std::size_t>();
                if (position >= 0 && c != count)
                    check.error(pp + "/attributes/" + name,
                                "accessor " + std::to_string(acc) + " has " + std::to_string(c) +
                                    " elements, POSITION has " + std::to_string(count));
            }
            if (prim.contains("targets")) {
                if (!prim["targets"].is_array()) check.error(pp + "/targets", "must be an array");
                for (std::size_t t = 0; t < prim["targets"].size(); ++t)
                    for (auto& [name, value] : prim["targets"][t].items()) {
                        const std::string tp = pp + "/targets/" + std::to_string(t);
                        const int acc =
                            check.indexAt(prim["targets"][t], name, "accessors", tp, true);
                        (void)value;
                        if (accessors[std::size_t(acc)]["count"].get<std::size_t>() != count)
                            check.error(tp + "/" + name, "accessor " + std::to_string(acc) +
                                                             " does not have POSITION's " +
                                                             std::to_string(count) + " elements");
                    }
            }
            if (prim.contains("mode") && !prim["mode"].is_number_integer())
                check.error(pp + "/mode", "must be an integer");
            const long long mode = prim.value("mode", 4LL);
            if (mode < 4 || mode > 6 || position < 0) continue;
            const int indices = check.indexAt(prim, "indices", "accessors", pp, false);
            if (indices >= 0) count = accessors[std::size_t(indices)]["count"].get<std::size_t>();
            triangles += mode == 4 ? count / 3 : (count >= 3 ? count - 2 : 0);
        }
    }
    if (triangles == 0) check.error("/meshes", "the file has no triangles");
}

struct MemoryFiles {
    std::filesystem::path directory;
    std::map<std::string, std::vector<unsigned char>*> buffers;
};

const std::string kMemoryPrefix = "articula-decoded-buffer|";

bool memoryFileExists(const std::string& name, void* user) {
    auto* files = static_cast<MemoryFiles*>(user);
    if (files->buffers.count(name)) return true;
    std::error_code ec;
    return std::filesystem::is_regular_file(files->directory / name, ec);
}

std::string memoryExpandPath(const std::string& name, void*) {
    return name;
}

bool memoryReadFile(std::vector<unsigned char>* out, std::string* err, const std::string& name,
                    void* user) {
    auto* files = static_cast<MemoryFiles*>(user);
    auto it = files->buffers.find(name);
    if (it != files->buffers.end()) {
        *out = std::move(*it->second);
        return true;
    }
    // An image's file: its bytes are not needed (images are not decoded).
    out->clear();
    if (err) err->clear();
    return true;
}

bool memoryWriteFile(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
    return false;
}

bool keepImageUndecoded(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                        const unsigned char*, int, void*) {
    return true;
}

const unsigned char* elementAddress(const GltfDocument& doc, const tinygltf::Accessor& a,
                                    std::size_t i, std::size_t element) {
    const tinygltf::BufferView& view = doc.model.bufferViews[std::size_t(a.bufferView)];
    const std::size_t stride = view.byteStride ? view.byteStride : element;
    return doc.model.buffers[std::size_t(view.buffer)].data.data() + view.byteOffset +
           a.byteOffset + i * stride;
}

float component(const unsigned char* p, int type, bool normalized) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
            float f;
            std::memcpy(&f, p, 4);
            return f;
        }
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const auto v = static_cast<std::int8_t>(*p);
            return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return normalized ? float(*p) / 255.0f : float(*p);
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            std::int16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return normalized ? float(v) / 65535.0f : float(v);
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return float(v);
        }
    }
}

std::uint32_t unsignedComponent(const unsigned char* p, int type) {
    switch (type) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
            return *p;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            std::uint16_t v;
            std::memcpy(&v, p, 2);
            return v;
        }
        default: {
            std::uint32_t v;
            std::memcpy(&v, p, 4);
            return v;
        }
    }
}

template <int N>
std::vector<float> readFloats(const GltfDocument& doc, int index, int wantType) {
    const std::string place = "/accessors/" + std::to_string(index);
    if (index < 0 || std::size_t(index) >= doc.model.accessors.size())
        fail(doc.path, place, "no such accessor");
    const tinygltf::Accessor& a = doc.model.accessors[std::size_t(index)];
    if (a.type != wantType)
        fail(doc.path, place + "/type",
             "must be " + std::string(N == 3   ? "VEC3"
                                      : N == 2 ? "VEC2"
                                               : "SCALAR"));
    if (a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(doc.path, place + "/componentType", "unsigned int is not an attribute type");
    const std::size_t csize = componentSize(a.componentType);
    std::vector<float> out(a.count * N, 0.0f);
    if (a.bufferView >= 0)
        for (std::size_t i = 0; i < a.count; ++i) {
            const unsigned char* p = elementAddress(doc, a, i, csize * N);
            for (int k = 0; k < N; ++k)
                out[i * N + std::size_t(k)] =
                    component(p + std::size_t(k) * csize, a.componentType, a.normalized);
        }
    if (a.sparse.isSparse) {
        const auto& s = a.sparse;
        const tinygltf::BufferView& iv = doc.model.bufferViews[std::size_t(s.indices.bufferView)];
        const tinygltf::BufferView& vv = doc.model.bufferViews[std::size_t(s.values.bufferView)];
        const std::size_t isize = componentSize(s.indices.componentType);
        const unsigned char* ip = doc.model.buffers[std::size_t(iv.buffer)].data.data() +
                                  iv.byteOffset + std::size_t(s.indices.byteOffset);
        const unsigned char* vp = doc.model.buffers[std::size_t(vv.buffer)].data.data() +
                                  vv.byteOffset + std::size_t(s.values.byteOffset);
        for (std::size_t j = 0; j < std::size_t(s.count); ++j) {
            const std::uint32_t at = unsignedComponent(ip + j * isize, s.indices.componentType);
            if (at >= a.count)
                fail(doc.path, place + "/sparse/indices",
                     "index " + std::to_string(at) + " is past the count");
            for (int k = 0; k < N; ++k)
                out[at * N + std::size_t(k)] =
                    component(vp + (j * N + std::size_t(k)) * csize, a.componentType, a.normalized);
        }
    }
    for (std::size_t i = 0; i < out.size(); ++i)
        if (!std::isfinite(out[i]))
            fail(doc.path, place, "element " + std::to_string(i / N) + " is not a finite number");
    return out;
}

}  // namespace

std::vector<glm::vec3> readVec3Accessor(const GltfDocument& doc, int index) {
    const std::vector<float> f = readFloats<3>(doc, index, TINYGLTF_TYPE_VEC3);
    std::vector<glm::vec3> out(f.size() / 3);
    std::memcpy(out.data(), f.data(), f.size() * sizeof(float));
    return out;
}

std::vector<float> readScalarAccessor(const GltfDocument& doc, int index) {
    return readFloats<1>(doc, index, TINYGLTF_TYPE_SCALAR);
}

std::vector<glm::vec2> readVec2Accessor(const GltfDocument& doc, int index) {
    const std::vector<float> f = readFloats<2>(doc, index, TINYGLTF_TYPE_VEC2);
    std::vector<glm::vec2> out(f.size() / 2);
    std::memcpy(out.data(), f.data(), f.size() * sizeof(float));
    return out;
}

std::vector<std::uint32_t> readIndices(const GltfDocument& doc,
                                       const tinygltf::Primitive& primitive) {
    auto position = primitive.attributes.find("POSITION");
    if (position == primitive.attributes.end()) fail(doc.path, "a primitive", "has no POSITION");
    const std::size_t vertices = doc.model.accessors[std::size_t(position->second)].count;
    std::vector<std::uint32_t> order;
    std::string place = "/accessors/" + std::to_string(primitive.indices);
    if (primitive.indices >= 0) {
        const tinygltf::Accessor& a = doc.model.accessors[std::size_t(primitive.indices)];
        if (a.type != TINYGLTF_TYPE_SCALAR ||
            (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
             a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
             a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) ||
            a.bufferView < 0)
            fail(doc.path, place, "indices must be unsigned scalars in a buffer view");
        order.resize(a.count);
        const std::size_t csize = componentSize(a.componentType);
        for (std::size_t i = 0; i < a.count; ++i) {
            order[i] = unsignedComponent(elementAddress(doc, a, i, csize), a.componentType);
            if (order[i] >= vertices)
                fail(doc.path, place,
                     "index " + std::to_string(order[i]) + " (element " + std::to_string(i) +
                         ") is out of range: POSITION has " + std::to_string(vertices) +
                         " vertices");
        }
    } else {
        place = "/accessors/" + std::to_string(position->second);
        order.resize(vertices);
        for (std::size_t i = 0; i < vertices; ++i) order[i] = std::uint32_t(i);
    }
    std::vector<std::uint32_t> triangles;
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0)
            fail(doc.path, place,
                 std::to_string(order.size()) + " indices are not a whole number of triangles");
        triangles = std::move(order);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        for (std::size_t i = 2; i < order.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
                triangles.insert(triangles.end(), {order[0], order[i - 1], order[i]});
            else if (i % 2 == 0)
                triangles.insert(triangles.end(), {order[i - 2], order[i - 1], order[i]});
            else
                triangles.insert(triangles.end(), {order[i - 1], order[i - 2], order[i]});
        }
    } else {
        fail(doc.path, place, "the primitive's mode " + std::to_string(mode) + " is not triangles");
    }
    return triangles;
}

namespace {
GltfDocument readDocument(std::vector<unsigned char> bytes, const std::filesystem::path& path);
}

GltfDocument readGltfDocument(const std::filesystem::path& path) {
    return readGltfDocumentBytes(readFileBytes(path, path, "file", kMaxGltfFileBytes), path);
}

GltfDocument readGltfDocumentBytes(std::vector<unsigned char> bytes,
                                   const std::filesystem::path& path) {
    try {
        return readDocument(std::move(bytes), path);
    } catch (const nlohmann::json::exception& e) {
        // A value of a type the checks above did not foresee (they check every index, count
        // and offset first, so this is a wrong type somewhere): still an error, never a crash.
        fail(path, "document", std::string("a value of the wrong type: ") + e.what());
    }
}

namespace {

GltfDocument readDocument(std::vector<unsigned char> bytes, const std::filesystem::path& path) {
    GltfDocument doc;
    doc.path = path;
    if (bytes.size() > kMaxGltfFileBytes)
        fail(path, "file",
             std::to_string(bytes.size()) + " bytes, over the limit " +
                 std::to_string(kMaxGltfFileBytes));
    Container container = splitContainer(path, std::move(bytes));
    doc.binary = container.binary;
    json root;
    try {
        root = json::parse(container.jsonText);
    } catch (const json::parse_error& e) {
        fail(path, (container.binary ? "JSON chunk byte " : "byte ") + std::to_string(e.byte),
             "not valid JSON");
    }
    container.jsonText.clear();
    if (!root.is_object()) fail(path, "/", "the document must be a JSON object");
    const Checker check(path, root);
    if (!root.contains("asset") || !root["asset"].is_object() ||
        !root["asset"].contains("version") || !root["asset"]["version"].is_string() ||
        root["asset"]["version"].get<std::string>().rfind("2.", 0) != 0)
        fail(path, "/asset/version", "must be \"2.x\": only glTF 2 is read");
    const json& required = check.array("extensionsRequired");
    for (std::size_t i = 0; i < required.size(); ++i)
        if (!required[i].is_string() ||
            !understoodExtensions().count(required[i].get<std::string>()))
            fail(
                path, "/extensionsRequired/" + std::to_string(i),
                "the file requires " + required[i].dump() + ", which articula does not understand");
    for (const char* name : {"nodes", "meshes", "materials", "textures", "images", "samplers",
                             "skins", "animations", "scenes", "cameras"})
        check.array(name);

    std::vector<std::vector<unsigned char>> buffers = loadBuffers(path, check, root, container);
    const json& bufferViews = check.array("bufferViews");
    std::vector<ViewInfo> views;
    views.reserve(bufferViews.size());
    for (std::size_t i = 0; i < bufferViews.size(); ++i)
        views.push_back(checkBufferView(check, root, i));
    checkAccessors(check, views);
    checkMeshes(check);  // before the decoders, which walk the meshes
    if (decodeMeshopt(check, root, buffers, views)) {
        doc.decoded.push_back("EXT_meshopt_compression");
        dropExtension(root, "EXT_meshopt_compression");
    }
    if (decodeDraco(check, root, buffers, views)) {
        doc.decoded.push_back("KHR_draco_mesh_compression");
        dropExtension(root, "KHR_draco_mesh_compression");
    }

    // tinygltf parses the decoded JSON; the buffers reach it from memory.
    MemoryFiles files;
    files.directory = path.parent_path();
    json forTinygltf = root;
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const std::string name = kMemoryPrefix + std::to_string(i);
        forTinygltf["buffers"][i]["uri"] = name;
        files.buffers[name] = &buffers[i];
    }
    tinygltf::TinyGLTF loader;
    tinygltf::FsCallbacks fs{memoryFileExists, memoryExpandPath, memoryReadFile, memoryWriteFile,
                             &files};
    loader.SetFsCallbacks(fs);
    loader.SetImageLoader(keepImageUndecoded, nullptr);
    std::string err, warn;
    const std::string text = forTinygltf.dump();
    forTinygltf = json();
    if (!loader.LoadASCIIFromString(&doc.model, &err, &warn, text.c_str(), unsigned(text.size()),
                                    ""))
        fail(path, "document", "tinygltf refuses it: " + err);
    for (tinygltf::Buffer& buffer : doc.model.buffers) buffer.uri.clear();
    for (json& buffer : root["buffers"]) buffer.erase("uri");
    doc.json = std::move(root);

    // Every triangle primitive's positions are finite and its indices in range.
    for (std::size_t m = 0; m < doc.model.meshes.size(); ++m)
        for (std::size_t p = 0; p < doc.model.meshes[m].primitives.size(); ++p) {
            const tinygltf::Primitive& prim = doc.model.meshes[m].primitives[p];
            auto position = prim.attributes.find("POSITION");
            const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
            if (position == prim.attributes.end() || mode < TINYGLTF_MODE_TRIANGLES) continue;
            readVec3Accessor(doc, position->second);
            readIndices(doc, prim);
        }
    return doc;
}

}  // namespace

}  // namespace articula::character
