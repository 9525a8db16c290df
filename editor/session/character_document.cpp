#include "session/character_document.hpp"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "articula/character/character.hpp"
#include "articula/character/fit_distance.hpp"
#include "articula/character/mesh_reader.hpp"
#include "articula/character/parts.hpp"
#include "articula/head/head_model.hpp"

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
    Fit fit = makeFit(std::move(file), std::move(mesh), where);
    d->swapFit(fit);
    for (const auto& p : d->scene_.mesh->primitives) {
        d->setup_.partNames.push_back(p.name);
        d->setup_.roles.push_back(p.role);
    }
    d->setup_.landmarks = d->scene_.file->landmarks;
    return d;
}

CharacterDocument::Fit CharacterDocument::makeFit(character::CharacterFile file,
                                                  character::CharacterMesh mesh,
                                                  const std::string& meshPath) {
    Fit fit;
    fit.scene = render::characterScene(std::move(file), std::move(mesh), meshPath,
                                       render::ViewPreset::Front);
    const character::Similarity& s = fit.scene.file->headToMesh;
    for (const auto& p : fit.scene.mesh->primitives) {
        std::vector<glm::vec3> head(p.positions.size());
        for (std::size_t i = 0; i < head.size(); ++i) head[i] = toHead(s, p.positions[i]);
        fit.restHead.push_back(std::move(head));
    }
    return fit;
}

void CharacterDocument::swapFit(Fit& other) {
    std::swap(scene_, other.scene);
    std::swap(restHead_, other.restHead);
    shownHead_ = restHead_;
    posedFit_.clear();
    fitDistances_.reset();
    setupMeshFor_ = ~std::uint64_t(0);
    ++fitRevision_;
    ++poseRevision_;
}

namespace {

// The skin's bounds in the fit space (every part's when none is skin).
std::pair<glm::dvec3, glm::dvec3> skinBounds(const character::CharacterMesh& mesh) {
    glm::dvec3 lo(1e300), hi(-1e300);
    for (const bool anyRole : {false, true}) {
        for (const auto& p : mesh.primitives)
            if (anyRole || p.role == character::PartRole::Skin)
                for (const auto& v : p.positions) {
                    lo = glm::min(lo, glm::dvec3(v));
                    hi = glm::max(hi, glm::dvec3(v));
                }
        if (lo.x <= hi.x) break;
    }
    if (!(lo.x <= hi.x)) lo = hi = glm::dvec3(0.0);
    return {lo, hi};
}

// A first guess of the landmarks where findLandmarks found none: a face's proportions on the
// skin's bounds (y up, +z forward, as the fit space assumes), each put on the skin seen from
// the front (the crown from above). The user drags them where they belong.
character::FaceLandmarks guessedLandmarks(const character::CharacterMesh& mesh) {
    const auto [lo, hi] = skinBounds(mesh);
    const glm::dvec3 size = glm::max(hi - lo, glm::dvec3(1e-6));
    auto onSkin = [&](double fx, double fy) {
        const glm::dvec3 p(lo.x + fx * size.x, lo.y + fy * size.y, hi.z + size.z);
        const auto hit =
            character::pickMesh(mesh, p, {0.0, 0.0, -1.0}, character::PickParts::SkinOnly);
        return hit ? glm::dvec3(hit->point) : glm::dvec3(p.x, p.y, hi.z);
    };
    character::FaceLandmarks l;
    // The head's own left is +x.
    l.eyeOuterLeft = onSkin(0.72, 0.62);
    l.eyeInnerLeft = onSkin(0.58, 0.62);
    l.eyeInnerRight = onSkin(0.42, 0.62);
    l.eyeOuterRight = onSkin(0.28, 0.62);
    l.noseTip = onSkin(0.5, 0.45);
    l.upperLip = onSkin(0.5, 0.34);
    l.mouthCornerLeft = onSkin(0.62, 0.31);
    l.mouthCornerRight = onSkin(0.38, 0.31);
    l.lowerLip = onSkin(0.5, 0.27);
    l.chin = onSkin(0.5, 0.12);
    const glm::dvec3 top(lo.x + 0.5 * size.x, hi.y + size.y, lo.z + 0.5 * size.z);
    const auto crown =
        character::pickMesh(mesh, top, {0.0, -1.0, 0.0}, character::PickParts::SkinOnly);
    l.crown = crown ? glm::dvec3(crown->point) : glm::dvec3(top.x, hi.y, top.z);
    try {
        character::retraceSeam(mesh, l);
    } catch (const std::exception&) {
        // No seam yet: the Fit step says so until the corners are placed on the mouth.
    }
    return l;
}

}  // namespace

