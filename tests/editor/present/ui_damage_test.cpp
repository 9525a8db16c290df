// What a frame must draw again: the layers' changes against the last frame, the rectangles
// always redrawn, and the cases that redraw everything.
#include "present/ui_damage.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace articula::editor {
namespace {

constexpr float kW = 1280, kH = 720;

DamageLayer layer(const char* name, std::uint64_t hash, DamageRect bounds,
                  std::vector<DamageRect> changed = {}) {
    return {name, hash, bounds, std::move(changed)};
}

TEST(UiDamage, FirstFrameAndForcedFramesAreFull) {
    UiDamage d;
    const std::vector<DamageLayer> layers = {layer("Library", 1, {0, 20, 290, 460})};
    EXPECT_TRUE(d.update(layers, {}, kW, kH, false).full) << "nothing is on screen yet";
    EXPECT_FALSE(d.update(layers, {}, kW, kH, false).full);
    EXPECT_TRUE(d.update(layers, {}, kW, kH, true).full) << "forced (the window was exposed)";
    EXPECT_TRUE(d.update(layers, {}, kW, 700, false).full) << "resized";
}

TEST(UiDamage, UnchangedLayersDrawNothingButTheAlwaysRectangles) {
    UiDamage d;
    const std::vector<DamageLayer> layers = {layer("Library", 1, {0, 20, 290, 460}),
                                             layer("Inspector", 2, {940, 20, 1280, 460})};
    d.update(layers, {}, kW, kH, false);
    const DamageRect canvas{298.4f, 104.2f, 931.6f, 454.5f};
    const Damage next = d.update(layers, {&canvas, 1}, kW, kH, false);
    ASSERT_FALSE(next.full);
    ASSERT_EQ(next.rects.size(), 1u);
    EXPECT_EQ(next.rects[0], (DamageRect{298, 104, 932, 455})) << "widened to whole pixels";
    EXPECT_TRUE(d.update(layers, {}, kW, kH, false).rects.empty());
}

TEST(UiDamage, AChangedLayerIsDamageWhereItWasAndWhereItIs) {
    UiDamage d;
    d.update(std::vector{layer("Status", 1, {0, 700, 400, 720})}, {}, kW, kH, false);
    const Damage next =
        d.update(std::vector{layer("Status", 2, {0, 700, 600, 720})}, {}, kW, kH, false);
    ASSERT_FALSE(next.full);
    ASSERT_EQ(next.rects.size(), 1u) << "the old rectangle lies inside the new: one";
    EXPECT_EQ(next.rects[0], (DamageRect{0, 700, 600, 720}));
}

TEST(UiDamage, AKnownChangedRunIsAllThatIsDamaged) {
    UiDamage d;
    d.update(std::vector{layer("Inspector", 1, {940, 20, 1280, 460})}, {}, kW, kH, false);
    const Damage next =
        d.update(std::vector{layer("Inspector", 2, {940, 20, 1280, 460}, {{947, 155, 1186, 209}})},
                 {}, kW, kH, false);
    ASSERT_FALSE(next.full);
    ASSERT_EQ(next.rects.size(), 1u);
    EXPECT_EQ(next.rects[0], (DamageRect{947, 155, 1186, 209}));
}

TEST(UiDamage, NewOrReorderedLayersAndLargeDamageAreFull) {
    UiDamage d;
    const std::vector<DamageLayer> two = {layer("A", 1, {0, 0, 100, 100}),
                                          layer("B", 1, {200, 0, 300, 100})};
    d.update(two, {}, kW, kH, false);
    EXPECT_TRUE(d.update(std::vector{two[1], two[0]}, {}, kW, kH, false).full) << "reordered";
    d.update(two, {}, kW, kH, false);
    std::vector<DamageLayer> popup = two;
    popup.push_back(layer("##Popup", 1, {50, 50, 150, 150}));
    EXPECT_TRUE(d.update(popup, {}, kW, kH, false).full) << "a popup opened";
    d.update(two, {}, kW, kH, false);
    const DamageRect most{0, 0, kW, kH * 0.9f};
    EXPECT_TRUE(d.update(two, {&most, 1}, kW, kH, false).full) << "90% of the window";
}

TEST(UiDamage, RectanglesMergeOnlyWhereTheUnionAddsNoPixels) {
    // Nested: one.
    EXPECT_EQ(mergeOverlapping({{0, 0, 100, 100}, {10, 10, 20, 20}}),
              (std::vector<DamageRect>{{0, 0, 100, 100}}));
    // Mostly overlapping: their union.
    EXPECT_EQ(mergeOverlapping({{0, 0, 100, 100}, {0, 10, 100, 110}}),
              (std::vector<DamageRect>{{0, 0, 100, 110}}));
    // A thin overlap of two far-apart boxes (an L): kept apart, the overlap drawn twice.
    EXPECT_EQ(mergeOverlapping({{0, 0, 1000, 10}, {990, 0, 1000, 700}}).size(), 2u);
    // Touching edges do not overlap; empty ones go.
    EXPECT_EQ(mergeOverlapping({{0, 0, 10, 10}, {10, 0, 20, 10}, {5, 5, 5, 9}}).size(), 2u);
}

}  // namespace
}  // namespace articula::editor
