#include "articula/render/character_scene.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <optional>

#include "articula/character/assimp_mesh.hpp"
#include "articula/character/gltf_document.hpp"
#include "articula/character/gltf_material.hpp"
#include "articula/character/viseme_sets.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/render/framebuffer.hpp"
#include "articula/render/offscreen_context.hpp"
#include "articula/render/texture_decode.hpp"

namespace articula::render {
namespace {

// Display colours for parts whose file gives none (OBJ without its .mtl, FBX, DAE): by role,
// and by name for the usual dark bits (lashes, brows, hair).
glm::vec4 roleColour(const character::CharacterPrimitive& p) {
    using character::PartRole;
    std::string name = p.name + " " + p.material;
    for (auto& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    const bool dark = name.find("lash") != std::string::npos ||
                      name.find("brow") != std::string::npos ||
                      name.find("hair") != std::string::npos;
    switch (p.role) {
        case PartRole::Skin:
            return {0.87f, 0.72f, 0.63f, 1.0f};
        case PartRole::Eyes:
            return {0.93f, 0.93f, 0.91f, 1.0f};
        case PartRole::UpperTeeth:
            return {0.94f, 0.92f, 0.85f, 1.0f};
        case PartRole::LowerTeeth:
            return {0.80f, 0.50f, 0.50f, 1.0f};  // gums and tongue
        case PartRole::Other:
            break;
    }
    return dark ? glm::vec4{0.18f, 0.13f, 0.10f, 1.0f} : glm::vec4{0.62f, 0.62f, 0.64f, 1.0f};
}

// Shells over the eyes that real-time heads carry for shading (ICT's EyeOcclusion, EyeBlend,
// the lacrimal fluid, tear lines): meant to be nearly transparent, never grey skins.
bool eyeShell(const character::CharacterPrimitive& p) {
    std::string name = p.name + " " + p.material;
    for (auto& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* word : {"occlusion", "eyeblend", "lacrimal", "tearline", "tear_line"})
        if (name.find(word) != std::string::npos) return true;
    return false;
}

// glTF's factor is linear; the renderer takes display values (gamma 2, as it shades).
glm::vec4 display(const glm::vec4& linear) {
    return {std::sqrt(std::max(linear.r, 0.0f)), std::sqrt(std::max(linear.g, 0.0f)),
            std::sqrt(std::max(linear.b, 0.0f)), linear.a};
}

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * (u, v, 1), its matrices
// column by column as the extension writes them.
glm::mat3 uvTransform(const character::GltfBaseColor& c) {
    const float cs = std::cos(c.rotation), sn = std::sin(c.rotation);
    const glm::mat3 t(1, 0, 0, 0, 1, 0, c.offset.x, c.offset.y, 1);
    const glm::mat3 r(cs, sn, 0, -sn, cs, 0, 0, 0, 1);
    const glm::mat3 s(c.scale.x, 0, 0, 0, c.scale.y, 0, 0, 0, 1);
    return t * r * s;
}

// The materials of a glTF character: its own base colours and textures (each image decoded
// once, however many parts use it).
void gltfMaterials(const std::string& meshPath, CharacterScene& v,
                   const character::GltfDocument* document) {
    std::optional<character::GltfDocument> read;
    if (!document) document = &read.emplace(character::readGltfDocument(meshPath));
    const character::GltfDocument& doc = *document;
    std::map<int, int> textureOfImage;
    for (std::size_t k = 0; k < v.mesh->primitives.size(); ++k) {
        const auto& p = v.mesh->primitives[k];
        MeshMaterial& m = v.scene.parts[k].material;
        const character::GltfBaseColor c = character::baseColorOf(doc, p.materialIndex);
        m.baseColour = display(c.factor);
        if (p.materialIndex >= 0) {
            const auto& material = doc.model.materials[p.materialIndex];
            m.doubleSided = material.doubleSided;
            m.alphaCutoff = float(material.alphaCutoff);
            m.alpha = material.alphaMode == "MASK"    ? MeshAlpha::Mask
                      : material.alphaMode == "BLEND" ? MeshAlpha::Blend
                                                      : MeshAlpha::Opaque;
        }
        if (c.image < 0) continue;
        if (c.texCoord != 0 || p.uv.empty()) {
            v.notes.push_back(p.name + ": its texture's UV set " + std::to_string(c.texCoord) +
                              " is not read; drawn in its base colour");
            continue;
        }
        auto [at, added] = textureOfImage.try_emplace(c.image, -1);
        if (added) {
            const std::string what = meshPath + ": /images/" + std::to_string(c.image);
            try {
                v.scene.textures.push_back(
                    decodeTexture(character::imageBytes(doc, c.image), c.mimeType, what));
                at->second = static_cast<int>(v.scene.textures.size()) - 1;
            } catch (const std::runtime_error& e) {
                // A texture that cannot be shown is not a reason to show nothing.
                v.notes.push_back(std::string(e.what()) + "; drawn in its base colour");
            }
        }
        m.texture = at->second;
        m.uvTransform = uvTransform(c);
    }
}

// A skin wound counter-clockwise seen from outside: its signed volume (the divergence theorem
// over its triangles) is positive. Its back faces are then always hidden behind its front,
// the mouth's cavity included, so the renderer may skip them.
bool woundOutward(const character::CharacterPrimitive& p) {
    double volume = 0.0;
    for (std::size_t t = 0; t + 2 < p.triangles.size(); t += 3) {
        const glm::dvec3 a(p.positions[p.triangles[t]]), b(p.positions[p.triangles[t + 1]]),
            c(p.positions[p.triangles[t + 2]]);
        volume += glm::dot(a, glm::cross(b, c));
    }
    return volume > 0.0;
}

bool isGltfFamily(const std::string& path) {
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos ? "" : path.substr(dot);
    for (auto& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".glb" || ext == ".gltf" || ext == ".vrm";
}

}  // namespace

Camera characterCamera(const character::CharacterFile& c, ViewPreset view,
                       CharacterFraming framing) {
    const auto& l = c.landmarks;
    const glm::dvec3 eyes =
        0.25 * (l.eyeOuterLeft + l.eyeInnerLeft + l.eyeInnerRight + l.eyeOuterRight);
    const glm::dvec3 mouth = 0.5 * (l.upperLip + l.lowerLip);
    const bool close = framing == CharacterFraming::Mouth;
    const glm::vec3 target = glm::vec3(close ? mouth : 0.5 * (eyes + mouth));
    Camera camera = faceCamera(target, float(l.headHeight() * (close ? 0.4 : 1.0)), view);
    // The face's forward is the fit's rotation of the head's +z.
    const glm::dvec3 forward = c.headToMesh.rotation * glm::dvec3(0, 0, 1);
    camera.yaw += float(std::atan2(forward.x, forward.z));
    return camera;
}

namespace {

// The parts and materials of `v`'s mesh, each part's motion groups from the deformer when
// there is one (none: everything stands still).
void addParts(const std::string& meshPath, CharacterScene& v,
              const character::GltfDocument* document) {
    for (std::size_t k = 0; k < v.mesh->primitives.size(); ++k) {
        const auto& p = v.mesh->primitives[k];
        MeshScenePart part;
        // What stands still or rides on the jaw may be drawn simplified; bound skin never.
        using Motion = character::Deformer::VertexMotion;
        if (v.deformer)
            for (const Motion m : v.deformer->vertexMotion(int(k)))
                part.motionGroups.push_back(m == Motion::Still ? 0
                                            : m == Motion::Jaw ? 1
                                                               : render::kOwnMotion);
        part.positions = p.positions;
        part.uvs = p.uv;
        part.triangles = p.triangles;
        part.material.baseColour = roleColour(p);
        part.material.doubleSided = true;
        part.closed = p.role == character::PartRole::Skin && woundOutward(p);
        if (p.role == character::PartRole::Other && eyeShell(p)) {
            part.material.alpha = MeshAlpha::Blend;
            part.material.baseColour = {0.2f, 0.15f, 0.15f, 0.12f};
        }
        v.scene.parts.push_back(std::move(part));
    }
    if (isGltfFamily(meshPath)) gltfMaterials(meshPath, v, document);
}

}  // namespace

CharacterScene characterScene(character::CharacterFile file, character::CharacterMesh mesh,
                              const std::string& meshPath, ViewPreset view,
                              CharacterFraming framing, const character::GltfDocument* document) {
    CharacterScene v;
    v.file = std::make_unique<character::CharacterFile>(std::move(file));
    v.mesh = std::make_unique<character::CharacterMesh>(std::move(mesh));
    v.deformer = std::make_unique<character::Deformer>(*v.file, *v.mesh);
    addParts(meshPath, v, document);
    v.camera = characterCamera(*v.file, view, framing);
    // The jaw opens by a tenth of the head's height at most: a quarter is a safe bound.
    v.scene.motionBound = float(0.25 * v.file->landmarks.headHeight());
    v.scene.simplifyPixels = 0.5f;
    return v;
}

CharacterScene unfittedCharacterScene(character::CharacterFile file, character::CharacterMesh mesh,
                                      const std::string& meshPath) {
    CharacterScene v;
    v.file = std::make_unique<character::CharacterFile>(std::move(file));
    v.mesh = std::make_unique<character::CharacterMesh>(std::move(mesh));
    addParts(meshPath, v, nullptr);
    return v;
}

CharacterScene loadCharacterScene(const std::string& characterPath, ViewPreset view,
                                  CharacterFraming framing) {
    character::CharacterFile file = character::readCharacterFile(characterPath);
    character::GltfDocument document;  // read once: the mesh, then its materials
    character::CharacterMesh mesh = character::loadCharacterMesh(file, characterPath, &document);
    const std::string meshPath = character::resolvedMeshPath(file, characterPath);
    return characterScene(std::move(file), std::move(mesh), meshPath, view, framing,
                          document.path.empty() ? nullptr : &document);
}

void posedPositions(const CharacterScene& scene, const std::vector<glm::dvec3>& net,
                    std::vector<std::vector<glm::vec3>>& positions,
                    std::vector<std::vector<glm::vec3>>& deltas) {
    scene.deformer->deformNet(net, deltas);
    const auto& moving = scene.deformer->movingPrimitives();
    if (positions.size() < scene.mesh->primitives.size())
        positions.resize(scene.mesh->primitives.size());
    for (std::size_t m = 0; m < moving.size() && m < deltas.size(); ++m) {
        const int p = moving[m];
        const auto& rest = scene.mesh->primitives[p].positions;
        const auto& d = deltas[m];
        auto& posed = positions[p];
        posed.resize(rest.size());
        for (std::size_t i = 0; i < rest.size(); ++i) posed[i] = rest[i] + d[i];
    }
}

Pose characterStillPose(const CharacterScene& scene, const std::string& key) {
    const PoseLibrary& library = scene.file->library;
    if (const Pose* p = library.findPose(key)) return *p;
    const std::string viseme = key.rfind("viseme_", 0) == 0 ? key : "viseme_" + key;
    std::string names;
    for (const auto& recipe : character::visemeTargets(library, character::VisemeSet::Oculus)) {
        if (recipe.name == viseme) return recipe.pose;
        names += (names.empty() ? "" : " ") + recipe.name;
    }
    throw character::CharacterError("'" + key + "' is neither a pose of the character's library (" +
                                    library.name + ") nor an Oculus viseme (" + names + ")");
}

Image renderCharacterStill(const CharacterScene& scene, const Pose& pose, int width, int height) {
    const auto context = OffscreenContext::create();
    Framebuffer framebuffer(width, height, 4);
    MeshRenderer renderer;
    for (const auto& texture : scene.scene.textures) renderer.addTexture(texture);
    for (const auto& p : scene.scene.parts)
        renderer.addPart({p.positions, p.normals, p.uvs, p.triangles, p.material, p.closed});
    std::vector<std::vector<glm::vec3>> positions, deltas;
    posedPositions(scene, deformedNet(scene.file->library, pose), positions, deltas);
    for (const int p : scene.deformer->movingPrimitives()) renderer.setPositions(p, positions[p]);
    framebuffer.bind();
    renderer.draw(scene.camera, width, height);
    return framebuffer.read();
}

std::vector<Image> renderCharacterStills(const CharacterScene& scene,
                                         const std::vector<Pose>& poses, int width, int height,
                                         const Camera& camera) {
    const auto context = OffscreenContext::create();
    Framebuffer framebuffer(width, height, 4);
    MeshRenderer renderer;
    for (const auto& texture : scene.scene.textures) renderer.addTexture(texture);
    for (const auto& p : scene.scene.parts)
        renderer.addPart({p.positions, p.normals, p.uvs, p.triangles, p.material, p.closed});
    std::vector<std::vector<glm::vec3>> positions, deltas;
    std::vector<Image> out;
    for (const Pose& pose : poses) {
        posedPositions(scene, deformedNet(scene.file->library, pose), positions, deltas);
        for (const int p : scene.deformer->movingPrimitives())
            renderer.setPositions(p, positions[p]);
        framebuffer.bind();
        renderer.draw(camera, width, height);
        out.push_back(framebuffer.read());
    }
    return out;
}

MeshVideoSampler characterFrames(const CharacterScene& scene, const VideoSampler& head) {
    auto net = std::make_shared<VideoFrameContent>();
    auto deltas = std::make_shared<std::vector<std::vector<glm::vec3>>>();
    return [&scene, &head, net, deltas](std::size_t k, MeshFrameContent& out) {
        head(k, *net);
        out.captionOffset = net->captionOffset;
        out.captionLength = net->captionLength;
        posedPositions(scene, net->net, out.positions, *deltas);
    };
}

}  // namespace articula::render