std::unique_ptr<CharacterDocument> CharacterDocument::fromMesh(
    const std::string& meshPath, const PoseLibrary& library, const std::string& characterPath,
    const std::function<bool()>& keepGoing) {
    character::CharacterMesh mesh = character::readCharacterMeshFile(meshPath, keepGoing);
    character::classifyByName(mesh, {});
    std::unique_ptr<CharacterDocument> d(new CharacterDocument());
    d->path_ = characterPath;
    d->meshPath_ = meshPath;
    character::FaceLandmarks landmarks;
    try {
        landmarks = character::findLandmarks(mesh);
        character::classifyTeeth(mesh, landmarks, {});
    } catch (const character::CharacterError& e) {
        d->detectError_ = e.what();
        landmarks = guessedLandmarks(mesh);
    }
    character::CharacterFile file;
    file.library = library;
    file.meshPath = meshPath;
    file.landmarks = landmarks;
    for (const auto& p : mesh.primitives)
        file.parts.push_back({p.mesh, p.primitive, p.name, p.material, p.role, p.positions.size()});
    // Into head space by the bounds: the skin's box onto the head's rest net's box (y up, +z
    // forward), so the head's camera and the editor's scales fit it before any fit.
    glm::dvec3 hlo(1e300), hhi(-1e300);
    for (const auto& p : toCartesian(library.head.rest))
        hlo = glm::min(hlo, p), hhi = glm::max(hhi, p);
    const auto [lo, hi] = skinBounds(mesh);
    character::Similarity& s = file.headToMesh;
    s.scale = hhi.y > hlo.y && hi.y > lo.y ? (hi.y - lo.y) / (hhi.y - hlo.y) : 1.0;
    s.translation = 0.5 * (lo + hi) - s.scale * 0.5 * (hlo + hhi);
    for (const auto& p : mesh.primitives) {
        d->setup_.partNames.push_back(p.name);
        d->setup_.roles.push_back(p.role);
    }
    d->setup_.landmarks = landmarks;
    Fit fit;
    fit.scene = render::unfittedCharacterScene(std::move(file), std::move(mesh), meshPath);
    for (const auto& p : fit.scene.mesh->primitives) {
        std::vector<glm::vec3> head(p.positions.size());
        for (std::size_t i = 0; i < head.size(); ++i) head[i] = toHead(s, p.positions[i]);
        fit.restHead.push_back(std::move(head));
    }
    d->swapFit(fit);
    return d;
}

const character::CharacterMesh& CharacterDocument::setupMesh() const {
    if (!setupMesh_ || setupMeshFor_ != setup_.revision) {
        setupMesh_ = *scene_.mesh;
        for (std::size_t k = 0; k < setupMesh_->primitives.size() && k < setup_.roles.size(); ++k)
            setupMesh_->primitives[k].role = setup_.roles[k];
        setupMeshFor_ = setup_.revision;
    }
    return *setupMesh_;
}

void CharacterDocument::pose(const std::vector<glm::dvec3>& net) {
    if (!fitted()) return;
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
    if (!fitted()) return std::nullopt;
    const auto hit = character::pickMesh(*scene_.mesh, ray.origin, ray.direction,
                                         character::PickParts::SkinOnly, &shownHead_);
    if (!hit) return std::nullopt;
    return character::surfacePointOf(*scene_.deformer, *scene_.mesh, *hit);
}

glm::dvec3 CharacterDocument::fitToHead(const glm::dvec3& fit) const {
    return scene_.file->headToMesh.toHead(fit);
}

std::optional<glm::dvec3> CharacterDocument::pickRestSkin(const Ray& ray) const {
    const character::CharacterMesh& mesh = setupMesh();  // the skin as the Parts step has it
    const auto hit = character::pickMesh(mesh, ray.origin, ray.direction,
                                         character::PickParts::SkinOnly, &restHead_);
    if (!hit) return std::nullopt;
    // The hit's triangle and weights on the fit-space positions (the hit point itself lies on
    // the head-space copy).
    const auto& prim = mesh.primitives[hit->primitive];
    glm::dvec3 p(0.0);
    for (int c = 0; c < 3; ++c)
        p += hit->barycentric[c] *
             glm::dvec3(prim.positions[prim.triangles[3 * std::size_t(hit->triangle) + c]]);
    return p;
}

bool CharacterDocument::restSkinHides(const glm::dvec3& eye, const glm::dvec3& point) const {
    const glm::dvec3 d = point - eye;
    const double length = glm::length(d);
    if (!(length > 0.0)) return false;
    const auto hit = character::pickMesh(setupMesh(), eye, d / length,
                                         character::PickParts::SkinOnly, &restHead_);
    // A little short of the point: the skin it lies on (and grazing rays by it) do not count.
    return hit && hit->distance < length * 0.985;
}

