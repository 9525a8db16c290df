#include "present/ui_damage.hpp"

#include <algorithm>
#include <cmath>

namespace articula::editor {
namespace {

constexpr float kFullShare = 0.85f;  // damage above this share of the window: draw it all

bool overlap(const DamageRect& a, const DamageRect& b) {
    return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

DamageRect unite(const DamageRect& a, const DamageRect& b) {
    return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// Clipped to the window and widened to whole pixels (the scissor and the copy are in pixels).
DamageRect clip(const DamageRect& r, float width, float height) {
    return {std::max(0.0f, std::floor(r.x0)), std::max(0.0f, std::floor(r.y0)),
            std::min(width, std::ceil(r.x1)), std::min(height, std::ceil(r.y1))};
}

}  // namespace

std::vector<DamageRect> mergeOverlapping(std::vector<DamageRect> rects) {
    std::erase_if(rects, [](const DamageRect& r) { return r.empty(); });
    for (bool merged = true; merged;) {
        merged = false;
        for (std::size_t i = 0; i < rects.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < rects.size(); ++j)
                if (overlap(rects[i], rects[j]) &&
                    unite(rects[i], rects[j]).area() <= rects[i].area() + rects[j].area()) {
                    rects[i] = unite(rects[i], rects[j]);
                    rects.erase(rects.begin() + std::ptrdiff_t(j));
                    merged = true;
                    break;
                }
    }
    return rects;
}

Damage UiDamage::update(std::span<const DamageLayer> layers, std::span<const DamageRect> always,
                        float width, float height, bool forceFull) {
    Damage d;
    bool sameLayers = layers.size() == last_.size();
    for (std::size_t k = 0; sameLayers && k < layers.size(); ++k)
        sameLayers = layers[k].name == last_[k].name;
    const bool full = forceFull || !sameLayers || width != width_ || height != height_;
    if (!full) {
        std::vector<DamageRect> rects(always.begin(), always.end());
        for (std::size_t k = 0; k < layers.size(); ++k)
            if (layers[k].hash != last_[k].hash || !(layers[k].bounds == last_[k].bounds)) {
                if (!layers[k].changed.empty()) {
                    rects.insert(rects.end(), layers[k].changed.begin(), layers[k].changed.end());
                } else {
                    rects.push_back(last_[k].bounds);
                    rects.push_back(layers[k].bounds);
                }
            }
        for (DamageRect& r : rects) r = clip(r, width, height);
        d.rects = mergeOverlapping(std::move(rects));
        float area = 0;
        for (const DamageRect& r : d.rects) area += r.area();
        d.full = area > kFullShare * width * height;
        if (d.full) d.rects.clear();
    }
    last_.assign(layers.begin(), layers.end());
    width_ = width;
    height_ = height;
    return d;
}

}  // namespace articula::editor
