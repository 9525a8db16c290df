#pragma once
// What part of the timeline the canvas shows: the zoom and pan of the Timeline panel. View
// state only: never undoable, never saved with the library (docs/EDITOR.md, "Zoom and pan").
//
// Fitted (the default, Fit, Home, F) the view is the whole timeline, and follows it when its
// length changes. Zoomed, it is a window [start, start + span) of seconds, kept inside
// [0, duration]: zooming is about a time that stays under the cursor, panning moves the
// window by seconds (a wheel notch: a tenth of the span). The span is at least kMinSpan and at
// most the duration (zooming out that far fits again).
namespace articula::editor {

class TimelineView {
  public:
    static constexpr double kMinSpan = 0.05;      // seconds across the canvas at most zoom
    static constexpr double kWheelFactor = 1.25;  // the span shrinks by this a notch in
    static constexpr double kPanPerNotch = 0.1;   // of the span, a notch of pan

    // The seconds shown, [start, end), for a timeline `duration` s long (> 0).
    struct Window {
        double start = 0.0, end = 1.0;
        double span() const { return end - start; }
    };
    Window window(double duration) const;

    bool fitted() const { return fitted_; }
    void fit() { fitted_ = true; }
    // Zooms by `factor` (> 1: in, < 1: out) keeping the time `at` where it is on the canvas.
    void zoom(double factor, double at, double duration);
    // Moves the window by `seconds` (> 0: later), clamped to the timeline.
    void pan(double seconds, double duration);
    // Makes `t` visible (the playhead while playing): past the end the next page starts at
    // it, before the start the window ends at it; unchanged where it is already visible.
    void reveal(double t, double duration);

  private:
    void set(double start, double span, double duration);
    bool fitted_ = true;
    double start_ = 0.0, span_ = 1.0;
};

}  // namespace articula::editor
