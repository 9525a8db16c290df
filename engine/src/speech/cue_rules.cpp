#include "articula/speech/cue_rules.hpp"

#include <cmath>
#include <stdexcept>

namespace articula {
namespace {

struct FrameCue {
    long long first, end;  // frames [first, end)
    std::string value;
};

// Drops cues of no frame unless they are closures, then merges equal neighbours.
void dropEmptyAndMerge(std::vector<FrameCue>& cues, const std::string& closed) {
    std::vector<FrameCue> kept;
    for (FrameCue& c : cues) {
        if (c.end <= c.first && c.value != closed) {
            if (!kept.empty()) kept.back().end = std::max(kept.back().end, c.end);
            continue;
        }
        if (!kept.empty() && kept.back().value == c.value) {
            kept.back().end = std::max(kept.back().end, c.end);
            continue;
        }
        if (!kept.empty()) c.first = std::max(c.first, kept.back().end);
        kept.push_back(std::move(c));
    }
    cues = std::move(kept);
}

}  // namespace

CueTrack applyCueRules(const CueTrack& track, const CueRules& rules) {
    if (!track.set) throw std::invalid_argument("cue rules need a mouth set (rhubarb or oculus)");
    if (!(rules.fps > 0 && rules.fps <= 1000))
        throw std::invalid_argument("cue rules: fps must be in (0, 1000]");
    const double fps = rules.fps;
    const std::string idle(idleShape(*track.set)), closed(closedShape(*track.set));
    const double duration =
        std::max(track.duration, track.cues.empty() ? 0.0 : track.cues.back().end);
    const long long lastFrame = std::llround(duration * fps);
    if (lastFrame < 1) return track;  // shorter than half a frame: nothing to keep apart
    auto frameOf = [&](double t) { return std::min(lastFrame, std::llround(t * fps)); };

    // The whole track without gaps (they are idle), then without the shapes shorter than a
    // frame (not closures): each one's time is split between its neighbours at its middle.
    struct Span {
        double start, end;
        std::string value;
    };
    std::vector<Span> spans;
    double at = 0;
    for (const MouthCue& c : track.cues) {
        if (c.start > at) spans.push_back({at, c.start, idle});
        spans.push_back({std::max(at, c.start), c.end, c.value});
        at = std::max(at, c.end);
    }
    if (duration > at || spans.empty()) spans.push_back({at, duration, idle});
    std::vector<Span> longEnough;
    for (std::size_t k = 0; k < spans.size(); ++k) {
        const Span& s = spans[k];
        if (s.value == closed || (s.end - s.start) * fps >= 1 - 1e-9 || spans.size() == 1) {
            if (!longEnough.empty() && longEnough.back().value == s.value)
                longEnough.back().end = s.end;
            else
                longEnough.push_back(s);
            continue;
        }
        const double middle = 0.5 * (s.start + s.end);
        if (!longEnough.empty()) longEnough.back().end = middle;
        if (k + 1 < spans.size())
            spans[k + 1].start = longEnough.empty() ? s.start : middle;
        else if (!longEnough.empty())
            longEnough.back().end = s.end;
    }
    // A closure shorter than a frame (and the centisecond the writers round to) grows to it:
    // from the cue before it, the lips closing ahead of the burst, or from the one after it
    // when it opens the track. A neighbour left shorter than a frame goes, its rest to the
    // cue beyond it.
    const double minClosure = 1 / fps + (rules.snapToFrames ? 0.0 : 0.01);
    for (std::size_t k = 0; k < longEnough.size(); ++k) {
        Span& cl = longEnough[k];
        if (cl.value != closed || cl.end - cl.start >= minClosure - 1e-9) continue;
        if (k > 0) {
            cl.start = std::max(longEnough[k - 1].start, cl.end - minClosure);
            longEnough[k - 1].end = cl.start;
            if ((longEnough[k - 1].end - longEnough[k - 1].start) * fps < 1 - 1e-9) {
                if (k > 1)
                    longEnough[k - 2].end = cl.start;
                else
                    cl.start = longEnough[k - 1].start;
                longEnough.erase(longEnough.begin() + static_cast<long>(k - 1));
                --k;
            }
        } else if (k + 1 < longEnough.size()) {
            cl.end = std::min(longEnough[k + 1].end, cl.start + minClosure);
            longEnough[k + 1].start = cl.end;
            if ((longEnough[k + 1].end - longEnough[k + 1].start) * fps < 1 - 1e-9) {
                cl.end = longEnough[k + 1].end;
                longEnough.erase(longEnough.begin() + static_cast<long>(k + 1));
            }
        }
    }
    std::vector<Span> merged;
    for (Span& sp : longEnough) {
        if (!merged.empty() && merged.back().value == sp.value)
            merged.back().end = sp.end;
        else if (sp.end > sp.start)
            merged.push_back(std::move(sp));
    }
    if (!rules.snapToFrames) {
        CueTrack out;
        out.set = track.set;
        out.duration = track.duration;
        out.soundFile = track.soundFile;
        out.lowConfidence = track.lowConfidence;
        for (const Span& sp : merged)
            out.cues.push_back(MouthCue{sp.start, sp.end, sp.value, 0, 0, {}});
        return out;
    }
    std::vector<FrameCue> cues;
    for (const Span& s : merged) cues.push_back({frameOf(s.start), frameOf(s.end), s.value});
    cues.front().first = 0;
    cues.back().end = lastFrame;
    dropEmptyAndMerge(cues, closed);

    // A closure of no frame takes one: from the cue before it (the lips close ahead of the
    // burst), or, opening the track, from the cue after it. A neighbour left with no frame
    // goes; it is never a closure (neighbours differ after the merge, and closures kept
    // have a frame).
    for (std::size_t k = 0; k < cues.size(); ++k) {
        if (cues[k].value != closed || cues[k].end > cues[k].first) continue;
        if (cues[k].first > 0 && k > 0) {
            cues[k].first = cues[k].end - 1;
            cues[k - 1].end = cues[k].first;
            if (cues[k - 1].first > cues[k - 1].end) cues[k - 1].first = cues[k - 1].end;
        } else {
            cues[k].end = cues[k].first + 1;
            if (k + 1 < cues.size()) {
                cues[k + 1].first = cues[k].end;
                if (cues[k + 1].end < cues[k + 1].first) cues[k + 1].end = cues[k + 1].first;
            }
        }
    }
    dropEmptyAndMerge(cues, closed);
    // A closure grown past a neighbour that was itself a single frame: the merge above
    // dropped it, the closure's frames stand.

    // Frames back to seconds: the first centisecond at or after the frame's start (so the
    // writers' rounding to 0.01 s keeps the frame), the end the track's.
    auto timeOf = [&](long long frame) {
        if (frame >= lastFrame) return duration;
        const double t = static_cast<double>(frame) / fps;
        return std::min(
            duration,
            fps <= 100 ? std::ceil(static_cast<double>(frame) * 100.0 / fps - 1e-6) / 100.0 : t);
    };
    CueTrack out;
    out.set = track.set;
    out.duration = track.duration;
    out.soundFile = track.soundFile;
    out.lowConfidence = track.lowConfidence;
    for (const FrameCue& c : cues) {
        const double s = timeOf(c.first), e = timeOf(c.end);
        if (e > s) out.cues.push_back(MouthCue{s, e, c.value, 0, 0, {}});
    }
    return out;
}

}  // namespace articula
