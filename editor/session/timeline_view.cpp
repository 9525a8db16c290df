#include "session/timeline_view.hpp"

#include <algorithm>
#include <cmath>

namespace articula::editor {

TimelineView::Window TimelineView::window(double duration) const {
    duration = std::max(duration, 1e-6);
    if (fitted_ || span_ >= duration) return {0.0, duration};
    const double start = std::clamp(start_, 0.0, duration - span_);
    return {start, start + span_};
}

void TimelineView::set(double start, double span, double duration) {
    duration = std::max(duration, 1e-6);
    if (!std::isfinite(start) || !std::isfinite(span)) return;
    if (span >= duration) {
        fitted_ = true;
        return;
    }
    span_ = std::max(span, std::min(kMinSpan, duration));
    start_ = std::clamp(start, 0.0, duration - span_);
    fitted_ = false;
}

void TimelineView::zoom(double factor, double at, double duration) {
    if (!(factor > 0) || !std::isfinite(factor)) return;
    const Window w = window(duration);
    const double span = std::max(w.span() / factor, std::min(kMinSpan, duration));
    // `at` keeps its fraction of the canvas.
    const double fraction = w.span() > 0 ? std::clamp((at - w.start) / w.span(), 0.0, 1.0) : 0.5;
    set(at - fraction * span, span, duration);
}

void TimelineView::pan(double seconds, double duration) {
    if (fitted_) return;
    const Window w = window(duration);
    set(w.start + seconds, w.span(), duration);
}

void TimelineView::reveal(double t, double duration) {
    if (fitted_) return;
    const Window w = window(duration);
    if (t < w.start)
        set(t - w.span(), w.span(), duration);
    else if (t > w.end)
        set(t, w.span(), duration);  // the next page, as Audacity scrolls
}

}  // namespace articula::editor
