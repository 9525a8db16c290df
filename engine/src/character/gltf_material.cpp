#include "articula/character/gltf_material.hpp"

#include <fstream>

namespace articula::character {
namespace {

[[noreturn]] void fail(const GltfDocument& doc, const std::string& place, const std::string& what) {
    throw CharacterFileError(doc.path.string() + ": " + place + ": " + what);
}

double number(const tinygltf::Value& v, double fallback) {
    return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

std::string mimeFromUri(const std::string& uri) {
    if (uri.rfind("data:", 0) == 0) return uri.substr(5, uri.find(';') - 5);
    const std::string ext = uri.substr(uri.find_last_of('.') + 1);
    if (ext == "png") return "image/png";
    if (ext == "jpg" || ext == "jpeg") return "image/jpeg";
    if (ext == "webp") return "image/webp";
    return "";
}

}  // namespace

GltfBaseColor baseColorOf(const GltfDocument& doc, int material) {
    GltfBaseColor out;
    if (material < 0) return out;
    if (std::size_t(material) >= doc.model.materials.size())
        fail(doc, "/materials/" + std::to_string(material), "no such material");
    const tinygltf::PbrMetallicRoughness& pbr =
        doc.model.materials[std::size_t(material)].pbrMetallicRoughness;
    for (std::size_t k = 0; k < 4 && k < pbr.baseColorFactor.size(); ++k)
        out.factor[int(k)] = float(pbr.baseColorFactor[k]);
    const tinygltf::TextureInfo& info = pbr.baseColorTexture;
    if (info.index < 0 || std::size_t(info.index) >= doc.model.textures.size()) return out;
    const tinygltf::Texture& texture = doc.model.textures[std::size_t(info.index)];
    out.image = texture.source;
    for (const char* ext : {"EXT_texture_webp", "KHR_texture_basisu", "EXT_texture_avif"}) {
        auto it = texture.extensions.find(ext);
        if (it != texture.extensions.end() && it->second.Has("source") &&
            std::string(ext) == "EXT_texture_webp")
            out.image = it->second.Get("source").GetNumberAsInt();
    }
    if (out.image < 0 || std::size_t(out.image) >= doc.model.images.size()) {
        out.image = -1;
        return out;
    }
    const tinygltf::Image& image = doc.model.images[std::size_t(out.image)];
    out.mimeType = !image.mimeType.empty() ? image.mimeType : mimeFromUri(image.uri);
    out.texCoord = info.texCoord;
    auto transform = info.extensions.find("KHR_texture_transform");
    if (transform != info.extensions.end()) {
        const tinygltf::Value& t = transform->second;
        if (t.Has("offset") && t.Get("offset").ArrayLen() == 2)
            out.offset = {float(number(t.Get("offset").Get(0), 0)),
                          float(number(t.Get("offset").Get(1), 0))};
        if (t.Has("scale") && t.Get("scale").ArrayLen() == 2)
            out.scale = {float(number(t.Get("scale").Get(0), 1)),
                         float(number(t.Get("scale").Get(1), 1))};
        if (t.Has("rotation")) out.rotation = float(number(t.Get("rotation"), 0));
        if (t.Has("texCoord")) out.texCoord = int(number(t.Get("texCoord"), out.texCoord));
    }
    return out;
}

std::vector<unsigned char> imageBytes(const GltfDocument& doc, int index) {
    const std::string place = "/images/" + std::to_string(index);
    if (index < 0 || std::size_t(index) >= doc.model.images.size())
        fail(doc, place, "no such image");
    const tinygltf::Image& image = doc.model.images[std::size_t(index)];
    if (image.bufferView >= 0) {
        if (std::size_t(image.bufferView) >= doc.model.bufferViews.size())
            fail(doc, place + "/bufferView", "no such buffer view");
        const tinygltf::BufferView& v = doc.model.bufferViews[std::size_t(image.bufferView)];
        const auto& data = doc.model.buffers[std::size_t(v.buffer)].data;
        return {data.begin() + std::ptrdiff_t(v.byteOffset),
                data.begin() + std::ptrdiff_t(v.byteOffset + v.byteLength)};
    }
    const nlohmann::json& images = doc.json["images"];
    const std::string uri = images[std::size_t(index)].value("uri", std::string());
    if (uri.empty()) fail(doc, place, "has neither a bufferView nor a uri");
    if (uri.rfind("data:", 0) == 0) {
        // The model was parsed from the same JSON; tinygltf keeps a data URI's decoded bytes
        // only when it decodes the image, so decode the base64 here.
        const auto comma = uri.find(";base64,");
        if (comma == std::string::npos) fail(doc, place + "/uri", "not a base64 data URI");
        std::vector<unsigned char> out;
        unsigned bits = 0;
        int count = 0;
        for (char ch : uri.substr(comma + 8)) {
            int v = ch >= 'A' && ch <= 'Z'   ? ch - 'A'
                    : ch >= 'a' && ch <= 'z' ? ch - 'a' + 26
                    : ch >= '0' && ch <= '9' ? ch - '0' + 52
                    : ch == '+'              ? 62
                    : ch == '/'              ? 63
                                             : -1;
            if (ch == '=') break;
            if (v < 0) fail(doc, place + "/uri", "not base64");
            bits = (bits << 6) | unsigned(v);
            count += 6;
            if (count >= 8) {
                count -= 8;
                out.push_back(static_cast<unsigned char>((bits >> count) & 0xFF));
            }
        }
        return out;
    }
    const std::filesystem::path file = doc.path.parent_path() / uri;
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) fail(doc, place + "/uri", "cannot read " + file.string() + ": " + ec.message());
    if (size > kMaxGltfBufferBytes)
        fail(doc, place + "/uri", file.string() + " is over the size limit");
    std::vector<unsigned char> out(size);
    std::ifstream in(file, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(out.data()), std::streamsize(size)))
        fail(doc, place + "/uri", "cannot read " + file.string());
    return out;
}

}  // namespace articula::character
