#pragma once
// The bind and the deformer (docs/CHARACTER.md, "Bind"): every moving vertex of the skin gets
// (u, v, offset in the surface's local frame) on the fitted surface; a pose moves it by the
// posed minus the rest evaluation of that same binding (exactly 0.0 at rest), times a falloff
// that is exactly 0 outside the face. Upper-lip vertices bind only above the surface's lip line,
// lower-lip ones only below; the mouth interior blends the two lips' motion; lower teeth (and
// tongue) move rigidly with the jaw; everything else stays.
#include <array>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/character_mesh.hpp"
#include "articula/character/face_fit.hpp"
#include "articula/character/viseme_sets.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/surface/bspline_basis.hpp"
#include "articula/surface/bspline_surface.hpp"

namespace articula::character {

// One morph target to make: a mix of the library's poses (by key) plus, optionally, muscle
// activations of its own (ARKit-style shapes built from muscles).
struct TargetSpec {
    std::string name;
    std::vector<std::pair<std::string, double>> poses;  // pose key -> weight
    std::map<std::string, MuscleActivation> muscles;    // muscle name -> amplitudes
    TargetSide side = TargetSide::Both;
};

class Deformer {
  public:
    // Binds `mesh` (roles set) to the character's fitted head; both must outlive the deformer.
    // Throws CharacterError.
    // Lifetime: the deformer keeps pointers into both (the library, the fit, each primitive's
    // positions) and copies neither: moving or destroying either while the deformer lives
    // leaves it dangling (hold them by unique_ptr, as render/character_scene.hpp does).
    Deformer(const CharacterFile& character, const CharacterMesh& mesh);
    // Copying or moving a deformer would keep those pointers, not re-bind: not offered.
    Deformer(const Deformer&) = delete;
    Deformer& operator=(const Deformer&) = delete;

    // Evaluates each spec; unknown pose keys or muscle names throw CharacterError naming them.
    MorphTargets targets(const std::vector<TargetSpec>& specs) const;
    // The viseme sets' recipes (viseme_sets.hpp): each recipe's pose, on one side of the face
    // for Left/Right (a smooth ramp across the midline, 1 on that side, 0 on the other).
    MorphTargets targets(const std::vector<TargetRecipe>& recipes) const;

    // One frame of a pose mix: per moving primitive (as movingPrimitives()), a delta per
    // vertex in the fit space, into `out` (resized; no allocation once sized).
    void deform(std::span<const PoseWeight> mix, std::vector<std::vector<glm::vec3>>& out) const;
    // The same for an already deformed head net (x, y, z, head space, nu*nv).
    void deformNet(const std::vector<glm::dvec3>& net,
                   std::vector<std::vector<glm::vec3>>& out) const;

    // Indices into mesh.primitives of the primitives that can move (skin with bound vertices,
    // lower teeth).
    const std::vector<int>& movingPrimitives() const { return moving_; }

    // How a vertex can move under any pose: not at all, rigidly with the jaw (the lower teeth's
    // pieces wholly on it), or on its own (bound skin, a gum-and-tongue piece's soft band).
    // A drawing may simplify triangles whose vertices share Still or Jaw (edge collapses stay
    // valid under a motion shared by all of them), never Bends.
    enum class VertexMotion : std::uint8_t { Still, Jaw, Bends };
    // One per vertex of mesh.primitives[primitive] (every Still for a primitive that does not
    // move). Throws std::out_of_range for an index outside mesh.primitives.
    std::vector<VertexMotion> vertexMotion(int primitive) const;
    const PoseField& field() const { return field_; }
    std::size_t boundVertices() const;

  private:
    struct Stencil {  // the non-zero basis values at one (u, v) (floats: a frame reads many)
        int iu = 0, jv = 0;
        std::array<float, kMaxOrder> nu{}, dnu{}, mv{}, dmv{};
    };

  public:
    // Where a skin vertex sits on the rest surface: (u, v) and its offset in the local frame
    // (unit du, n x du, n), head units; the mouth interior's blended vertices have offset 0.
    struct SurfaceBinding {
        float u = 0, v = 0;
        glm::vec3 offset{0.0f};
    };

    // The binding of vertex `vertex` of mesh primitive `primitive`, or null when it is not a
    // bound skin vertex (outside the face's falloff, or not skin). The pointer lives as long as
    // the deformer.
    const SurfaceBinding* bindingOf(int primitive, std::uint32_t vertex) const;

  private:
    struct Moving {
        int primitive = -1, mesh = -1, primitiveIndex = -1;
        std::size_t vertexCount = 0;
        glm::mat3 toAccessor{1.0f};
        const std::vector<glm::vec3>* positions = nullptr;  // the mesh's (it outlives the deformer)
        bool rigidJaw = false;
        // Skin: bound vertices, their falloff, and their weights over the control points
        // (compressed rows: vertex k uses control[start[k] .. start[k + 1])).
        std::vector<std::uint32_t> vertices;
        std::vector<float> falloff;
        std::vector<SurfaceBinding> bindings;
        std::vector<std::uint32_t> start, control;
        std::vector<float> weight;
        // Lip vertices near the seam, for the contact (see Deformer::Contact).
        struct LipContact {
            std::uint32_t slot;  // index into vertices
            std::uint32_t sample;
            float share;  // +w upper lip, -w lower lip
        };
        std::vector<LipContact> contacts;
        std::vector<std::uint32_t> jawVertices;
        std::vector<glm::vec3> jawRest;  // their positions (fit space)
        std::vector<float> jawWeight;    // 1 on the jaw, less across a gum-and-tongue piece
    };
    Stencil stencil(double u, double v) const;
    void addStencil(std::vector<std::pair<int, float>>& out, double u, double v,
                    double share) const;
    void smoothWeights(const CharacterPrimitive& p, const std::vector<std::uint32_t>& vertices,
                       const std::vector<FaceRegion>& regions, double mouthMidX,
                       double mouthHalfWidth,
                       std::vector<std::vector<std::pair<int, float>>>& weights) const;
    glm::dvec3 place(const Stencil& s, const glm::dvec3& offset,
                     const std::vector<glm::dvec3>& net) const;
    void evaluate(const std::vector<glm::dvec3>& net,
                  std::vector<std::vector<glm::vec3>>& out) const;

    const CharacterFile* character_;
    const CharacterMesh* mesh_;
    PoseField field_;
    SurfaceSpec spec_;
    PeriodicBasis basisU_;
    ClampedBasis basisV_;
    std::vector<glm::dvec3> restNet_;
    std::vector<Moving> parts_;
    std::vector<int> moving_;
    // Lips do not pass through each other: at samples along the seam, how far the surface's
    // two contact rows cross beyond a light press (posed gap below -allowed) is taken back,
    // half from each lip, from the lip vertices near the seam. Zero at rest by construction.
    struct SeamSample {
        Stencil upper, lower;
        glm::dvec3 restUpper{0.0}, restLower{0.0};
        double restGap = 0;  // the mesh's own gap there (>= 0)
    };
    std::vector<SeamSample> seam_;
    double allowedPress_ = 0;          // mesh units: 0.4 % of the head height
    double closingTravel_ = 0;         // mesh units: 1.6 % of the head height
    std::vector<Stencil> jawSamples_;  // the lower face the jaw's motion is fitted to
    std::vector<glm::dvec3> jawRest_;
};

}  // namespace articula::character
