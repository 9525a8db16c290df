#pragma once
// The bind and the deformer (docs/CHARACTER.md, "Bind"): every moving vertex of the skin gets
// (u, v, offset in the surface's local frame) on the fitted surface; a pose moves it by the
// posed minus the rest evaluation of that same binding (exactly 0.0 at rest), times a falloff
// that is exactly 0 outside the face. Upper-lip vertices bind only above the surface's lip line,
// lower-lip ones only below; the mouth interior blends the two lips' motion; lower teeth (and
// tongue) move rigidly with the jaw; everything else stays.
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/character_mesh.hpp"
#include "articula/head/muscle_field.hpp"

namespace articula::character {

// One morph target to make: a mix of the library's poses (by key) plus, optionally, muscle
// activations of its own (ARKit-style shapes built from muscles).
struct TargetSpec {
    std::string name;
    std::vector<std::pair<std::string, double>> poses;  // pose key -> weight
    std::map<std::string, MuscleActivation> muscles;    // muscle name -> amplitudes
};

class Deformer {
  public:
    // Binds `mesh` (roles set) to the character's fitted head. Throws CharacterError.
    Deformer(const CharacterFile& character, const CharacterMesh& mesh);

    // Evaluates each spec; unknown pose keys or muscle names throw CharacterError naming them.
    MorphTargets targets(const std::vector<TargetSpec>& specs) const;

    // One frame of a pose mix: per moving primitive (as movingPrimitives()), a delta per
    // vertex in the fit space, into `out` (resized; no allocation once sized).
    void deform(std::span<const PoseWeight> mix, std::vector<std::vector<glm::vec3>>& out) const;
    // The same for an already deformed head net (x, y, z, head space, nu*nv).
    void deformNet(const std::vector<glm::dvec3>& net,
                   std::vector<std::vector<glm::vec3>>& out) const;

    // Indices into mesh.primitives of the primitives that can move (skin with bound vertices,
    // lower teeth).
    const std::vector<int>& movingPrimitives() const { return moving_; }
    const PoseField& field() const { return field_; }
    std::size_t boundVertices() const;

  private:
    struct Bound {
        std::uint32_t vertex;
        float u, v;
        glm::vec3 offset;  // in (du, n x du, n) of the rest surface
        float weight;      // falloff, (0, 1]
    };
    struct Blended {  // the mouth interior: a mix of two lip points' motion
        std::uint32_t vertex;
        float u, vUpper, vLower, t, weight;
    };
    struct Moving {
        int primitive;
        bool rigidJaw;
        std::vector<Bound> bound;
        std::vector<Blended> blended;
        std::vector<glm::vec3> rest;  // rigid parts: positions (fit space)
        glm::mat3 toAccessor;
    };
    void evaluate(const std::vector<glm::dvec3>& net,
                  std::vector<std::vector<glm::vec3>>& out) const;

    const CharacterFile* character_;
    PoseField field_;
    std::vector<glm::dvec3> restNet_;
    std::vector<Moving> parts_;
    std::vector<int> moving_;
    std::vector<std::pair<float, float>> jawSamples_;  // (u, v) the jaw's rigid motion is fitted to
};

}  // namespace articula::character
