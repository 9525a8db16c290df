// Text to motion at scale (issue 4, "Scale"): a 1 MB Russian text through text -> sounds ->
// timeline -> track, frames streamed to a null stream. Reports bytes/s of text and frames/s.
//
//   BM_TextToSounds/1MB         UTF-8 decode, case folding, longest match, pauses (bytes/s)
//   BM_TimelineBuild/1MB        laying the sounds out in time (bytes/s of text)
//   BM_TimelineState/<mode>     stateAt at every frame of the 1 MB timeline, 30 fps (frames/s)
//   BM_FrameFace                one frame's muscle amplitudes, deformed net and mouth
//                               measurements (what `say` computes per frame; frames/s)
//   BM_SayTrack/csv:<0|1>       the 1 MB pipeline as `articula say` runs it at 30 fps with
//                               amplitudes and JSON (0) or CSV (1), landmarks left out
//                               (bytes/s of text, frames/s)
//   BM_Say/1MB/<full_net|probes>  all of `say`, landmarks included, on the 1 MB text: the
//                               landmarks on the whole net (the old path) or from the probes;
//                               probes reports its speed-up over full_net in the same run
//   BM_FrameMouth/probes        one frame's mouth measurements from the probes (ns)
//
// The library is the shipped poses/ru.json when it loads, else a synthetic one on the default
// head with the same shape (33 letters, 8 muscles); the label says which.
#include <benchmark/benchmark.h>

#include <ctime>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>

#include "articula/head/head_model.hpp"
#include "articula/head/mouth_metrics.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/library/library_io.hpp"
#include "articula/speech/pipeline.hpp"
#include "articula/speech/text_to_sounds.hpp"
#include "articula/speech/timeline.hpp"
#include "articula/speech/track_export.hpp"
#include "articula/speech/track_writer.hpp"

namespace {

using namespace articula;

constexpr double kFps = 30.0;

class NullBuffer : public std::streambuf {
  protected:
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

PoseLibrary syntheticLibrary() {
    PoseLibrary lib;
    lib.name = "synthetic";
    lib.head = makeDefaultHead();
    const int mid = lib.head.midlineColumn();
    const char* names[] = {"jaw",      "upper_lip", "lower_lip", "corner_l",
                           "corner_r", "lip_push",  "cheek_l",   "cheek_r"};
    for (int m = 0; m < 8; ++m) {
        Muscle muscle;
        muscle.name = names[m];
        muscle.centerI = mid + (m % 3) - 1;
        muscle.centerJ = 8 + m % 4;
        muscle.sigma = 1.5;
        lib.muscles.push_back(muscle);
    }
    Pose rest;
    rest.key = "rest";
    lib.poses.push_back(rest);
    const std::string letters[] = {"а", "б", "в", "г", "д", "е", "ё", "ж", "з", "и", "й",
                                   "к", "л", "м", "н", "о", "п", "р", "с", "т", "у", "ф",
                                   "х", "ц", "ч", "ш", "щ", "ъ", "ы", "ь", "э", "ю", "я"};
    for (std::size_t k = 0; k < std::size(letters); ++k) {
        Pose pose;
        pose.key = letters[k];
        pose.keepsPrevious = letters[k] == "ь" || letters[k] == "ъ";
        if (!pose.keepsPrevious)
            for (std::size_t m = 0; m < 3; ++m)
                pose.muscles[names[(k + m) % 8]] =
                    MuscleActivation{0.01 * m, -0.02 * (k % 5), 0.005 * m, std::nullopt};
        lib.poses.push_back(pose);
    }
    return lib;
}

struct Workload {
    PoseLibrary library;
    std::string label;
    std::string text;
};

const Workload& workload() {
    static const Workload w = [] {
        Workload out;
        const LoadResult loaded = loadLibrary(defaultLibraryPath());
        if (loaded.ok()) {
            out.library = *loaded.library;
            out.label = "ru.json";
        } else {
            out.library = syntheticLibrary();
            out.label = "synthetic";
        }
        const std::string paragraph =
            "Мама мыла раму. Съешь же ещё этих мягких французских булок, да выпей чаю!\n"
            "Широкая электрификация южных губерний даст мощный толчок подъёму сельского "
            "хозяйства — и это хорошо… ";
        while (out.text.size() < (1u << 20)) out.text += paragraph;
        return out;
    }();
    return w;
}

void BM_TextToSounds(benchmark::State& state) {
    const Workload& w = workload();
    for (auto _ : state) benchmark::DoNotOptimize(textToSounds(w.text, w.library).sounds.size());
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * w.text.size()));
    state.SetLabel(w.label);
}
BENCHMARK(BM_TextToSounds)->Name("BM_TextToSounds/1MB")->Unit(benchmark::kMillisecond);

void BM_TimelineBuild(benchmark::State& state) {
    const Workload& w = workload();
    const std::vector<Sound> sounds = textToSounds(w.text, w.library).sounds;
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<Sound> copy = sounds;
        state.ResumeTiming();
        const Timeline tl(w.library, std::move(copy));
        benchmark::DoNotOptimize(tl.duration());
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * w.text.size()));
    state.SetLabel(w.label);
}
BENCHMARK(BM_TimelineBuild)->Name("BM_TimelineBuild/1MB")->Unit(benchmark::kMillisecond);