const character::FitDistances& CharacterDocument::fitDistances() const {
    if (!fitDistances_) fitDistances_ = character::fitDistances(*scene_.file, *scene_.mesh);
    return *fitDistances_;
}

std::string CharacterDocument::save(const PoseLibrary& library, const std::string& path) {
    if (!fitted())
        return "The character is not fitted yet: confirm its parts and landmarks, then Fit (the "
               "Fit tab). Only a fitted character can be saved.";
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

std::string CharacterDocument::setupJson() const {
    nlohmann::json j;
    j["mesh"] = std::filesystem::absolute(meshPath_).lexically_normal().string();
    j["fitted"] = fitted();
    j["roles"] = nlohmann::json::array();
    for (const auto role : setup_.roles) j["roles"].push_back(character::partRoleName(role));
    j["landmarks"] = nlohmann::json::object();
    for (const auto& [name, p] : character::namedLandmarks(setup_.landmarks))
        j["landmarks"][name] = {p.x, p.y, p.z};
    for (const auto& [key, row] : {std::pair{"seam_upper", &setup_.landmarks.seamUpper},
                                   std::pair{"seam_lower", &setup_.landmarks.seamLower}}) {
        j[key] = nlohmann::json::array();
        for (const auto& p : *row) j[key].push_back({p.x, p.y, p.z});
    }
    return j.dump();
}

std::string CharacterDocument::restoreSetup(const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object()) return "the kept parts and landmarks are not a JSON object";
    auto point = [](const nlohmann::json& v, glm::dvec3& out) {
        if (!v.is_array() || v.size() != 3) return false;
        for (int k = 0; k < 3; ++k) {
            if (!v[k].is_number()) return false;
            out[k] = v[k].get<double>();
            if (!std::isfinite(out[k])) return false;
        }
        return true;
    };
    CharacterSetup s = setup_;
    const auto& roles = j.value("roles", nlohmann::json());
    if (!roles.is_array() || roles.size() != s.roles.size())
        return "/roles: not one role per part of the mesh (" + std::to_string(s.roles.size()) + ")";
    for (std::size_t k = 0; k < roles.size(); ++k) {
        const auto role = roles[k].is_string()
                              ? character::parsePartRole(roles[k].get<std::string>())
                              : std::nullopt;
        if (!role) return "/roles/" + std::to_string(k) + ": not a role";
        s.roles[k] = *role;
    }
    const auto& marks = j.value("landmarks", nlohmann::json());
    auto slots = character::landmarkPoints(s.landmarks);
    const auto names = character::namedLandmarks(s.landmarks);
    for (std::size_t k = 0; k < names.size(); ++k)
        if (!marks.is_object() || !marks.contains(names[k].first) ||
            !point(marks[names[k].first], *slots[k]))
            return "/landmarks/" + names[k].first + ": not a point [x, y, z]";
    for (const auto& [key, row] : {std::pair{"seam_upper", &s.landmarks.seamUpper},
                                   std::pair{"seam_lower", &s.landmarks.seamLower}}) {
        const auto& v = j.value(key, nlohmann::json());
        if (!v.is_array()) return std::string("/") + key + ": not a list of points";
        row->assign(v.size(), glm::dvec3(0.0));
        for (std::size_t k = 0; k < v.size(); ++k)
            if (!point(v[k], (*row)[k]))
                return std::string("/") + key + "/" + std::to_string(k) + ": not a point";
    }
    if (s.landmarks.seamUpper.size() != s.landmarks.seamLower.size())
        return "/seam_lower: not as long as /seam_upper";
    ++s.revision;
    setup_ = std::move(s);
    return {};
}

glm::vec3 partRoleTint(character::PartRole role) {
    switch (role) {
        case character::PartRole::Skin:  // green, not a skin colour: it reads as a role
            return {0.50f, 0.78f, 0.42f};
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

std::unique_ptr<CharacterReadJob> startCharacterRead(CharacterReadInput input) {
    return std::make_unique<CharacterReadJob>(std::move(input), [](const CharacterReadInput& in,
                                                                   JobControl& control) {
        control.setStep("reading the mesh, finding its face");
        auto read = CharacterDocument::fromMesh(in.meshPath, in.library, in.characterPath,
                                                [&control] { return !control.cancelRequested(); });
        control.throwIfCancelled();  // a glTF is read whole: Cancel counts once it is
        return read;
    });
}

}  // namespace articula::editor
