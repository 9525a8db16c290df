#include "articula/exchange/gltf_export.hpp"

#include <stb_image_write.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <set>

#include "articula/exchange/seamed_mesh.hpp"
#include "articula/head/head_material.hpp"
#include "articula/head/muscle_field.hpp"

namespace articula {
namespace {

// The albedo texture over (u, v): texel (a, b) is the colour at u = a/W, v = b/(H-1), row 0
// at v = 0 (glTF's t = 0 is the image's first row, so UV = (u, v) needs no flip).
constexpr int kTextureWidth = 2048;
constexpr int kTextureHeight = 1024;

struct Plan {
    GltfExportSummary summary;
    std::vector<int> targetPoses;    // one pose per target (not baked)
    std::vector<double> frameTimes;  // one time per target (baked)
    std::vector<double> keyTimes;
    std::vector<float> weights;  // per key: targets values (x3 for CUBICSPLINE: in, value, out)
};

void checkOptions(const GltfExportOptions& o) {
    if (!(std::isfinite(o.fps) && o.fps >= 1.0 && o.fps <= 1000.0))
        throw std::invalid_argument("glTF export: fps must be a finite number in [1, 1000]");
}

// Strictly increasing as stored (float): keys closer than a float step are merged.
void pushTime(std::vector<double>& times, double t) {
    if (times.empty() || float(t) > float(times.back())) times.push_back(t);
}

std::vector<double> boundaryTimes(const Timeline& timeline) {
    std::vector<double> times;
    for (const TimedSound& s : timeline.sounds()) pushTime(times, s.start);
    pushTime(times, timeline.duration());
    return times;
}

std::vector<double> frameTimes(const Timeline& timeline, double fps) {
    std::vector<double> times;
    const std::size_t n = frameCount(timeline.duration(), fps);
    if (n > kMaxGltfWeightValues)
        throw std::length_error("glTF export: " + std::to_string(n) + " frames, more than " +
                                std::to_string(kMaxGltfWeightValues));
    for (std::size_t k = 0; k < n; ++k) pushTime(times, frameTime(k, fps));
    pushTime(times, timeline.duration());  // the animation spans the whole phrase
    return times;
}

// The key times of the timeline's weights and their glTF interpolation, by blend mode.
std::string chooseKeys(const Timeline& timeline, double fps, std::vector<double>& keyTimes) {
    switch (timeline.blend()) {
        case BlendMode::Linear:  // piecewise linear between sound boundaries: exact
            keyTimes = boundaryTimes(timeline);
            return "LINEAR";
        case BlendMode::Hold:  // constant within a sound
            keyTimes = boundaryTimes(timeline);
            return "STEP";
        case BlendMode::Eased:  // smoothstep is the cubic Hermite with zero tangents: exact
            keyTimes = boundaryTimes(timeline);
            return "CUBICSPLINE";
        case BlendMode::Dominance:  // no closed form: sampled at fps
            keyTimes = frameTimes(timeline, fps);
            return "LINEAR";
    }
    keyTimes = frameTimes(timeline, fps);
    return "LINEAR";
}

Plan makePlan(const PoseLibrary& library, const Timeline& timeline, const GltfExportOptions& o) {
    checkOptions(o);
    const SeamedMesh probe(library.head.spec, o.su, o.sv);  // validates su, sv
    Plan plan;
    GltfExportSummary& s = plan.summary;
    s.vertices = probe.vertexCount();
    s.triangles = 2 * probe.su() * (probe.sv() - 1);
    std::size_t targets = 0;
    if (o.bake) {
        plan.frameTimes = frameTimes(timeline, o.fps);
        plan.keyTimes = plan.frameTimes;
        s.interpolation = "LINEAR";
        targets = plan.frameTimes.size();
        for (std::size_t k = 0; k < targets; ++k) {
            char name[32];
            std::snprintf(name, sizeof name, "frame_%05zu", k);
            s.targetNames.push_back(name);
        }
    } else {
        s.interpolation = chooseKeys(timeline, o.fps, plan.keyTimes);
        std::set<int> used;
        std::vector<PoseWeight> state;
        for (double t : plan.keyTimes) {
            timeline.stateAt(t, state);
            for (const PoseWeight& w : state)
                if (w.weight != 0.0) used.insert(w.pose);
        }
        for (int p = 0; p < int(library.poses.size()); ++p)
            if (o.allPoses || used.count(p)) plan.targetPoses.push_back(p);
        targets = plan.targetPoses.size();
        for (int p : plan.targetPoses) s.targetNames.push_back(library.poses[p].key);
    }
    if (targets > kMaxGltfTargetVertices / std::size_t(s.vertices))
        throw std::length_error("glTF export: " + std::to_string(targets) + " morph targets of " +
                                std::to_string(s.vertices) + " vertices exceed the limit of " +
                                std::to_string(kMaxGltfTargetVertices) +
                                " target vertices (lower --fps, --su or --sv)");
    const std::size_t perKey = s.interpolation == "CUBICSPLINE" ? 3 * targets : targets;
    if (perKey && plan.keyTimes.size() > kMaxGltfWeightValues / perKey)
        throw std::length_error(
            "glTF export: the animation's " + std::to_string(plan.keyTimes.size() * perKey) +
            " weights exceed the limit of " + std::to_string(kMaxGltfWeightValues));
    s.keyFrames = plan.keyTimes.size();
    s.duration = plan.keyTimes.back();
    return plan;
}

void fillWeights(Plan& plan, const Timeline& timeline) {
    const std::size_t targets = plan.summary.targetNames.size();
    if (targets == 0) return;
    const bool cubic = plan.summary.interpolation == "CUBICSPLINE";
    plan.weights.assign(plan.keyTimes.size() * targets * (cubic ? 3 : 1), 0.0f);
    if (!plan.frameTimes.empty()) {  // baked: frame k is target k at key k
        for (std::size_t k = 0; k < targets; ++k) plan.weights[k * targets + k] = 1.0f;
        return;
    }
    std::map<int, std::size_t> targetOf;
    for (std::size_t k = 0; k < targets; ++k) targetOf[plan.targetPoses[k]] = k;
    std::vector<PoseWeight> state;
    for (std::size_t key = 0; key < plan.keyTimes.size(); ++key) {
        timeline.stateAt(plan.keyTimes[key], state);
        float* values = &plan.weights[(cubic ? 3 * key + 1 : key) * targets];
        for (const PoseWeight& w : state) values[targetOf.at(w.pose)] += float(w.weight);
    }
}

class ModelBuilder {
  public:
    explicit ModelBuilder(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

    int view(const void* data, std::size_t bytes, int target) {
        auto& buffer = model_.buffers[0].data;
        buffer.resize((buffer.size() + 3) / 4 * 4, 0);
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = buffer.size();
        v.byteLength = bytes;
        v.target = target;
        const auto* p = static_cast<const unsigned char*>(data);
        buffer.insert(buffer.end(), p, p + bytes);
        model_.bufferViews.push_back(v);
        return int(model_.bufferViews.size()) - 1;
    }

    // Floats, `components` a element (SCALAR, VEC2, VEC3), with min and max when asked.
    int floats(const std::vector<float>& data, int components, int target, bool bounds) {
        tinygltf::Accessor a;
        a.bufferView = view(data.data(), data.size() * sizeof(float), target);
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.count = data.size() / components;
        a.type = components == 1   ? TINYGLTF_TYPE_SCALAR
                 : components == 2 ? TINYGLTF_TYPE_VEC2
                                   : TINYGLTF_TYPE_VEC3;
        if (bounds) {
            a.minValues.assign(components, HUGE_VAL);
            a.maxValues.assign(components, -HUGE_VAL);
            for (std::size_t k = 0; k < data.size(); ++k) {
                double& lo = a.minValues[k % components];
                double& hi = a.maxValues[k % components];
                lo = std::min(lo, double(data[k]));
                hi = std::max(hi, double(data[k]));
            }
        }
        model_.accessors.push_back(a);
        return int(model_.accessors.size()) - 1;
    }

    int indices(const std::vector<std::uint32_t>& data) {
        tinygltf::Accessor a;
        a.bufferView = view(data.data(), data.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        a.count = data.size();
        a.type = TINYGLTF_TYPE_SCALAR;
        model_.accessors.push_back(a);
        return int(model_.accessors.size()) - 1;
    }

  private:
    tinygltf::Model& model_;
};

// Positions (or normals) of a 6-float-a-vertex array, minus `base` when given.
std::vector<float> attribute(const std::vector<float>& vertices, int offset,
                             const std::vector<float>* base = nullptr) {
    std::vector<float> out;
    out.reserve(vertices.size() / 2);
    for (std::size_t k = 0; k < vertices.size(); k += kFloatsPerVertex)
        for (int c = 0; c < 3; ++c)
            out.push_back(vertices[k + offset + c] - (base ? (*base)[k + offset + c] : 0.0f));
    return out;
}

std::vector<unsigned char> albedoPng(const HeadModel& head) {
    const Tessellator texels(head.spec, kTextureWidth, kTextureHeight);
    const std::vector<float> rgb = headAlbedo(head, texels);
    std::vector<unsigned char> pixels(rgb.size());
    for (std::size_t k = 0; k < rgb.size(); ++k)
        pixels[k] = static_cast<unsigned char>(std::lround(std::clamp(rgb[k], 0.0f, 1.0f) * 255));
    std::vector<unsigned char> png;
    const auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<unsigned char>*>(context);
        out->insert(out->end(), static_cast<unsigned char*>(data),
                    static_cast<unsigned char*>(data) + size);
    };
    if (!stbi_write_png_to_func(append, &png, kTextureWidth, kTextureHeight, 3, pixels.data(),
                                kTextureWidth * 3))
        throw std::runtime_error("glTF export: encoding the albedo texture failed");
    return png;
}

void report(const GltfExportOptions& o, double fraction) {
    if (o.progress && !o.progress(fraction)) throw GltfExportCancelled();
}

}  // namespace

GltfExportSummary planGltf(const PoseLibrary& library, const Timeline& timeline,
                           const GltfExportOptions& options) {
    return makePlan(library, timeline, options).summary;
}

GltfExportSummary writeGltf(std::ostream& out, const PoseLibrary& library, const Timeline& timeline,
                            const GltfExportOptions& o) {
    Plan plan = makePlan(library, timeline, o);
    fillWeights(plan, timeline);
    report(o, 0.0);
    const SeamedMesh mesh(library.head.spec, o.su, o.sv);
    const PoseField field(library);
    const std::vector<float> base = mesh.evaluate(field.net({}));

    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "articula 0.1.0";
    ModelBuilder build(model);

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] =
        build.floats(attribute(base, 0), 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
    primitive.attributes["NORMAL"] =
        build.floats(attribute(base, 3), 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    primitive.attributes["TEXCOORD_0"] =
        build.floats(mesh.uvs(), 2, TINYGLTF_TARGET_ARRAY_BUFFER, false);
    primitive.indices = build.indices(mesh.triangleIndices());
    primitive.material = 0;

    const std::vector<unsigned char> png = albedoPng(library.head);
    tinygltf::Image image;
    image.name = "albedo";
    image.mimeType = "image/png";
    image.bufferView = build.view(png.data(), png.size(), 0);
    model.images.push_back(image);
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    sampler.wrapS = TINYGLTF_TEXTURE_WRAP_REPEAT;  // u goes round the head
    sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    model.samplers.push_back(sampler);
    tinygltf::Texture texture;
    texture.sampler = 0;
    texture.source = 0;
    model.textures.push_back(texture);
    tinygltf::Material material;
    material.name = "articula skin";
    material.pbrMetallicRoughness.baseColorTexture.index = 0;
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.6;
    material.doubleSided = true;  // the mouth's inside shows through open lips
    model.materials.push_back(material);
    report(o, 0.1);

    const std::size_t targets = plan.summary.targetNames.size();
    std::vector<PoseWeight> state;
    std::vector<glm::dvec3> net;
    std::vector<float> vertices;
    for (std::size_t k = 0; k < targets; ++k) {
        if (o.bake)
            timeline.stateAt(plan.frameTimes[k], state);
        else
            state.assign(1, PoseWeight{plan.targetPoses[k], 1.0});
        field.net(state, net);
        mesh.evaluate(net, vertices);
        std::map<std::string, int> target;
        target["POSITION"] =
            build.floats(attribute(vertices, 0, &base), 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
        target["NORMAL"] =
            build.floats(attribute(vertices, 3, &base), 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
        primitive.targets.push_back(std::move(target));
        report(o, 0.1 + 0.8 * double(k + 1) / double(targets));
    }

    tinygltf::Mesh gltfMesh;
    gltfMesh.name = "articula_head";
    gltfMesh.primitives.push_back(std::move(primitive));
    if (targets) {
        // Blender, three.js and Babylon name shape keys from extras.targetNames.
        tinygltf::Value::Array names;
        for (const auto& n : plan.summary.targetNames) names.emplace_back(n);
        tinygltf::Value::Object extras;
        extras["targetNames"] = tinygltf::Value(std::move(names));
        gltfMesh.extras = tinygltf::Value(std::move(extras));
        const std::size_t first = plan.summary.interpolation == "CUBICSPLINE" ? targets : 0;
        gltfMesh.weights.assign(plan.weights.begin() + first,
                                plan.weights.begin() + first + targets);
    }
    model.meshes.push_back(std::move(gltfMesh));

    tinygltf::Node node;
    node.name = "articula_head";
    node.mesh = 0;
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.name = "articula";
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;

    if (targets) {
        std::vector<float> times(plan.keyTimes.begin(), plan.keyTimes.end());
        tinygltf::AnimationSampler s;
        s.input = build.floats(times, 1, 0, true);  // input accessors need min and max
        s.output = build.floats(plan.weights, 1, 0, false);
        s.interpolation = plan.summary.interpolation;
        tinygltf::AnimationChannel channel;
        channel.sampler = 0;
        channel.target_node = 0;
        channel.target_path = "weights";
        tinygltf::Animation animation;
        animation.name = o.animationName;
        animation.samplers.push_back(s);
        animation.channels.push_back(channel);
        model.animations.push_back(std::move(animation));
    }

    tinygltf::TinyGLTF writer;
    const bool binary = o.container == GltfContainer::Binary;
    if (!writer.WriteGltfSceneToStream(&model, out, !binary, binary) || !out)
        throw std::runtime_error("glTF export: writing the file failed");
    report(o, 1.0);
    return plan.summary;
}

PoseWeightTrack poseWeightTrack(const PoseLibrary& library, const Timeline& timeline, double fps) {
    if (!(std::isfinite(fps) && fps >= 1.0 && fps <= 1000.0))
        throw std::invalid_argument("glTF export: fps must be a finite number in [1, 1000]");
    PoseWeightTrack track;
    track.interpolation = chooseKeys(timeline, fps, track.times);
    const std::size_t poses = library.poses.size();
    const bool cubic = track.interpolation == "CUBICSPLINE";
    if (poses && track.times.size() > kMaxGltfWeightValues / (poses * (cubic ? 3 : 1)))
        throw std::length_error("glTF export: the animation's weights exceed the limit of " +
                                std::to_string(kMaxGltfWeightValues));
    track.weights.assign(track.times.size() * poses * (cubic ? 3 : 1), 0.0f);
    std::vector<PoseWeight> state;
    for (std::size_t key = 0; key < track.times.size(); ++key) {
        timeline.stateAt(track.times[key], state);
        float* values = &track.weights[(cubic ? 3 * key + 1 : key) * poses];
        for (const PoseWeight& w : state)
            if (w.pose >= 0 && std::size_t(w.pose) < poses) values[w.pose] += float(w.weight);
    }
    return track;
}

std::string gltfAnimationName(std::string_view text) {
    constexpr std::size_t kMaxBytes = 64;
    std::string name;
    bool space = false;
    for (const char c : text) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
            space = !name.empty();
            continue;
        }
        if (space) name += ' ';
        space = false;
        name += c;
    }
    if (name.size() > kMaxBytes) {
        const std::string ellipsis = "\xE2\x80\xA6";
        std::size_t cut = kMaxBytes - ellipsis.size();
        while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
        name = name.substr(0, cut) + ellipsis;
    }
    return name.empty() ? "speech" : name;
}

MorphBlendError linearMorphError(const PoseLibrary& library, const Timeline& timeline, int su,
                                 int sv, double fps) {
    if (!(std::isfinite(fps) && fps > 0))
        throw std::invalid_argument("linearMorphError: fps must be > 0");
    const Tessellator tess(library.head.spec, su, sv);
    const PoseField field(library);
    const std::vector<float> base = tess.evaluate(field.net({}));
    std::map<int, std::vector<float>> poseMeshes;
    MorphBlendError e;
    float lo = HUGE_VALF, hi = -HUGE_VALF;
    for (std::size_t k = 1; k < base.size(); k += kFloatsPerVertex) {
        lo = std::min(lo, base[k]);
        hi = std::max(hi, base[k]);
    }
    e.headHeight = hi - lo;
    std::vector<PoseWeight> state;
    std::vector<glm::dvec3> net;
    std::vector<float> exact(base.size());
    std::vector<double> linear(base.size());
    e.frames = frameCount(timeline.duration(), fps);
    for (std::size_t f = 0; f < e.frames; ++f) {
        const double t = frameTime(f, fps);
        timeline.stateAt(t, state);
        field.net(state, net);
        tess.evaluate(net, exact);
        for (std::size_t k = 0; k < base.size(); ++k) linear[k] = base[k];
        for (const PoseWeight& w : state) {
            auto it = poseMeshes.find(w.pose);
            if (it == poseMeshes.end()) {
                const PoseWeight one{w.pose, 1.0};
                it = poseMeshes.emplace(w.pose, tess.evaluate(field.net({&one, 1}))).first;
            }
            for (std::size_t k = 0; k < base.size(); ++k)
                linear[k] += w.weight * (double(it->second[k]) - base[k]);
        }
        for (std::size_t k = 0; k < base.size(); k += kFloatsPerVertex) {
            const double dx = linear[k] - exact[k], dy = linear[k + 1] - exact[k + 1],
                         dz = linear[k + 2] - exact[k + 2];
            const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
            if (d > e.maxError) {
                e.maxError = d;
                e.time = t;
            }
        }
    }
    return e;
}

}  // namespace articula
