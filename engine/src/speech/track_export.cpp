#include "articula/speech/track_export.hpp"

namespace articula {

TrackHeader makeTrackHeader(const PoseLibrary& library, const Timeline& timeline, double fps,
                            const std::string& fallbackName, bool withNet) {
    TrackHeader header;
    header.library = library.name.empty() ? fallbackName : library.name;
    header.fps = fps;
    header.duration = timeline.duration();
    header.blend = timeline.blend();
    for (const Muscle& m : library.muscles) header.muscles.push_back(m.name);
    header.net = withNet;
    return header;
}

std::size_t writeTrack(const Timeline& timeline, const PoseField& field, const MouthMeter* meter,
                       const TrackHeader& header, TrackWriter& writer) {
    writer.begin(header, timeline.sounds());
    const std::size_t frames = frameCount(timeline.duration(), header.fps);
    std::vector<PoseWeight> state;
    std::vector<glm::dvec3> net;
    for (std::size_t k = 0; k < frames; ++k) {
        TrackFrame frame;
        frame.t = frameTime(k, header.fps);
        frame.sound = timeline.soundAt(frame.t);
        frame.key = timeline.sounds()[frame.sound].sound.key;
        timeline.stateAt(frame.t, state);
        const std::vector<MuscleActivation> muscles = field.amplitudes(state);
        frame.muscles = muscles;
        if (meter || header.net) field.net(state, net);
        if (meter) {
            const MouthMetrics mouth = meter->measure(net);
            frame.mouthOpen = mouth.open;
            frame.mouthWidth = mouth.width;
            frame.protrusion = mouth.protrusion;
        }
        frame.net = net;
        writer.frame(frame);
    }
    writer.end();
    return frames;
}

}  // namespace articula
