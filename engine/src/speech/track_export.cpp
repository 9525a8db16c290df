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

std::size_t writeTrack(const Timeline& timeline, const PoseField& field, const TrackHeader& header,
                       TrackWriter& writer, const TrackOptions& options) {
    SamplerOptions sampling;
    sampling.landmarks = options.landmarks;
    sampling.landmarkPath = options.landmarkPath;
    sampling.net = header.net;
    FrameSampler sampler(timeline, field, sampling);
    writer.begin(header, timeline.sounds());
    const std::size_t frames = frameCount(timeline.duration(), header.fps);
    for (std::size_t k = 0; k < frames; ++k) {
        sampler.sample(frameTime(k, header.fps));
        TrackFrame frame;
        frame.t = sampler.time();
        frame.sound = sampler.sound();
        frame.key = sampler.timedSound().sound.key;
        frame.muscles = sampler.amplitudes();
        frame.mouthOpen = sampler.mouth().open;
        frame.mouthWidth = sampler.mouth().width;
        frame.protrusion = sampler.mouth().protrusion;
        frame.net = sampler.net();
        writer.frame(frame);
    }
    writer.end();
    return frames;
}

}  // namespace articula
