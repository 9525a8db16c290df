#include "articula/character/character_export.hpp"

#include <meshoptimizer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <map>
#include <set>

#include "articula/io/atomic_file.hpp"

namespace articula::character {
namespace {

using nlohmann::json;

[[noreturn]] void refuse(const std::string& what) {
    throw CharacterError(what);
}

std::string lowerExtension(const std::filesystem::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

void checkFamily(const GltfDocument& doc, const std::filesystem::path& out) {
    const std::string in = lowerExtension(doc.path), to = lowerExtension(out);
    if (to != ".glb" && to != ".gltf" && to != ".vrm")
        refuse("cannot write " + out.string() + ": the output must be .glb, .gltf or .vrm");
    if ((in == ".vrm") != (to == ".vrm"))
        refuse("cannot write " + out.string() + ": the output keeps the input's format family (" +
               (in == ".vrm" ? std::string(".vrm in, .vrm out")
                             : std::string(".glb / .gltf in, .glb or .gltf out")) +
               ")");
}

json& arrayAt(json& root, const char* name) {
    if (!root.contains(name) || !root[name].is_array()) root[name] = json::array();
    return root[name];
}

// A top-level array to read, never created (an empty array is not valid glTF).
const json& arrayOf(const json& root, const char* name) {
    static const json empty = json::array();
    auto it = root.find(name);
    return it != root.end() && it->is_array() ? *it : empty;
}

// The one output buffer, built from the bytes every buffer view uses.
class BufferBuilder {
  public:
    std::size_t append(const void* data, std::size_t bytes) {
        bytes_.resize((bytes_.size() + 3) / 4 * 4, 0);
        const std::size_t at = bytes_.size();
        const auto* p = static_cast<const unsigned char*>(data);
        bytes_.insert(bytes_.end(), p, p + bytes);
        return at;
    }
    std::vector<unsigned char>& bytes() { return bytes_; }

  private:
    std::vector<unsigned char> bytes_;
};

// A VEC3 float accessor of `deltas` with min / max; all zeros: no buffer view.
int addVec3Accessor(json& root, BufferBuilder& buffer, const std::vector<glm::vec3>& values) {
    json& accessors = arrayAt(root, "accessors");
    json a = {{"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT},
              {"count", values.size()},
              {"type", "VEC3"}};
    glm::vec3 lo(0.0f), hi(0.0f);
    const bool any = std::any_of(values.begin(), values.end(),
                                 [](const glm::vec3& v) { return v != glm::vec3(0.0f); });
    if (any) {
        lo = hi = values.front();
        for (const glm::vec3& v : values) {
            lo = glm::min(lo, v);
            hi = glm::max(hi, v);
        }
        json& views = arrayAt(root, "bufferViews");
        const std::size_t at = buffer.append(values.data(), values.size() * sizeof(glm::vec3));
        views.push_back({{"buffer", 0},
                         {"byteOffset", at},
                         {"byteLength", values.size() * sizeof(glm::vec3)},
                         {"target", TINYGLTF_TARGET_ARRAY_BUFFER}});
        a["bufferView"] = views.size() - 1;
    }
    a["min"] = {lo.x, lo.y, lo.z};
    a["max"] = {hi.x, hi.y, hi.z};
    accessors.push_back(std::move(a));
    return int(accessors.size()) - 1;
}

int addZeroAccessor(json& root, std::size_t count, const std::string& type) {
    json& accessors = arrayAt(root, "accessors");
    json a = {{"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT}, {"count", count}, {"type", type}};
    if (type == "VEC3") {
        a["min"] = {0.0, 0.0, 0.0};
        a["max"] = {0.0, 0.0, 0.0};
    }
    accessors.push_back(std::move(a));
    return int(accessors.size()) - 1;
}

int addFloatAccessor(json& root, BufferBuilder& buffer, const std::vector<float>& values,
                     const char* type, bool bounds) {
    json& views = arrayAt(root, "bufferViews");
    const std::size_t at = buffer.append(values.data(), values.size() * sizeof(float));
    views.push_back(
        {{"buffer", 0}, {"byteOffset", at}, {"byteLength", values.size() * sizeof(float)}});
    json a = {{"bufferView", views.size() - 1},
              {"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT},
              {"count", values.size() / (std::string(type) == "SCALAR" ? 1 : 3)},
              {"type", type}};
    if (bounds && !values.empty()) {
        const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
        a["min"] = {*lo};
        a["max"] = {*hi};
    }
    json& accessors = arrayAt(root, "accessors");
    accessors.push_back(std::move(a));
    return int(accessors.size()) - 1;
}

std::size_t targetCount(const json& mesh) {
    std::size_t n = 0;
    for (const json& prim : mesh["primitives"])
        if (prim.contains("targets")) n = std::max(n, prim["targets"].size());
    return n;
}

// The mesh's target names, one per target ("morph_N" for unnamed ones).
std::vector<std::string> targetNames(const json& mesh) {
    std::vector<std::string> names;
    if (mesh.contains("extras") && mesh["extras"].is_object() &&
        mesh["extras"].contains("targetNames") && mesh["extras"]["targetNames"].is_array())
        for (const json& n : mesh["extras"]["targetNames"])
            names.push_back(n.is_string() ? n.get<std::string>() : "");
    const std::size_t count = targetCount(mesh);
    names.resize(std::max(names.size(), count));
    names.resize(count);
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i].empty()) names[i] = "morph_" + std::to_string(i);
    return names;
}

std::string meshLabel(const json& root, int mesh) {
    std::string label = "mesh " + std::to_string(mesh);
    const json& m = root["meshes"][std::size_t(mesh)];
    if (m.contains("name") && m["name"].is_string())
        label += " \"" + m["name"].get<std::string>() + "\"";
    return label;
}

// The positions' vertex count of a primitive.
std::size_t vertexCount(const GltfDocument& doc, int mesh, int primitive) {
    const tinygltf::Primitive& p =
        doc.model.meshes[std::size_t(mesh)].primitives[std::size_t(primitive)];
    return doc.model.accessors[std::size_t(p.attributes.at("POSITION"))].count;
}

void checkTargets(const GltfDocument& doc, const MorphTargets& targets) {
    std::set<std::string> names;
    for (const std::string& n : targets.names) {
        if (n.empty()) refuse("a morph target has an empty name");
        if (!names.insert(n).second) refuse("two morph targets are both named \"" + n + "\"");
    }
    std::set<std::pair<int, int>> seen;
    for (const PrimitiveTargets& p : targets.primitives) {
        const std::string where =
            "mesh " + std::to_string(p.mesh) + " primitive " + std::to_string(p.primitive);
        if (p.mesh < 0 || std::size_t(p.mesh) >= doc.model.meshes.size() || p.primitive < 0 ||
            std::size_t(p.primitive) >= doc.model.meshes[std::size_t(p.mesh)].primitives.size())
            refuse(doc.path.string() + ": has no " + where);
        if (!seen.insert({p.mesh, p.primitive}).second)
            refuse("targets for " + where + " are given twice");
        if (!doc.model.meshes[std::size_t(p.mesh)]
                 .primitives[std::size_t(p.primitive)]
                 .attributes.count("POSITION"))
            refuse(doc.path.string() + ": " + where + " has no POSITION");
        if (p.deltas.size() != targets.names.size())
            refuse(where + ": " + std::to_string(p.deltas.size()) + " targets of deltas for " +
                   std::to_string(targets.names.size()) + " names");
        const std::size_t vertices = vertexCount(doc, p.mesh, p.primitive);
        for (std::size_t t = 0; t < p.deltas.size(); ++t) {
            if (p.deltas[t].size() != vertices)
                refuse(where + ": target \"" + targets.names[t] + "\" has " +
                       std::to_string(p.deltas[t].size()) + " deltas, POSITION has " +
                       std::to_string(vertices) + " vertices");
            for (const glm::vec3& d : p.deltas[t])
                if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z))
                    refuse(where + ": target \"" + targets.names[t] + "\" has a non-finite delta");
        }
    }
}

void checkAnimation(const WeightAnimation& a, std::size_t targets) {
    if (a.interpolation != "LINEAR" && a.interpolation != "STEP" &&
        a.interpolation != "CUBICSPLINE")
        refuse("animation \"" + a.name + "\": interpolation must be LINEAR, STEP or CUBICSPLINE");
    if (a.times.empty()) refuse("animation \"" + a.name + "\" has no keys");
    for (std::size_t i = 0; i < a.times.size(); ++i)
        if (!std::isfinite(a.times[i]) || a.times[i] < 0.0f ||
            (i && !(a.times[i] > a.times[i - 1])))
            refuse("animation \"" + a.name + "\": key times must be finite, >= 0 and increasing");
    const std::size_t per = targets * (a.interpolation == "CUBICSPLINE" ? 3 : 1);
    if (a.weights.size() != a.times.size() * per)
        refuse("animation \"" + a.name + "\": " + std::to_string(a.weights.size()) +
               " weights for " + std::to_string(a.times.size()) + " keys of " +
               std::to_string(targets) + " targets");
    for (float w : a.weights)
        if (!std::isfinite(w)) refuse("animation \"" + a.name + "\" has a non-finite weight");
}

// Every buffer view's bytes copied into the one output buffer (views of the same buffer keep
// their relative layout only through their own offsets; unused bytes are dropped).
void repackBuffers(json& root, const GltfDocument& doc, BufferBuilder& buffer) {
    json& views = arrayAt(root, "bufferViews");
    for (json& view : views) {
        const std::size_t b = view["buffer"].get<std::size_t>();
        const std::size_t offset = view.value("byteOffset", std::size_t(0));
        const std::size_t length = view["byteLength"].get<std::size_t>();
        const auto& data = doc.model.buffers[b].data;
        // A stride-aligned start for vertex data: 4 bytes is what glTF asks of attributes.
        view["buffer"] = 0;
        view["byteOffset"] = buffer.append(data.data() + offset, length);
    }
}

struct MeshEdit {
    std::vector<std::size_t> slots;  // per new target: its index in the mesh's targets
};

const char* const kOculusVrm[5][3] = {
    // VRM 1.0 preset, VRM 0.x preset, the Oculus shape
    {"aa", "a", "aa"}, {"ih", "i", "ih"}, {"ou", "u", "ou"}, {"ee", "e", "E"}, {"oh", "o", "oh"},
};

std::string vrmTargetFor(const std::vector<std::string>& names, const char* shape) {
    static const std::map<std::string, std::pair<std::string, std::string>> byShape = {
        {"aa", {"viseme_aa", "vrc.v_aa"}},
        {"ih", {"viseme_I", "vrc.v_ih"}},
        {"ou", {"viseme_U", "vrc.v_ou"}},
        {"E", {"viseme_E", "vrc.v_e"}},
        {"oh", {"viseme_O", "vrc.v_oh"}}};
    const auto& [oculus, vrchat] = byShape.at(shape);
    for (const std::string& n : names)
        if (n == oculus) return n;
    for (const std::string& n : names)
        if (n == vrchat) return n;
    return "";
}

void bindVrm(json& root, const MorphTargets& targets, const std::map<int, MeshEdit>& edits,
             CharacterExportSummary& summary) {
    if (!root.contains("extensions") || !root["extensions"].is_object()) return;
    json& ext = root["extensions"];
    const bool vrm1 = ext.contains("VRMC_vrm") && ext["VRMC_vrm"].is_object();
    const bool vrm0 = ext.contains("VRM") && ext["VRM"].is_object();
    if (!vrm1 && !vrm0) return;
    for (const auto& row : kOculusVrm) {
        const std::string name = vrmTargetFor(targets.names, row[2]);
        if (name.empty()) continue;
        const std::size_t t = std::size_t(
            std::find(targets.names.begin(), targets.names.end(), name) - targets.names.begin());
        if (vrm1) {
            json binds = json::array();
            const json& nodes = arrayOf(root, "nodes");
            for (std::size_t n = 0; n < nodes.size(); ++n) {
                if (!nodes[n].contains("mesh")) continue;
                auto edit = edits.find(nodes[n]["mesh"].get<int>());
                if (edit == edits.end()) continue;
                binds.push_back({{"node", n}, {"index", edit->second.slots[t]}, {"weight", 1.0}});
            }
            json& preset = ext["VRMC_vrm"]["expressions"]["preset"][row[0]];
            if (!preset.is_object()) preset = json::object();
            preset["morphTargetBinds"] = std::move(binds);
        } else {
            json binds = json::array();
            for (const auto& [mesh, edit] : edits)
                binds.push_back({{"mesh", mesh}, {"index", edit.slots[t]}, {"weight", 100}});
            json& groups = ext["VRM"]["blendShapeMaster"]["blendShapeGroups"];
            if (!groups.is_array()) groups = json::array();
            json* group = nullptr;
            for (json& g : groups)
                if (g.is_object() && g.value("presetName", std::string()) == row[1]) group = &g;
            if (!group) {
                groups.push_back({{"name", std::string(1, char(std::toupper(row[1][0])))},
                                  {"presetName", row[1]},
                                  {"materialValues", json::array()},
                                  {"isBinary", false}});
                group = &groups.back();
            }
            (*group)["binds"] = std::move(binds);
        }
        summary.vrmExpressions.push_back(std::string(vrm1 ? row[0] : row[1]) + " -> " + name);
    }
}

// The file's own animations of the edited meshes' weights: each output had one value per old
// target a key (x3 for CUBICSPLINE); it gets one per target now, the new ones 0.
void widenWeightAnimations(json& root, const GltfDocument& doc, BufferBuilder& buffer,
                           const std::map<int, std::size_t>& oldCounts) {
    if (!root.contains("animations") || !root["animations"].is_array()) return;
    json& animations = root["animations"];
    const json& nodes = arrayOf(root, "nodes");
    for (std::size_t a = 0; a < animations.size(); ++a) {
        json& anim = animations[a];
        if (!anim.contains("channels") || !anim.contains("samplers")) continue;
        std::map<std::size_t, int> samplerMesh;  // sampler -> the edited mesh its channel drives
        for (const json& channel : anim["channels"]) {
            const json& target = channel.value("target", json::object());
            if (target.value("path", std::string()) != "weights" || !target.contains("node"))
                continue;
            const std::size_t node = target["node"].get<std::size_t>();
            if (node >= nodes.size() || !nodes[node].contains("mesh")) continue;
            const int mesh = nodes[node]["mesh"].get<int>();
            if (oldCounts.count(mesh)) samplerMesh[channel["sampler"].get<std::size_t>()] = mesh;
        }
        for (const auto& [sampler, mesh] : samplerMesh) {
            json& s = anim["samplers"][sampler];
            const std::size_t before = oldCounts.at(mesh);
            const std::size_t now = targetCount(root["meshes"][std::size_t(mesh)]);
            if (before == 0 || now == before) continue;
            const std::vector<float> old = readScalarAccessor(doc, s["output"].get<int>());
            if (old.size() % before != 0)
                refuse(doc.path.string() + ": /animations/" + std::to_string(a) + "/samplers/" +
                       std::to_string(sampler) + ": the output's " + std::to_string(old.size()) +
                       " weights are not a whole number of keys of " + std::to_string(before) +
                       " targets");
            std::vector<float> wide(old.size() / before * now, 0.0f);
            for (std::size_t group = 0; group < old.size() / before; ++group)
                std::copy_n(old.begin() + std::ptrdiff_t(group * before), before,
                            wide.begin() + std::ptrdiff_t(group * now));
            s["output"] = addFloatAccessor(root, buffer, wide, "SCALAR", false);
        }
    }
}

void addAnimation(json& root, BufferBuilder& buffer, const WeightAnimation& animation,
                  const MorphTargets& targets, const std::map<int, MeshEdit>& edits,
                  const CharacterExportOptions& options) {
    json& animations = arrayAt(root, "animations");
    for (std::size_t i = 0; i < animations.size(); ++i)
        if (animations[i].value("name", std::string()) == animation.name) {
            if (!options.replace)
                refuse("the file already has an animation \"" + animation.name +
                       "\" (/animations/" + std::to_string(i) + "): use --replace to replace it");
            animations.erase(animations.begin() + std::ptrdiff_t(i));
            break;
        }
    const bool cubic = animation.interpolation == "CUBICSPLINE";
    const std::size_t keys = animation.times.size(), per = cubic ? 3 : 1, n = targets.names.size();
    const int input = addFloatAccessor(root, buffer, animation.times, "SCALAR", true);
    json anim = {
        {"name", animation.name}, {"channels", json::array()}, {"samplers", json::array()}};
    const json& nodes = arrayOf(root, "nodes");
    for (const auto& [mesh, edit] : edits) {
        const std::size_t total = targetCount(root["meshes"][std::size_t(mesh)]);
        std::vector<float> out(keys * per * total, 0.0f);
        for (std::size_t k = 0; k < keys; ++k)
            for (std::size_t part = 0; part < per; ++part)
                for (std::size_t t = 0; t < n; ++t)
                    out[(k * per + part) * total + edit.slots[t]] =
                        animation.weights[(k * per + part) * n + t];
        bool used = false;
        std::size_t sampler = anim["samplers"].size();
        for (std::size_t node = 0; node < nodes.size(); ++node) {
            if (!nodes[node].contains("mesh") || nodes[node]["mesh"].get<int>() != mesh) continue;
            if (!used) {
                const int output = addFloatAccessor(root, buffer, out, "SCALAR", false);
                anim["samplers"].push_back({{"input", input},
                                            {"output", output},
                                            {"interpolation", animation.interpolation}});
                used = true;
            }
            anim["channels"].push_back(
                {{"sampler", sampler}, {"target", {{"node", node}, {"path", "weights"}}}});
        }
    }
    if (anim["channels"].empty()) {
        // No node shows a mesh with the targets: nothing to animate; drop the time accessor.
        arrayAt(root, "accessors").erase(arrayAt(root, "accessors").begin() + input);
        return;
    }
    animations.push_back(std::move(anim));
}

// The document was read and checked (gltf_document.cpp): its component types are glTF's.
std::size_t componentSize(int componentType) {
    return std::size_t(tinygltf::GetComponentSizeInBytes(std::uint32_t(componentType)));
}

// --compress meshopt: every vertex-attribute buffer view (used only by primitives' attributes
// and morph targets, a byte stride that is a multiple of 4) and every index view (2- or 4-byte
// indices) is re-encoded with meshoptimizer's codecs (ATTRIBUTES, INDICES modes, no filter:
// lossless); the views then live in a fallback buffer without data. Returns the new BIN.
std::vector<unsigned char> compressMeshopt(json& root, std::vector<unsigned char>& bin) {
    std::set<int> attributeAccessors, indexAccessors;
    for (const json& mesh : arrayOf(root, "meshes"))
        for (const json& prim : mesh["primitives"]) {
            for (auto& [name, acc] : prim["attributes"].items())
                attributeAccessors.insert(acc.get<int>());
            if (prim.contains("targets"))
                for (const json& t : prim["targets"])
                    for (auto& [name, acc] : t.items()) attributeAccessors.insert(acc.get<int>());
            if (prim.contains("indices")) indexAccessors.insert(prim["indices"].get<int>());
        }
    json& views = root["bufferViews"];
    json& accessors = root["accessors"];
    // Per view: its accessors, and whether anything else (an image, a sparse part) uses it.
    std::vector<std::vector<int>> users(views.size());
    std::vector<bool> other(views.size(), false);
    for (std::size_t a = 0; a < accessors.size(); ++a) {
        const json& acc = accessors[a];
        if (acc.contains("bufferView"))
            users[acc["bufferView"].get<std::size_t>()].push_back(int(a));
        if (acc.contains("sparse")) {
            other[acc["sparse"]["indices"]["bufferView"].get<std::size_t>()] = true;
            other[acc["sparse"]["values"]["bufferView"].get<std::size_t>()] = true;
            if (acc.contains("bufferView")) other[acc["bufferView"].get<std::size_t>()] = true;
        }
    }
    for (const json& image : arrayOf(root, "images"))
        if (image.contains("bufferView")) other[image["bufferView"].get<std::size_t>()] = true;

    std::vector<unsigned char> out, encoded;
    std::size_t fallback = 0;
    auto append = [&](const unsigned char* data, std::size_t bytes) {
        out.resize((out.size() + 3) / 4 * 4, 0);
        const std::size_t at = out.size();
        out.insert(out.end(), data, data + bytes);
        return at;
    };
    for (std::size_t v = 0; v < views.size(); ++v) {
        json& view = views[v];
        const std::size_t offset = view.value("byteOffset", std::size_t(0));
        const std::size_t length = view["byteLength"].get<std::size_t>();
        const unsigned char* data = bin.data() + offset;
        bool attributes = !users[v].empty() && !other[v], indices = attributes;
        for (int a : users[v]) {
            attributes = attributes && attributeAccessors.count(a) && !indexAccessors.count(a);
            indices = indices && indexAccessors.count(a) && !attributeAccessors.count(a);
        }
        std::size_t stride = view.value("byteStride", std::size_t(0));
        if (attributes && stride == 0 && users[v].size() == 1) {
            const json& acc = accessors[std::size_t(users[v][0])];
            stride =
                componentSize(acc["componentType"].get<int>()) *
                std::map<std::string, std::size_t>{{"SCALAR", 1},
                                                   {"VEC2", 2},
                                                   {"VEC3", 3},
                                                   {"VEC4", 4}}[acc["type"].get<std::string>()];
        }
        if (indices)
            stride = componentSize(accessors[std::size_t(users[v][0])]["componentType"].get<int>());
        for (int a : users[v])
            if (indices &&
                componentSize(accessors[std::size_t(a)]["componentType"].get<int>()) != stride)
                indices = false;
        const bool fits = stride >= 4 ? stride % 4 == 0 && stride <= 256 : (indices && stride == 2);
        if (!(attributes || indices) || !fits || length == 0 || length % stride != 0) {
            view["byteOffset"] = append(data, length);
            view["buffer"] = 0;
            continue;
        }
        const std::size_t count = length / stride;
        if (attributes) {
            encoded.resize(meshopt_encodeVertexBufferBound(count, stride));
            encoded.resize(
                meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), data, count, stride));
        } else {
            std::vector<unsigned int> list(count);
            for (std::size_t i = 0; i < count; ++i) {
                std::uint32_t value = 0;
                std::memcpy(&value, data + i * stride, stride);  // little-endian
                list[i] = value;
            }
            encoded.resize(meshopt_encodeIndexSequenceBound(
                count, count ? *std::max_element(list.begin(), list.end()) + 1 : 0));
            encoded.resize(
                meshopt_encodeIndexSequence(encoded.data(), encoded.size(), list.data(), count));
        }
        const std::size_t at = append(encoded.data(), encoded.size());
        fallback = (fallback + 3) / 4 * 4;
        view["buffer"] = 1;
        view["byteOffset"] = fallback;
        if (attributes) view["byteStride"] = stride;
        view["extensions"]["EXT_meshopt_compression"] = {
            {"buffer", 0},
            {"byteOffset", at},
            {"byteLength", encoded.size()},
            {"byteStride", stride},
            {"count", count},
            {"mode", attributes ? "ATTRIBUTES" : "INDICES"}};
        fallback += length;
    }
    root["buffers"] = json::array({{{"byteLength", out.size()}}});
    if (fallback > 0) {
        root["buffers"].push_back(
            {{"byteLength", fallback},
             {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
        for (const char* list : {"extensionsUsed", "extensionsRequired"}) {
            json& names = root[list];
            if (!names.is_array()) names = json::array();
            if (std::find(names.begin(), names.end(), "EXT_meshopt_compression") == names.end())
                names.push_back("EXT_meshopt_compression");
        }
    }
    return out;
}

std::string glbBytes(const std::string& jsonText, const std::vector<unsigned char>& bin) {
    std::string text = jsonText;
    while (text.size() % 4) text.push_back(' ');
    const std::size_t binPadded = (bin.size() + 3) / 4 * 4;
    const std::size_t total = 12 + 8 + text.size() + (bin.empty() ? 0 : 8 + binPadded);
    if (total > 0xFFFFFFFFu)
        refuse("the export would be " + std::to_string(total) + " bytes, over GLB's 4 GiB");
    std::string out;
    out.reserve(total);
    auto put32 = [&](std::uint32_t v) {
        for (int k = 0; k < 4; ++k) out.push_back(char((v >> (8 * k)) & 0xFF));
    };
    out += "glTF";
    put32(2);
    put32(std::uint32_t(total));
    put32(std::uint32_t(text.size()));
    put32(0x4E4F534Au);
    out += text;
    if (!bin.empty()) {
        put32(std::uint32_t(binPadded));
        put32(0x004E4942u);
        out.append(reinterpret_cast<const char*>(bin.data()), bin.size());
        out.append(binPadded - bin.size(), '\0');
    }
    return out;
}

std::string base64(const std::vector<unsigned char>& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const unsigned v = unsigned(bytes[i]) << 16 | unsigned(bytes[i + 1]) << 8 | bytes[i + 2];
        for (int k = 3; k >= 0; --k) out.push_back(digits[(v >> (6 * k)) & 63]);
    }
    if (i + 1 == bytes.size()) {
        const unsigned v = unsigned(bytes[i]) << 16;
        out += {digits[(v >> 18) & 63], digits[(v >> 12) & 63], '=', '='};
    } else if (i + 2 == bytes.size()) {
        const unsigned v = unsigned(bytes[i]) << 16 | unsigned(bytes[i + 1]) << 8;
        out += {digits[(v >> 18) & 63], digits[(v >> 12) & 63], digits[(v >> 6) & 63], '='};
    }
    return out;
}

}  // namespace

std::string firstClashingTarget(const GltfDocument& doc, const MorphTargets& targets) {
    std::set<int> meshes;
    for (const PrimitiveTargets& p : targets.primitives) meshes.insert(p.mesh);
    for (int m : meshes) {
        if (m < 0 || !doc.json.contains("meshes") || std::size_t(m) >= doc.json["meshes"].size())
            continue;
        for (const std::string& name : targetNames(doc.json["meshes"][std::size_t(m)]))
            if (std::find(targets.names.begin(), targets.names.end(), name) != targets.names.end())
                return "\"" + name + "\" (" + meshLabel(doc.json, m) + ")";
    }
    return "";
}

static CharacterExportSummary writeExport(const GltfDocument& doc, const MorphTargets& targets,
                                          const std::optional<WeightAnimation>& animation,
                                          const CharacterExportOptions& options,
                                          const std::filesystem::path& out) {
    checkFamily(doc, out);
    checkTargets(doc, targets);
    if (animation) checkAnimation(*animation, targets.names.size());
    if (!options.replace) {
        const std::string clash = firstClashingTarget(doc, targets);
        if (!clash.empty())
            refuse(doc.path.string() + " already has a morph target " + clash +
                   ": use --replace to replace it");
    }
    CharacterExportSummary summary;
    summary.writtenPlain = doc.decoded;
    json root = doc.json;
    BufferBuilder buffer;
    repackBuffers(root, doc, buffer);

    // Per mesh, where each new target goes: an existing slot of the same name (--replace) or
    // a new one at the end.
    std::map<int, MeshEdit> edits;
    std::map<int, std::size_t> oldCounts;  // each edited mesh's target count before
    for (const PrimitiveTargets& p : targets.primitives) {
        edits[p.mesh];
        oldCounts[p.mesh] = targetCount(root["meshes"][std::size_t(p.mesh)]);
    }
    for (auto& [m, edit] : edits) {
        json& mesh = root["meshes"][std::size_t(m)];
        std::vector<std::string> names = targetNames(mesh);
        const std::size_t before = names.size();
        for (const std::string& name : targets.names) {
            auto it = std::find(names.begin(), names.end(), name);
            if (it != names.end()) {
                edit.slots.push_back(std::size_t(it - names.begin()));
                ++summary.replaced;
            } else {
                edit.slots.push_back(names.size());
                names.push_back(name);
            }
        }
        if (!mesh.contains("extras") || !mesh["extras"].is_object())
            mesh["extras"] = json::object();
        mesh["extras"]["targetNames"] = names;
        // Default weights: the file's, extended with 0 (a mesh without them gets all 0).
        std::vector<double> weights(names.size(), 0.0);
        if (mesh.contains("weights") && mesh["weights"].is_array())
            for (std::size_t i = 0; i < mesh["weights"].size() && i < before; ++i)
                weights[i] = mesh["weights"][i].get<double>();
        if (mesh.contains("weights") || before) mesh["weights"] = weights;
        if (root.contains("nodes") && root["nodes"].is_array())
            for (json& node : root["nodes"])
                if (node.contains("mesh") && node["mesh"].get<int>() == m &&
                    node.contains("weights")) {
                    std::vector<double> w(names.size(), 0.0);
                    for (std::size_t i = 0; i < node["weights"].size() && i < before; ++i)
                        w[i] = node["weights"][i].get<double>();
                    node["weights"] = w;
                }
        // Every primitive gets the new slots: zeros where it has no deltas of its own.
        for (std::size_t pi = 0; pi < mesh["primitives"].size(); ++pi) {
            json& prim = mesh["primitives"][pi];
            if (!prim.contains("targets")) prim["targets"] = json::array();
            json& list = prim["targets"];
            const std::size_t count = vertexCount(doc, m, int(pi));
            std::set<std::string> extra;  // attributes the earlier targets carry besides POSITION
            for (const json& t : list)
                for (auto& [attr, value] : t.items())
                    if (attr != "POSITION") extra.insert(attr);
            const PrimitiveTargets* own = nullptr;
            for (const PrimitiveTargets& p : targets.primitives)
                if (p.mesh == m && p.primitive == int(pi)) own = &p;
            int zero = -1;
            auto zeroAccessor = [&] {
                if (zero < 0) zero = addZeroAccessor(root, count, "VEC3");
                return zero;
            };
            std::map<std::string, int> zeroExtra;
            while (list.size() < names.size()) list.push_back(json::object());
            for (std::size_t t = 0; t < targets.names.size(); ++t) {
                json target = json::object();
                target["POSITION"] =
                    own ? addVec3Accessor(root, buffer, own->deltas[t]) : zeroAccessor();
                for (const std::string& attr : extra) {
                    if (!zeroExtra.count(attr))
                        zeroExtra[attr] = addZeroAccessor(
                            root, count, "VEC3")  // NORMAL and TANGENT deltas are both VEC3
                            ;
                    target[attr] = zeroExtra[attr];
                }
                list[edit.slots[t]] = std::move(target);
            }
            // Slots that were new but filled by no target cannot occur; empty slots of
            // unnamed earlier targets keep theirs.
            for (json& t : list)
                if (t.empty()) t["POSITION"] = zeroAccessor();
        }
        for (const PrimitiveTargets& p : targets.primitives)
            if (p.mesh == m)
                summary.primitives.push_back(
                    meshLabel(root, m) + " primitive " + std::to_string(p.primitive) + ": " +
                    std::to_string(vertexCount(doc, m, p.primitive)) + " vertices");
    }
    widenWeightAnimations(root, doc, buffer, oldCounts);
    summary.targets = targets.names.size();
    if (!options.replace) summary.replaced = 0;
    if (animation) {
        addAnimation(root, buffer, *animation, targets, edits, options);
        summary.keys = animation->times.size();
    }
    bindVrm(root, targets, edits, summary);

    // The one buffer (and with --compress meshopt, the fallback buffer of the encoded views).
    if (options.compress == GltfCompression::Meshopt) {
        buffer.bytes() = compressMeshopt(root, buffer.bytes());
        summary.recompressed = "EXT_meshopt_compression";
        summary.writtenPlain.clear();
    } else {
        json& buffers = root["buffers"];
        buffers = json::array();
        if (!buffer.bytes().empty())
            buffers.push_back({{"byteLength", buffer.bytes().size()}});
        else
            root.erase("buffers");
    }

    std::string bytes;
    if (lowerExtension(out) == ".gltf") {
        if (!buffer.bytes().empty())
            root["buffers"][0]["uri"] =
                "data:application/octet-stream;base64," + base64(buffer.bytes());
        bytes = root.dump(1);
    } else {
        bytes = glbBytes(root.dump(), buffer.bytes());
    }
    writeFileAtomically(out.string(), bytes);
    summary.bytes = bytes.size();
    return summary;
}

CharacterExportSummary writeCharacterGltf(const GltfDocument& doc, const MorphTargets& targets,
                                          const std::optional<WeightAnimation>& animation,
                                          const CharacterExportOptions& options,
                                          const std::filesystem::path& out) {
    try {
        return writeExport(doc, targets, animation, options, out);
    } catch (const nlohmann::json::exception& e) {
        // A value of a type the reader's checks do not cover (a node's "mesh" a string, ...).
        refuse(doc.path.string() + ": document: a value of the wrong type: " + e.what());
    }
}

GltfDocument gltfDocumentFromMesh(const CharacterMesh& mesh) {
    GltfDocument doc;
    doc.path = mesh.path;
    doc.binary = true;
    json root = {
        {"asset", {{"version", "2.0"}, {"generator", "articula (from " + mesh.path + ")"}}}};
    std::map<int, std::vector<const CharacterPrimitive*>> byMesh;
    for (const CharacterPrimitive& p : mesh.primitives) byMesh[p.mesh].push_back(&p);
    int expected = 0;
    for (auto& [m, prims] : byMesh) {
        if (m != expected++) refuse(mesh.path + ": mesh indices are not 0, 1, 2, ...");
        std::sort(prims.begin(), prims.end(),
                  [](auto* a, auto* b) { return a->primitive < b->primitive; });
        for (std::size_t i = 0; i < prims.size(); ++i)
            if (prims[i]->primitive != int(i))
                refuse(mesh.path + ": primitive indices are not 0, 1, 2, ...");
    }
    tinygltf::Buffer buffer;
    json meshes = json::array(), nodes = json::array(), accessors = json::array(),
         views = json::array();
    auto append = [&](const void* data, std::size_t bytes, int target) {
        buffer.data.resize((buffer.data.size() + 3) / 4 * 4, 0);
        const std::size_t at = buffer.data.size();
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.data.insert(buffer.data.end(), p, p + bytes);
        views.push_back(
            {{"buffer", 0}, {"byteOffset", at}, {"byteLength", bytes}, {"target", target}});
        return views.size() - 1;
    };
    for (auto& [m, prims] : byMesh) {
        json primitives = json::array();
        std::string name;
        for (const CharacterPrimitive* p : prims) {
            if (p->positions.empty() || p->triangles.empty())
                refuse(mesh.path + ": mesh " + std::to_string(m) + " has no triangles");
            glm::vec3 lo = p->positions[0], hi = p->positions[0];
            for (const glm::vec3& v : p->positions) {
                lo = glm::min(lo, v);
                hi = glm::max(hi, v);
            }
            const std::size_t pv =
                append(p->positions.data(), p->positions.size() * sizeof(glm::vec3),
                       TINYGLTF_TARGET_ARRAY_BUFFER);
            accessors.push_back({{"bufferView", pv},
                                 {"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT},
                                 {"count", p->positions.size()},
                                 {"type", "VEC3"},
                                 {"min", {lo.x, lo.y, lo.z}},
                                 {"max", {hi.x, hi.y, hi.z}}});
            const std::size_t position = accessors.size() - 1;
            const std::size_t iv =
                append(p->triangles.data(), p->triangles.size() * sizeof(std::uint32_t),
                       TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
            accessors.push_back({{"bufferView", iv},
                                 {"componentType", TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                 {"count", p->triangles.size()},
                                 {"type", "SCALAR"}});
            json prim = {{"attributes", {{"POSITION", position}}},
                         {"indices", accessors.size() - 1}};
            // Smooth normals (area-weighted over the triangles), so viewers do not shade it flat.
            std::vector<glm::vec3> normals(p->positions.size(), glm::vec3(0.0f));
            for (std::size_t i = 0; i + 2 < p->triangles.size(); i += 3) {
                const glm::vec3 a = p->positions[p->triangles[i]],
                                b = p->positions[p->triangles[i + 1]],
                                c = p->positions[p->triangles[i + 2]];
                const glm::vec3 n = glm::cross(b - a, c - a);
                for (int k = 0; k < 3; ++k) normals[p->triangles[i + std::size_t(k)]] += n;
            }
            for (glm::vec3& n : normals) {
                const float length = glm::length(n);
                n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
            }
            const std::size_t nv = append(normals.data(), normals.size() * sizeof(glm::vec3),
                                          TINYGLTF_TARGET_ARRAY_BUFFER);
            accessors.push_back({{"bufferView", nv},
                                 {"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT},
                                 {"count", normals.size()},
                                 {"type", "VEC3"}});
            prim["attributes"]["NORMAL"] = accessors.size() - 1;
            if (p->uv.size() == p->positions.size()) {
                // glTF's t runs down the image, OBJ's v up it.
                std::vector<glm::vec2> uv = p->uv;
                for (glm::vec2& t : uv) t.y = 1.0f - t.y;
                const std::size_t tv =
                    append(uv.data(), uv.size() * sizeof(glm::vec2), TINYGLTF_TARGET_ARRAY_BUFFER);
                accessors.push_back({{"bufferView", tv},
                                     {"componentType", TINYGLTF_COMPONENT_TYPE_FLOAT},
                                     {"count", uv.size()},
                                     {"type", "VEC2"}});
                prim["attributes"]["TEXCOORD_0"] = accessors.size() - 1;
            }
            if (!p->material.empty()) prim["extras"] = {{"material", p->material}};
            primitives.push_back(std::move(prim));
            if (name.empty()) name = p->name;
        }
        json out = {{"primitives", std::move(primitives)}};
        if (!name.empty()) out["name"] = name;
        meshes.push_back(std::move(out));
        json node = {{"mesh", m}};
        if (!name.empty()) node["name"] = name;
        nodes.push_back(std::move(node));
    }
    json sceneNodes = json::array();
    for (std::size_t i = 0; i < nodes.size(); ++i) sceneNodes.push_back(i);
    root["scene"] = 0;
    root["scenes"] = {{{"nodes", sceneNodes}}};
    root["nodes"] = std::move(nodes);
    root["meshes"] = std::move(meshes);
    root["accessors"] = std::move(accessors);
    root["bufferViews"] = std::move(views);
    root["buffers"] = {{{"byteLength", buffer.data.size()}}};
    // The model the rest of the code reads, from the same JSON (the buffer is in memory).
    std::string err, warn;
    tinygltf::TinyGLTF loader;
    json forTinygltf = root;
    forTinygltf["buffers"][0]["uri"] =
        "data:application/octet-stream;base64," + base64(buffer.data);
    const std::string text = forTinygltf.dump();
    if (!loader.LoadASCIIFromString(&doc.model, &err, &warn, text.c_str(), unsigned(text.size()),
                                    ""))
        refuse(mesh.path + ": the glTF made from it does not load: " + err);
    doc.model.buffers[0].uri.clear();
    doc.json = std::move(root);
    return doc;
}

}  // namespace articula::character
