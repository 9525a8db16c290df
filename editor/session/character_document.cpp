#include "session/character_document.hpp"

#include <filesystem>

#include "articula/character/character.hpp"
#include "articula/character/fit_distance.hpp"

namespace articula::editor {
namespace {

glm::vec3 toHead(const character::Similarity& s, const glm::vec3& p) {
    return glm::vec3(s.toHead(glm::dvec3(p)));
}

// The mesh path as the character file writes it: relative to its folder when it can be.
std::string pathFromCharacter(const std::string& meshPath, const std::string& characterPath) {
    namespace fs = std::filesystem;
    const fs::path mesh = fs::absolute(meshPath).lexically_normal();
    const fs::path rel = mesh.lexically_relative(fs::absolute(characterPath).parent_path());
    return rel.empty() ? mesh.string() : rel.string();
}

}  // namespace

std::optional<MeshProblem> checkCharacterMesh(const character::CharacterFile& file,
                                              const std::string& characterPath) {
    MeshProblem p;
    p.characterPath = characterPath;
    p.meshPath = character::resolvedMeshPath(file, characterPath);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p.meshPath, ec)) {
        p.kind = MeshProblem::Kind::Missing;
        p.message = "The character's mesh is not where " + characterPath + " says: " + p.meshPath +
                    " is missing (moved or deleted). Where is it now?";
        return p;
    }
    std::string sha;
    try {
        sha = character::sha256File(p.meshPath);
    } catch (const std::exception& e) {
        p.kind = MeshProblem::Kind::Missing;
        p.message = std::string(e.what()) + ". Where is the mesh now?";
        return p;
    }
    if (sha == file.meshSha256) return std::nullopt;
    p.kind = MeshProblem::Kind::Changed;
    p.message = p.meshPath + " was changed since the fit: its sha256 is " + sha.substr(0, 12) +
                "..., the fit's was " + file.meshSha256.substr(0, 12) +
                "... Give the mesh the character was fitted to, or fit the changed mesh again "
                "(File > New character from mesh…, or articula character fit).";
    return p;
}

std::unique_ptr<CharacterDocument> CharacterDocument::open(const std::string& characterPath,
                                                           const std::string& meshPath) {
    character::CharacterFile file = character::readCharacterFile(characterPath);
    std::unique_ptr<CharacterDocument> d(new CharacterDocument());
    d->path_ = characterPath;
    std::string where = character::resolvedMeshPath(file, characterPath);
    if (!meshPath.empty() && meshPath != where) {
        // loadCharacterMesh checks the sha256: a different mesh is refused, naming it.
        file.meshPath = std::filesystem::absolute(meshPath).lexically_normal().string();
        where = file.meshPath;
        d->meshMoved_ = true;
    }
    d->meshPath_ = where;
    character::CharacterMesh mesh = character::loadCharacterMesh(file, characterPath);
    d->scene_ =
        render::characterScene(std::move(file), std::move(mesh), where, render::ViewPreset::Front);
    for (const auto& p : d->scene_.mesh->primitives) {
        d->setup_.partNames.push_back(p.name);
        d->setup_.roles.push_back(p.role);
    }
    d->setup_.landmarks = d->scene_.file->landmarks;
    const character::Similarity& s = d->scene_.file->headToMesh;
    for (const auto& p : d->scene_.mesh->primitives) {
        std::vector<glm::vec3> head(p.positions.size());
        for (std::size_t i = 0; i < head.size(); ++i) head[i] = toHead(s, p.positions[i]);
        d->restHead_.push_back(std::move(head));
    }
    d->shownHead_ = d->restHead_;
    return d;
}

void CharacterDocument::pose(const std::vector<glm::dvec3>& net) {
    render::posedPositions(scene_, net, posedFit_, deltas_);
    const character::Similarity& s = scene_.file->headToMesh;
    for (const int p : scene_.deformer->movingPrimitives()) {
        const auto& fit = posedFit_[p];
        auto& head = shownHead_[p];
        head.resize(fit.size());
        for (std::size_t i = 0; i < fit.size(); ++i) head[i] = toHead(s, fit[i]);
    }
    ++poseRevision_;
}

std::optional<character::SurfacePoint> CharacterDocument::pick(const Ray& ray) const {
    const auto hit = character::pickMesh(*scene_.mesh, ray.origin, ray.direction,
                                         character::PickParts::SkinOnly, &shownHead_);
    if (!hit) return std::nullopt;
    return character::surfacePointOf(*scene_.deformer, *scene_.mesh, *hit);
}

glm::dvec3 CharacterDocument::fitToHead(const glm::dvec3& fit) const {
    return scene_.file->headToMesh.toHead(fit);
}

std::optional<glm::dvec3> CharacterDocument::pickRestSkin(const Ray& ray) const {
    const auto hit = character::pickMesh(*scene_.mesh, ray.origin, ray.direction,
                                         character::PickParts::SkinOnly, &restHead_);
    if (!hit) return std::nullopt;
    // The hit's triangle and weights on the fit-space positions (the hit point itself lies on
    // the head-space copy).
    const auto& prim = scene_.mesh->primitives[hit->primitive];
    glm::dvec3 p(0.0);
    for (int c = 0; c < 3; ++c)
        p += hit->barycentric[c] *
             glm::dvec3(prim.positions[prim.triangles[3 * std::size_t(hit->triangle) + c]]);
    return p;
}

const character::FitDistances& CharacterDocument::fitDistances() const {
    if (!fitDistances_) fitDistances_ = character::fitDistances(*scene_.file, *scene_.mesh);
    return *fitDistances_;
}

std::string CharacterDocument::save(const PoseLibrary& library, const std::string& path) {
    character::CharacterFile out = *scene_.file;
    out.library = library;
    out.meshPath = pathFromCharacter(meshPath_, path);
    out.landmarks = setup_.landmarks;
    // Each file part names its primitive by (mesh, primitive), as loadCharacterMesh read it.
    const auto& primitives = scene_.mesh->primitives;
    for (auto& part : out.parts)
        for (std::size_t k = 0; k < primitives.size() && k < setup_.roles.size(); ++k)
            if (primitives[k].mesh == part.mesh && primitives[k].primitive == part.primitive)
                part.role = setup_.roles[k];
    try {
        // Moved landmarks or changed roles (without a Refit) change which vertices are the
        // face: the file's figures are measured again, so they stay its heat map's.
        character::remeasureFit(out, *scene_.mesh);
        character::saveCharacterFile(out, path);
    } catch (const std::exception& e) {
        return e.what();
    }
    path_ = path;
    scene_.file->meshPath = out.meshPath;
    scene_.file->landmarks = out.landmarks;
    scene_.file->parts = out.parts;
    scene_.file->figures = out.figures;
    fitDistances_.reset();  // the heat map of the saved landmarks
    meshMoved_ = false;
    return {};
}

glm::vec3 partRoleTint(character::PartRole role) {
    switch (role) {
        case character::PartRole::Skin:
            return {0.85f, 0.62f, 0.50f};
        case character::PartRole::Eyes:
            return {0.25f, 0.55f, 0.95f};
        case character::PartRole::UpperTeeth:
            return {0.95f, 0.90f, 0.30f};
        case character::PartRole::LowerTeeth:
            return {0.90f, 0.35f, 0.75f};
        case character::PartRole::Other:
            break;
    }
    return {0.55f, 0.55f, 0.55f};
}

}  // namespace articula::editor
