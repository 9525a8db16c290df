// Lip-sync cue files (speech/cue_reader.hpp: Rhubarb TSV, XML and JSON, Moho/Papagayo .dat,
// Papagayo .pgo, our START END KEY lines), told apart by their content. The input is
//   <fps byte> <file>
// where the fps byte picks the .dat frame rate (Moho's files do not say). readCueFile reads a
// track or throws a located CueError; a track read is in time order, not overlapping, with
// finite times inside its duration and each cue's place inside the file. It is then spoken
// as `render --cues` does (CueSource through the pipeline) with the shipped ru.json: cues the
// library cannot speak are refused by a CueError too, and the timeline's times stay finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "articula/library/library_io.hpp"
#include "articula/speech/cue_reader.hpp"
#include "articula/speech/pipeline.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace articula;

using fuzz::shippedLibrary;

void check(bool condition) {
    if (!condition) std::abort();
}

void checkTrack(const CueTrack& track, std::string_view bytes) {
    check(std::isfinite(track.duration) && track.duration >= 0);
    double previousEnd = 0;
    for (const MouthCue& c : track.cues) {
        check(std::isfinite(c.start) && std::isfinite(c.end) && c.start >= 0 && c.end > c.start);
        check(c.start >= previousEnd - 1e-9 && c.end <= track.duration + 1e-9);
        check(!c.value.empty());
        check(!c.pointer.empty() || c.offset + c.length <= bytes.size());
        if (track.set) check(isMouthShape(*track.set, c.value));
        previousEnd = c.end;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    static constexpr double kFps[8] = {24, 25, 30, 1, 1000, 0.001, 23.976, 0};
    const double fps = kFps[data[0] & 7];
    const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        checkTrack(readCueFile(bytes, fps), bytes);
    } catch (const CueError& e) {
        check(!e.message().empty() && !cueErrorMessage("f.tsv", e).empty());
        return 0;
    }
    SpeechOptions options;
    options.source = SoundSourceKind::Cues;
    options.cueFps = fps;
    options.blend = static_cast<BlendMode>((data[0] >> 3) & 3);
    try {
        const Speech speech = speak(bytes, shippedLibrary(), options);
        for (const TimedSound& s : speech.timeline.sounds())
            check(std::isfinite(s.start) && std::isfinite(s.end) && s.end >= s.start);
        std::vector<PoseWeight> state;
        speech.timeline.stateAt(speech.timeline.duration() * 0.5, state);
    } catch (const CueError& e) {
        check(!e.message().empty());
    } catch (const std::invalid_argument&) {
        // Limits (a track too long for the timeline's documented bounds) are refused by name.
    }
    return 0;
}