void BM_TimelineState(benchmark::State& state) {
    const Workload& w = workload();
    TimelineOptions options;
    options.blend = static_cast<BlendMode>(state.range(0));
    const Timeline tl(w.library, textToSounds(w.text, w.library).sounds, options);
    const std::size_t frames = frameCount(tl.duration(), kFps);
    std::vector<PoseWeight> mix;
    for (auto _ : state) {
        for (std::size_t k = 0; k < frames; ++k) {
            tl.stateAt(frameTime(k, kFps), mix);
            benchmark::DoNotOptimize(mix.data());
        }
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * frames));
    state.SetLabel(w.label + ", " + std::to_string(frames) + " frames");
}
BENCHMARK(BM_TimelineState)
    ->Name("BM_TimelineState")
    ->ArgName("mode")
    ->Arg(static_cast<int>(BlendMode::Linear))
    ->Arg(static_cast<int>(BlendMode::Dominance))
    ->Unit(benchmark::kMillisecond);

void BM_FrameFace(benchmark::State& state) {
    const Workload& w = workload();
    const PoseField field(w.library);
    const MouthMeter meter(w.library.head);
    const std::vector<PoseWeight> mix = {{1, 0.3}, {2, 0.7}};
    std::vector<glm::dvec3> net;
    for (auto _ : state) {
        const std::vector<MuscleActivation> muscles = field.amplitudes(mix);
        field.net(mix, net);
        const MouthMetrics mouth = meter.measure(net);
        benchmark::DoNotOptimize(muscles.data());
        benchmark::DoNotOptimize(mouth.open);
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(w.label + ", " + std::to_string(net.size()) + " control points");
}
BENCHMARK(BM_FrameFace)->Name("BM_FrameFace")->Unit(benchmark::kMicrosecond);

// text -> sounds -> timeline -> track to a null stream, as `articula say` runs it (speak,
// then writeTrack).
std::size_t runSay(const Workload& w, std::string_view text, TrackFormat format,
                   const PoseField& field, const TrackOptions& options) {
    const Speech speech = speak(text, w.library);
    NullBuffer sink;
    std::ostream out(&sink);
    const auto writer = makeTrackWriter(format, out);
    return writeTrack(speech.timeline, field,
                      makeTrackHeader(w.library, speech.timeline, kFps, w.library.name), *writer,
                      options);
}

void BM_SayTrack(benchmark::State& state) {
    const Workload& w = workload();
    const TrackFormat format = state.range(0) == 0 ? TrackFormat::Json : TrackFormat::Csv;
    const PoseField field(w.library);
    TrackOptions noLandmarks;
    noLandmarks.landmarks = false;
    std::size_t frames = 0;
    for (auto _ : state) frames = runSay(w, w.text, format, field, noLandmarks);
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * w.text.size()));
    state.counters["frames_per_second"] = benchmark::Counter(
        static_cast<double>(frames * state.iterations()), benchmark::Counter::kIsRate);
    state.SetLabel(w.label + ", " + std::to_string(frames) + " frames");
}
BENCHMARK(BM_SayTrack)
    ->Name("BM_SayTrack")
    ->ArgName("csv")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// All of `say` on the 1 MB text at 30 fps, muscles and landmarks, JSON to a null stream:
// full_net measures the landmarks on the whole deformed net every frame (the recipe before
// the FrameSampler, kept as LandmarkPath::FullNet), probes on the control points under the
// mouth probes only (the default). probes also reports `speedup`, its frames/s over
// full_net's in the same run (full_net is registered first, so it has run by then).
double fullNetFramesPerSecond = 0.0;

double threadCpuSeconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

void BM_Say(benchmark::State& state) {
    const Workload& w = workload();
    const bool probes = state.range(0) == 1;
    const PoseField field(w.library);
    TrackOptions options;
    options.landmarkPath = probes ? LandmarkPath::Probes : LandmarkPath::FullNet;
    std::size_t frames = 0;
    // CPU time, as frames_per_second (the machine is shared: wall time counts other jobs).
    const double start = threadCpuSeconds();
    for (auto _ : state) frames = runSay(w, w.text, TrackFormat::Json, field, options);
    const double seconds = threadCpuSeconds() - start;
    const double framesPerSecond = static_cast<double>(frames * state.iterations()) / seconds;
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * w.text.size()));
    state.counters["frames_per_second"] = benchmark::Counter(
        static_cast<double>(frames * state.iterations()), benchmark::Counter::kIsRate);
    if (!probes) fullNetFramesPerSecond = framesPerSecond;
    if (probes && fullNetFramesPerSecond > 0)
        state.counters["speedup"] = framesPerSecond / fullNetFramesPerSecond;
    state.SetLabel(w.label + ", " + std::to_string(frames) + " frames");
}
BENCHMARK(BM_Say)
    ->Name("BM_Say/1MB/full_net")
    ->Arg(0)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Say)->Name("BM_Say/1MB/probes")->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond);

// The probes' share of a frame: the mouth measurements of one blend of poses.
void BM_FrameMouth(benchmark::State& state) {
    const Workload& w = workload();
    const PoseField field(w.library);
    const PoseMouthMeter probes(field);
    const std::vector<PoseWeight> mix = {{1, 0.3}, {2, 0.7}};
    for (auto _ : state) benchmark::DoNotOptimize(probes.measure(mix).open);
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(w.label + ", " + std::to_string(probes.pointCount()) + " control points");
}
BENCHMARK(BM_FrameMouth)->Name("BM_FrameMouth/probes")->Unit(benchmark::kNanosecond);

}  // namespace
