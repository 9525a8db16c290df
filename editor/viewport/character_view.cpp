// The character in the viewport: the user's mesh, posed by the face shown (character_document:
// the head's net deformed onto it), lit and textured as `articula render --character` draws it
// (render/character_scene.hpp, one path); the head's surface and net drawn over it on request,
// and the heat map on that surface. Placing a muscle picks on the mesh's skin.
#include "articula/render/gl.hpp"
#include "articula/render/mesh_renderer.hpp"
#include "session/editor.hpp"

namespace articula::editor {

void Editor::drawCharacter(int w, int h) {
    const render::CharacterScene& scene = character_->scene();
    if (!characterRenderer_) {
        characterRenderer_ = std::make_unique<render::MeshRenderer>();
        for (const auto& texture : scene.scene.textures) characterRenderer_->addTexture(texture);
        const auto& rest = character_->restHead();
        for (std::size_t k = 0; k < scene.scene.parts.size(); ++k) {
            const auto& p = scene.scene.parts[k];
            characterRenderer_->addPart(
                {rest[k], p.normals, p.uvs, p.triangles, p.material, p.closed});
        }
        characterDrawn_ = ~std::uint64_t(0);
    }
    if (characterDrawn_ != character_->poseRevision()) {
        const auto& shown = character_->shownHead();
        for (const int p : scene.deformer->movingPrimitives())
            characterRenderer_->setPositions(p, shown[p]);
        characterDrawn_ = character_->poseRevision();
    }
    if (!characterTinted()) {
        characterRenderer_->draw(view_.camera, w, h);
        return;
    }
    // The Parts step: the shown positions, each part flat in its role's colour, rebuilt when a
    // role or the pose changes (a still step: no playback to keep up with).
    const CharacterSetup& setup = character_->setup();
    const std::uint64_t key = setup.revision * 1000003u + character_->poseRevision();
    if (!characterTint_ || characterTintFor_ != key) {
        characterTint_ = std::make_unique<render::MeshRenderer>();
        const auto& shown = character_->shownHead();
        for (std::size_t k = 0; k < scene.scene.parts.size(); ++k) {
            const auto& p = scene.scene.parts[k];
            render::MeshMaterial m;
            const glm::vec3 c =
                k < setup.roles.size() ? partRoleTint(setup.roles[k]) : glm::vec3(0.5f);
            m.baseColour = {c.r, c.g, c.b, 1.0f};
            m.doubleSided = p.material.doubleSided;
            characterTint_->addPart({shown[k], {}, {}, p.triangles, m, p.closed});
        }
        characterTintFor_ = key;
    }
    characterTint_->draw(view_.camera, w, h);
}

bool Editor::characterTinted() const {
    return character_ && panel_ == Panel::Parts;
}

std::optional<GridPosition> Editor::pickCharacterGrid(ImVec2 mouse) const {
    const auto uv = character_->pick(viewRay(mouse));
    if (!uv) return std::nullopt;
    return gridPositionAt(doc_.library().head.spec, uv->u, uv->v);
}

}  // namespace articula::editor
