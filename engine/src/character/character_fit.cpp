#include "articula/character/character_fit.hpp"

#include <filesystem>
#include <memory>

#include "articula/character/assimp_mesh.hpp"
#include "articula/character/deformer.hpp"
#include "articula/character/face_fit.hpp"
#include "articula/character/landmarks.hpp"
#include "articula/character/mesh_reader.hpp"
#include "articula/library/library_io.hpp"
#include "articula/library/library_merge.hpp"

namespace articula::character {

std::string sealedMouthMessage(const std::string& meshPath) {
    return meshPath +
           ": the mouth is sealed: the lips are one surface (no opening between them), so they "
           "cannot part "
           "without tearing the mesh. articula does not cut it for you: open the lip seam in your "
           "modeller "
           "(split the edge loop between the lips, so the mouth opens into a cavity) and fit again";
}

namespace {
void step(const FitOptions& o, double fraction, std::string_view what) {
    if (o.progress && !o.progress(fraction, what)) throw FitCancelled();
}
}  // namespace

FittedCharacter fitCharacter(const std::string& meshPath, const PoseLibrary& library,
                             const FitOptions& o) {
    step(o, 0.0, "reading the mesh");
    CharacterMesh mesh;
    try {  // Cancel works while Assimp reads a large file in its child process
        mesh = readCharacterMeshFile(
            meshPath, [&] { return !o.progress || o.progress(0.0, "reading the mesh"); });
    } catch (const AssimpReadCancelled&) {
        throw FitCancelled();
    }
    classifyByName(mesh, o.parts);
    step(o, 0.15, "finding the landmarks");
    FaceLandmarks l;
    if (o.landmarksFile.empty())
        l = findLandmarks(mesh);
    else {
        std::unique_ptr<FaceLandmarks> found;
        try {
            found = std::make_unique<FaceLandmarks>(findLandmarks(mesh));
        } catch (const CharacterError&) {
            // The file must then give every landmark.
        }
        l = readLandmarksFile(o.landmarksFile, mesh, found.get());
    }
    if (mouthSealed(mesh, l)) throw CharacterError(sealedMouthMessage(meshPath));
    classifyTeeth(mesh, l, o.parts);
    return fitCharacterFrom(std::move(mesh), l, library, o);
}

FittedCharacter fitCharacterFrom(CharacterMesh mesh_, const FaceLandmarks& l,
                                 const PoseLibrary& library, const FitOptions& o) {
    FittedCharacter out;
    CharacterMesh& mesh = out.mesh;
    mesh = std::move(mesh_);
    const std::string& meshPath = mesh.path;
    if (mouthSealed(mesh, l)) throw CharacterError(sealedMouthMessage(meshPath));
    step(o, 0.25, "fitting the surface");
    const FaceRegions regions = faceRegions(mesh, l);
    const FitResult fit = fitHead(mesh, l, regions, library.head);
    step(o, 0.7, "retargeting the library");
    CharacterFile& c = out.file;
    try {
        c.library = retarget(library, fit.head);
    } catch (const std::invalid_argument& e) {
        throw CharacterError(e.what());
    }
    const LoadResult check = parseLibrary(serializeLibrary(c.library), meshPath);
    if (!check.ok())
        throw CharacterError(meshPath + ": the fitted library breaks the library's rules:\n" +
                             check.formatted());
    namespace fs = std::filesystem;
    const fs::path mesh_abs = fs::absolute(meshPath).lexically_normal();
    const fs::path dir =
        fs::absolute(o.characterPath.empty() ? fs::path("x") : fs::path(o.characterPath))
            .parent_path();
    const fs::path rel = mesh_abs.lexically_relative(dir);
    c.meshPath = rel.empty() ? mesh_abs.string() : rel.string();
    c.meshSha256 = sha256File(meshPath);
    for (const auto& p : mesh.primitives)
        c.parts.push_back({p.mesh, p.primitive, p.name, p.material, p.role, p.positions.size()});
    c.landmarks = l;
    c.headToMesh = fit.headToMesh;
    c.figures = fit.figures;
    step(o, 0.85, "binding");
    out.boundVertices = Deformer(c, mesh).boundVertices();
    step(o, 1.0, "done");
    return out;
}

}  // namespace articula::character
