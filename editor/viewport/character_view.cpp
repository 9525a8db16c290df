// The character in the viewport: the user's mesh, posed by the face shown (character_document:
// the head's net deformed onto it), lit and textured as `articula render --character` draws it
// (render/character_scene.hpp, one path); the head's surface and net drawn over it on request,
// and the heat map on that surface. Placing a muscle picks on the mesh's skin.
#include <algorithm>
#include <glm/vec2.hpp>

#include "articula/render/gl.hpp"
#include "articula/render/mesh_renderer.hpp"
#include "session/editor.hpp"

namespace articula::editor {

void Editor::drawCharacter(int w, int h) {
    const render::CharacterScene& scene = character_->scene();
    if (characterFitDrawn_ != character_->fitRevision()) {
        // Fitted (or the fit undone): another mesh in head space, another bind.
        characterRenderer_.reset();
        characterTint_.reset();
        characterHeat_.reset();
        characterFitDrawn_ = character_->fitRevision();
    }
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
    // The Landmarks step shows the rest pose: the landmarks are points of the rest skin.
    const bool rest = characterLandmarksShown();
    const std::uint64_t drawn = 2 * character_->poseRevision() + (rest ? 1 : 0);
    if (characterDrawn_ != drawn && scene.deformer) {
        const auto& shown = rest ? character_->restHead() : character_->shownHead();
        for (const int p : scene.deformer->movingPrimitives())
            characterRenderer_->setPositions(p, shown[p]);
        characterDrawn_ = drawn;
    }
    if (characterHeatShown()) {
        drawCharacterHeat(w, h);
        return;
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
        const auto& shown = character_->fitted() ? character_->shownHead() : character_->restHead();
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

// The Fit step: the shown mesh coloured by each vertex's distance to the fitted surface (blue
// none, red the largest), grey where it is not measured: the colours are a ramp texture
// looked up through per-vertex UVs, so the renderer needs nothing of its own.
void Editor::drawCharacterHeat(int w, int h) {
    if (!characterHeat_ || characterHeatFor_ != character_->poseRevision()) {
        const render::CharacterScene& scene = character_->scene();
        const character::FitDistances* d = nullptr;
        try {
            d = &character_->fitDistances();
        } catch (const std::exception& e) {
            setStatus(std::string("No heat map: ") + e.what());
        }
        characterHeat_ = std::make_unique<render::MeshRenderer>();
        constexpr int kRamp = 256;
        render::MeshTexture ramp{kRamp, 1, std::vector<std::uint8_t>(kRamp * 4, 255)};
        for (int k = 0; k < kRamp; ++k) {
            const float t = float(k - 2) / float(kRamp - 3);  // entries 0-1: unmeasured grey
            const glm::vec3 c = k < 2 ? glm::vec3(0.55f)
                                : t < 0.5f
                                    ? glm::mix(glm::vec3(0.15f, 0.35f, 0.95f),
                                               glm::vec3(0.95f, 0.90f, 0.20f), t * 2.0f)
                                    : glm::mix(glm::vec3(0.95f, 0.90f, 0.20f),
                                               glm::vec3(0.90f, 0.10f, 0.10f), t * 2.0f - 1.0f);
            for (int i = 0; i < 3; ++i) ramp.rgba[4 * k + i] = std::uint8_t(c[i] * 255.0f + 0.5f);
        }
        const int texture = characterHeat_->addTexture(ramp);
        const auto& shown = character_->shownHead();
        // Red at the max figure: the file's, which is fitDistances' own (one measure,
        // character/fit_distance.hpp).
        const double top = d && d->maxPercent > 0.0 ? d->maxPercent : 1.0;
        for (std::size_t k = 0; k < scene.scene.parts.size(); ++k) {
            const auto& p = scene.scene.parts[k];
            std::vector<glm::vec2> uv(shown[k].size(), glm::vec2(0.5f / kRamp, 0.5f));
            if (d && k < d->percent.size())
                for (std::size_t i = 0; i < uv.size() && i < d->percent[k].size(); ++i)
                    if (d->percent[k][i] >= 0.0f)
                        uv[i].x =
                            (2.5f + float(std::min(1.0, d->percent[k][i] / top)) * (kRamp - 3.0f)) /
                            kRamp;
            render::MeshMaterial m;
            m.texture = texture;
            m.doubleSided = p.material.doubleSided;
            characterHeat_->addPart({shown[k], {}, uv, p.triangles, m, p.closed});
        }
        characterHeatFor_ = character_->poseRevision();
    }
    characterHeat_->draw(view_.camera, w, h);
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
