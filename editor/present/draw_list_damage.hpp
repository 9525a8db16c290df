#pragma once
// ImGui's draw lists turned into the damage layers of ui_damage.hpp, and ImGui drawn only
// inside a damaged rectangle: the ImGui half of drawing only what changed (main.cpp).
#include <imgui.h>

#include <cstdint>
#include <string>
#include <vector>

#include "present/ui_damage.hpp"

namespace articula::editor {

// ImGui's draw lists as damage layers (ui_damage.hpp), in framebuffer pixels, each with where
// it differs from the same list's last frame: ImGui's vertices are absolute positions, so a
// changed label changes only its own glyphs' vertices (the ones after it keep theirs, even
// when the label's length changes), and a moved playhead only its own.
class DrawListDamage {
  public:
    std::vector<DamageLayer> layers(const ImDrawData& dd);

  private:
    struct Command {
        ImVec4 clip;
        ImTextureID texture;
        bool callback;
        unsigned vertexOffset;
    };
    struct Memory {
        std::string name;
        std::vector<ImDrawVert> vertices;
        std::vector<ImDrawIdx> indices;
        std::vector<Command> commands;
    };

    static bool same(const ImDrawVert& a, const ImDrawVert& b);

    static std::uint64_t hash(const Memory& m);

    // Where vertices [from, to) may draw: their box (a pixel wider, for anti-aliasing) inside
    // the union of the list's clip rectangles.
    DamageRect bounds(const Memory& m, std::size_t from, std::size_t to) const;

    // Where the triangles that use a changed vertex were and are, a rectangle per run of such
    // triangles (the playhead, a label, a highlighted segment: a few small rectangles rather
    // than the box around them all). Changed vertices: those that differ when the count is the
    // same, else those between the longest common prefix and suffix. Nothing (meaning: all of
    // it) when the commands differ, or the indices do while no vertex did.
    std::vector<DamageRect> changedRun(const Memory& last, const Memory& now) const;

    // A box of ImGui coordinates as pixels, a pixel wider (anti-aliasing), inside the list's
    // clip rectangles.
    DamageRect toPixels(const DamageRect& box, const Memory& m) const;

    std::vector<Memory> last_;
    ImVec2 scale_{1, 1}, origin_{0, 0};
};

// Draws ImGui's frame only inside r (framebuffer pixels): every command's clip rectangle is
// narrowed to it for the call, then restored.
void renderImGuiInside(const DamageRect& r);

}  // namespace articula::editor
