#pragma once
// Which parts of the window a frame must draw again. llvmpipe pays for every pixel and
// triangle of every frame; during playback only the viewport, the timeline and the status bar
// change, while the library, the inspector and the menu bar draw the same triangles again.
// Each frame is described as layers (one per ImGui draw list, in drawing order: a name, a hash
// of everything it draws, the rectangle it may touch); a layer whose hash changed is damage
// where it was and where it is, and so are the rectangles the caller always redraws (the 3D
// viewport). Window-free: the editor turns ImGui's draw data into layers.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace articula::editor {

struct DamageRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels, y down, [x0, x1) x [y0, y1)
    bool empty() const { return x1 <= x0 || y1 <= y0; }
    float area() const { return empty() ? 0.0f : (x1 - x0) * (y1 - y0); }
    bool operator==(const DamageRect&) const = default;
};

struct DamageLayer {
    std::string name;
    std::uint64_t hash = 0;
    DamageRect bounds;
    // Where it differs from its last frame, when its maker knows better than "all of it"
    // (ImGui: the changed run of vertices); used only when the hash changed.
    std::vector<DamageRect> changed;
};

struct Damage {
    bool full = true;               // draw everything
    std::vector<DamageRect> rects;  // otherwise these, disjoint, inside the window
};

class UiDamage {
  public:
    // This frame's layers against the last frame's. Full when forced, on the first frame, when
    // the window's size or the layers' names or order changed, or when the damage would cover
    // most of the window anyway (one pass is cheaper than several).
    Damage update(std::span<const DamageLayer> layers, std::span<const DamageRect> always,
                  float width, float height, bool forceFull);

  private:
    std::vector<DamageLayer> last_;
    float width_ = -1, height_ = -1;
};

// Merges rectangles into their union where that adds no pixels (one contains the other, or
// they overlap enough), until no such pair is left. Others may overlap: drawing a pixel twice
// costs less than drawing a large union once.
std::vector<DamageRect> mergeOverlapping(std::vector<DamageRect> rects);

}  // namespace articula::editor
