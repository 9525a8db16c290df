// Forced alignment of a long recording (RESULTS.md, "Forced alignment"): an eSpeak
// "recording" of SECONDS seconds (en+m3, slower and lower than the aligner's own en voice),
// aligned to its transcript, reference synthesis included. Counters: the DTW cells visited
// (the memory is 8 bytes a cell: linear if cells/s stays flat) and the real-time factor.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "articula/align/forced_alignment.hpp"
#include "articula/voice/espeak_synth.hpp"

namespace {

using namespace articula;

const char* kSentences[] = {
    "The old lighthouse keeper climbed the winding stairs every evening at dusk. ",
    "He polished the great lens until it shone, then lit the lamp and watched the sea. ",
    "Ships passed in the night, and none of them ever knew his name. ",
    "In winter the storms came from the north and the waves broke over the rocks. ",
};

struct Workload {
    std::string text;
    AudioClip recording;
};

const Workload& workload(double seconds) {
    static std::map<int, Workload> cache;
    Workload& w = cache[static_cast<int>(seconds)];
    if (!w.text.empty()) return w;
    SynthesisOptions o;
    o.voice = "en+m3";
    o.rate = 0.9;
    o.pitch = 35;
    for (int k = 0; w.recording.duration() < seconds; ++k) {
        w.text += kSentences[k % 4];
        w.recording = synthesize(w.text, o).audio;
    }
    return w;
}

void BM_AlignRecording(benchmark::State& state) {
    if (!espeakAvailable()) {
        state.SkipWithError(kNoEspeakMessage);
        return;
    }
    const Workload& w = workload(static_cast<double>(state.range(0)));
    AlignOptions o;
    o.voice = "en";
    o.aligner = AlignerKind::Dtw;  // the eSpeak NG + DTW aligner's cost (RESULTS.md)
    AlignmentStats stats;
    for (auto _ : state) {
        Alignment a = alignRecording(w.recording, w.text, o, {}, &stats);
        benchmark::DoNotOptimize(a.phonemes.data());
    }
    state.counters["audio_s"] = w.recording.duration();
    state.counters["dtw_cells"] = static_cast<double>(stats.cellsVisited);
    state.counters["cells_per_frame"] =
        static_cast<double>(stats.cellsVisited) / (stats.recordingFrames + stats.referenceFrames);
}
BENCHMARK(BM_AlignRecording)->Arg(15)->Arg(60)->Arg(240)->Unit(benchmark::kMillisecond);

}  // namespace
