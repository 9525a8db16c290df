// The timeline's zoom and pan (timeline_view.hpp): fitted by default and following the
// timeline, zoom about the cursor's time, pan and reveal clamped to the timeline.
#include "session/timeline_view.hpp"

#include <gtest/gtest.h>

namespace articula::editor {
namespace {

TEST(TimelineView, FittedShowsTheWholeTimelineAndFollowsIt) {
    TimelineView v;
    EXPECT_TRUE(v.fitted());
    EXPECT_EQ(v.window(3.0).start, 0.0);
    EXPECT_EQ(v.window(3.0).end, 3.0);
    EXPECT_EQ(v.window(5.0).end, 5.0);
}

TEST(TimelineView, ZoomKeepsTheTimeUnderTheCursorInPlace) {
    TimelineView v;
    v.zoom(2.0, 1.5, 4.0);  // 1.5 s is at 37.5 % of [0, 4)
    const TimelineView::Window w = v.window(4.0);
    EXPECT_FALSE(v.fitted());
    EXPECT_DOUBLE_EQ(w.span(), 2.0);
    EXPECT_DOUBLE_EQ((1.5 - w.start) / w.span(), 0.375);
    // Zoom in and out again about the same time: the same window.
    v.zoom(TimelineView::kWheelFactor, 1.5, 4.0);
    v.zoom(1.0 / TimelineView::kWheelFactor, 1.5, 4.0);
    EXPECT_NEAR(v.window(4.0).start, w.start, 1e-12);
    EXPECT_NEAR(v.window(4.0).span(), 2.0, 1e-12);
}

TEST(TimelineView, ZoomStopsAtTheLimitsAndOutFarEnoughFits) {
    TimelineView v;
    for (int k = 0; k < 100; ++k) v.zoom(2.0, 1.0, 4.0);
    EXPECT_NEAR(v.window(4.0).span(), TimelineView::kMinSpan, 1e-12);
    for (int k = 0; k < 100; ++k) v.zoom(0.5, 1.0, 4.0);
    EXPECT_TRUE(v.fitted());
    // Near an end the window stays inside the timeline.
    v.zoom(4.0, 3.99, 4.0);
    EXPECT_LE(v.window(4.0).end, 4.0);
    EXPECT_GE(v.window(4.0).start, 0.0);
    v.zoom(0.0, 1.0, 4.0);  // nonsense factors are ignored
    EXPECT_DOUBLE_EQ(v.window(4.0).span(), 1.0);
}

TEST(TimelineView, PanIsClampedAndFitUndoesTheZoom) {
    TimelineView v;
    v.pan(1.0, 4.0);
    EXPECT_TRUE(v.fitted());  // nothing to pan when it all shows
    v.zoom(4.0, 0.0, 4.0);
    EXPECT_DOUBLE_EQ(v.window(4.0).start, 0.0);
    v.pan(0.5, 4.0);
    EXPECT_DOUBLE_EQ(v.window(4.0).start, 0.5);
    v.pan(-10.0, 4.0);
    EXPECT_DOUBLE_EQ(v.window(4.0).start, 0.0);
    v.pan(10.0, 4.0);
    EXPECT_DOUBLE_EQ(v.window(4.0).end, 4.0);
    // A timeline that got shorter keeps the window inside it.
    EXPECT_DOUBLE_EQ(v.window(2.0).end, 2.0);
    v.fit();
    EXPECT_EQ(v.window(4.0).span(), 4.0);
}

TEST(TimelineView, RevealPagesToThePlayhead) {
    TimelineView v;
    v.zoom(4.0, 0.0, 4.0);  // [0, 1)
    v.reveal(0.5, 4.0);
    EXPECT_DOUBLE_EQ(v.window(4.0).start, 0.0);
    v.reveal(1.2, 4.0);
    EXPECT_DOUBLE_EQ(v.window(4.0).start, 1.2);
    v.reveal(1.1, 4.0);
    EXPECT_NEAR(v.window(4.0).end, 1.1, 1e-12);
}

}  // namespace
}  // namespace articula::editor
