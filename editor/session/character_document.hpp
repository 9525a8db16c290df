#pragma once
// The character the editor shows instead of the built-in head (`articula-editor CHAR.json`,
// File > Open of a character file): the character file, its mesh bound to the fitted head,
// and the mesh's positions for the face the viewport shows.
//
// Space: the editor works in the head's space (its camera, picking, the net, the markers), so
// the mesh is carried into it once (headToMesh's inverse: the fitted surface then lies on the
// mesh's face) and every posed frame too. The library the character file holds is the editor's
// document; this keeps everything else of the file (mesh path and sha256, parts, landmarks,
// fit figures) for saving it back.
#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "articula/character/fit_distance.hpp"
#include "articula/character/mesh_picking.hpp"
#include "articula/editing/character_commands.hpp"
#include "articula/render/character_scene.hpp"
#include "articula/surface/surface_pick.hpp"
#include "jobs/background_job.hpp"

namespace articula::editor {

// What stops a character's mesh from being read as the fit left it: missing (moved or
// deleted) or changed (its sha256 differs). The editor then asks for the mesh's new place.
struct MeshProblem {
    enum class Kind { Missing, Changed } kind = Kind::Missing;
    std::string characterPath, meshPath;  // meshPath: where the file says it is (resolved)
    std::string message;                  // what happened, as a sentence to show
};

// Looks at the mesh the character file names: nullopt when it is there and unchanged.
std::optional<MeshProblem> checkCharacterMesh(const character::CharacterFile& file,
                                              const std::string& characterPath);

// The colour the Parts step tints a part of `role` with (linear RGB, 0..1).
glm::vec3 partRoleTint(character::PartRole role);

class CharacterDocument {
  public:
    // Reads the character file and its mesh (at `meshPath` when not empty: the place the user
    // gave for a moved mesh, whose sha256 must match). Throws character::CharacterError (what
    // and where) or std::runtime_error.
    static std::unique_ptr<CharacterDocument> open(const std::string& characterPath,
                                                   const std::string& meshPath = {});
    // A mesh before its first fit (File > New character from mesh…): read, its parts classified
    // (classifyByName, classifyTeeth) and its landmarks found (findLandmarks). When they cannot
    // be found, detectError() says why and the landmarks are a first guess on the skin's front
    // for the user to place by hand. The mesh is carried into head space by its skin's bounds
    // (the library's head's rest net); `characterPath` is where the fitted file will go.
    // Throws character::CharacterError (the mesh cannot be read). `keepGoing` (may be empty)
    // is asked while Assimp reads: false stops the read (character::AssimpReadCancelled).
    static std::unique_ptr<CharacterDocument> fromMesh(const std::string& meshPath,
                                                       const PoseLibrary& library,
                                                       const std::string& characterPath,
                                                       const std::function<bool()>& keepGoing = {});

    // False before the first fit: nothing deforms, nothing picks (u, v), no visemes, no save.
    bool fitted() const { return scene_.deformer != nullptr; }
    // Why the landmarks were not found on the mesh ("" when they were, or for a fitted file).
    const std::string& detectError() const { return detectError_; }
    // The mesh with the roles as the Parts step has them (detection, the seam, the snapping).
    const character::CharacterMesh& setupMesh() const;

    // What a fit gives the document (FitCharacterCommand swaps it in and out, so a fit and a
    // refit are undo steps): the scene with its file, mesh and deformer, and the mesh in head
    // space. setup() is not part of it: the user's roles and landmarks stay as they are.
    struct Fit {
        render::CharacterScene scene;
        std::vector<std::vector<glm::vec3>> restHead;
    };
    static Fit makeFit(character::CharacterFile file, character::CharacterMesh mesh,
                       const std::string& meshPath);
    void swapFit(Fit& other);
    // Changes with every swapFit (what the viewport's copies of the mesh are keyed by).
    std::uint64_t fitRevision() const { return fitRevision_; }

