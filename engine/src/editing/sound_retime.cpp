#include "articula/editing/sound_retime.hpp"

#include <algorithm>
#include <cmath>

#include "articula/editing/library_commands.hpp"

namespace articula {

PauseKind pauseKindOf(const std::string& text) {
    for (const char* s : {".", "!", "?", "\u2026"})
        if (text.find(s) != std::string::npos) return PauseKind::Sentence;
    for (const char* s : {",", ";", ":", "-", "\u2014", "\u2013", "\u2012", "\u2015"})
        if (text.find(s) != std::string::npos) return PauseKind::Comma;
    return PauseKind::Word;
}

Retime retimeSound(const PoseLibrary& library, const Timeline& timeline, std::size_t index,
                   double newEnd, double rate) {
    Retime out;
    if (index >= timeline.sounds().size()) {
        out.whyNot = "There is no sound " + std::to_string(index) + " on the timeline.";
        return out;
    }
    if (!(rate > 0.0) || !std::isfinite(rate) || !std::isfinite(newEnd)) {
        out.whyNot = "The retiming needs a finite end and a rate > 0.";
        return out;
    }
    const TimedSound& ts = timeline.sounds()[index];
    out.seconds = std::clamp((newEnd - ts.start) * rate, kMinRetimedDuration, kMaxRetimedDuration);
    switch (ts.sound.kind) {
        case Sound::Kind::Rest:
            out.whyNot = "The rest at the start and the end is not part of the library.";
            return out;
        case Sound::Kind::Letter: {
            if (ts.sound.pose < 0 || ts.sound.pose >= int(library.poses.size())) {
                out.whyNot = "The sound has no pose in this library.";
                return out;
            }
            out.target = library.poses[ts.sound.pose].key;
            out.command = makeSetPoseDuration(out.target, out.seconds);
            return out;
        }
        case Sound::Kind::Pause: {
            LibraryMetadata m = metadataOf(library);
            switch (pauseKindOf(ts.sound.text)) {
                case PauseKind::Word:
                    m.pauses.word = out.seconds;
                    out.target = "word pause";
                    break;
                case PauseKind::Comma:
                    m.pauses.comma = out.seconds;
                    out.target = "comma pause";
                    break;
                case PauseKind::Sentence:
                    m.pauses.sentence = out.seconds;
                    out.target = "sentence pause";
                    break;
            }
            out.command = makeSetLibraryMetadata(m);
            return out;
        }
    }
    return out;
}

}  // namespace articula