    const std::string& path() const { return path_; }
    const std::string& meshPath() const { return meshPath_; }
    const render::CharacterScene& scene() const { return scene_; }
    // The file as last read or saved (its library is the one the editor opened, not edits).
    const character::CharacterFile& file() const { return *scene_.file; }
    // True when the mesh was found elsewhere than the file said: saving writes the new path.
    bool meshMoved() const { return meshMoved_; }

    // Poses the mesh for a deformed head net (head space, nu*nv); nothing before the first fit.
    void pose(const std::vector<glm::dvec3>& net);
    // Per part, its rest positions in head space (the renderer's rest).
    const std::vector<std::vector<glm::vec3>>& restHead() const { return restHead_; }
    // Per part, its positions as last posed in head space (the rest for parts that never move).
    const std::vector<std::vector<glm::vec3>>& shownHead() const { return shownHead_; }
    std::uint64_t poseRevision() const { return poseRevision_; }

    // The parts' roles and the landmarks as the user confirms them (the Parts and Landmarks
    // steps): changed only through character_commands.hpp's Commands on the document's undo
    // stack, saved with the file. The deformer keeps the roles of the last fit until a refit.
    CharacterSetup& setup() { return setup_; }
    const CharacterSetup& setup() const { return setup_; }

    // setup() as JSON for the recovery file ({"mesh": absolute path, "fitted": bool, "roles":
    // [...], "landmarks": {name: [x, y, z]}, "seam_upper": [...], "seam_lower": [...]}; a
    // character not fitted yet is made again from "mesh"), and back: restoreSetup takes what
    // setupJson wrote (for this mesh: as many roles as parts) and returns "" or why not.
    std::string setupJson() const;
    std::string restoreSetup(const std::string& json);

    // The skin under a view ray (head space), as (u, v) on the head's surface through the
    // bind; nullopt when the ray misses the skin or hits it outside the face.
    std::optional<character::SurfacePoint> pick(const Ray& ray) const;

    // A fit-space point (a landmark) in the head space the viewport shows.
    glm::dvec3 fitToHead(const glm::dvec3& fit) const;
    // The rest skin under a view ray (head space), as a fit-space point: where a dragged
    // landmark snaps to. nullopt when the ray misses the skin.
    std::optional<glm::dvec3> pickRestSkin(const Ray& ray) const;

    // Whether the rest skin hides head-space point `point` from `eye` (the Landmarks step's
    // occlusion: its mesh is drawn at rest). A point on the skin itself is not hidden by it.
    bool restSkinHides(const glm::dvec3& eye, const glm::dvec3& point) const;

    // How far each skin vertex lies from the fitted surface (the Fit step's heat map), worked
    // out on the first call. Throws character::CharacterError (no head height).
    const character::FitDistances& fitDistances() const;

    // Writes the character file atomically at `path` (and makes it path()): the file's parts,
    // landmarks (setup()'s) and fit with `library`, the mesh's path relative to the new file's
    // folder.
    // "" on success, else the error (a character not fitted yet is refused: nothing to write).
    std::string save(const PoseLibrary& library, const std::string& path);

  private:
    CharacterDocument() = default;
    std::string path_, meshPath_, detectError_;
    bool meshMoved_ = false;
    render::CharacterScene scene_;
    CharacterSetup setup_;
    mutable std::optional<character::FitDistances> fitDistances_;
    std::vector<std::vector<glm::vec3>> restHead_, posedFit_, shownHead_, deltas_;
    std::uint64_t poseRevision_ = 0, fitRevision_ = 0;
    mutable std::optional<character::CharacterMesh> setupMesh_;
    mutable std::uint64_t setupMeshFor_ = ~std::uint64_t(0);
};

// File > New character from mesh…'s read (fromMesh) on a worker thread: Assimp in its child
// process, a glTF decoded, the landmarks found and the textures decoded take about a second,
// which the window's thread would spend frozen.
struct CharacterReadInput {
    std::string meshPath, characterPath;
    PoseLibrary library;  // the library the new character is made with
};
using CharacterReadJob = BackgroundJob<CharacterReadInput, std::unique_ptr<CharacterDocument>>;
std::unique_ptr<CharacterReadJob> startCharacterRead(CharacterReadInput input);

}  // namespace articula::editor
