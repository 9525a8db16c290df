// The character export's file side (docs/CHARACTER.md, "Files in and out") on the VALID avatar
// (tests/data/heads/valid-avatar: 2 MB, meshopt-compressed, 7 meshes, 65 artist targets on the
// 22,102-vertex skin): 15 Oculus visemes on the skin and the lower teeth, and the speech
// animation of a 10 s phrase, written as a GLB (atomically, fsync'ed, to $TMPDIR):
//
//   BM_CharacterExport/read      readGltfDocument alone (meshopt decoding, every check)
//   BM_CharacterExport/1         + the 10 s animation (speechAnimation, --blend linear) +
//                                writeCharacterGltf
//   BM_CharacterExport/2         the same with --blend dominance (keys at 30 fps)
//   BM_CharacterExport/3         /1 written with --compress meshopt
//
// The targets' deltas are synthetic here (every 3rd vertex moves: denser than a real face
// region, so the write is not flattered); the deformer that makes the real ones is timed by
// the character's own benchmarks. Goal of issue 19: the whole export <= 2 s.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "articula/character/character_export.hpp"
#include "articula/character/gltf_document.hpp"
#include "articula/character/speech_animation.hpp"
#include "articula/character/viseme_sets.hpp"
#include "articula/library/library_io.hpp"
#include "articula/speech/pipeline.hpp"

namespace {

using namespace articula;
using namespace articula::character;

const std::filesystem::path kAvatar =
    std::filesystem::path(ARTICULA_TEST_DATA) / "heads/valid-avatar/White_M_1_Casual.glb";

const PoseLibrary& library() {
    static const PoseLibrary lib = [] {
        LoadResult r = loadLibrary(defaultLibraryPath());
        return r.ok() ? std::move(*r.library) : PoseLibrary{};
    }();
    return lib;
}

// A phrase of at least 10 s, blended linearly (LINEAR keys at the sounds' boundaries) or by
// dominance (keys sampled at 30 fps).
Timeline tenSeconds(BlendMode blend) {
    SpeechOptions options;
    options.blend = blend;
    std::string text;
    Timeline t = speak("м", library(), options).timeline;
    while (t.duration() < 10.0) {
        text += "Мама мыла раму. ";
        t = speak(text, library(), options).timeline;
    }
    return t;
}

MorphTargets fifteenVisemes(const GltfDocument& doc, const std::vector<TargetRecipe>& recipes) {
    MorphTargets t;
    for (const TargetRecipe& r : recipes) t.names.push_back(r.name);
    for (std::size_t m = 0; m < doc.model.meshes.size(); ++m) {
        const std::string& name = doc.model.meshes[m].name;
        if (name != "H_DDS_HighRes" && name != "h_TeethDown") continue;
        const std::size_t n =
            doc.model
                .accessors[std::size_t(doc.model.meshes[m].primitives[0].attributes.at("POSITION"))]
                .count;
        PrimitiveTargets p;
        p.mesh = int(m);
        p.primitive = 0;
        p.deltas.assign(t.names.size(), std::vector<glm::vec3>(n, glm::vec3(0.0f)));
        for (std::size_t k = 1; k < t.names.size(); ++k)  // viseme_sil stays all zeros
            for (std::size_t v = 0; v < n; v += 3)
                p.deltas[k][v] = glm::vec3(0.001f * float(k), -0.002f, 0.0005f);
        t.primitives.push_back(std::move(p));
    }
    return t;
}

void BM_CharacterExport(benchmark::State& state) {
    const bool write = state.range(0) >= 1;
    const std::vector<TargetRecipe> recipes = visemeTargets(library(), VisemeSet::Oculus);
    const Timeline timeline =
        tenSeconds(state.range(0) == 2 ? BlendMode::Dominance : BlendMode::Linear);
    const std::filesystem::path out =
        std::filesystem::temp_directory_path() / "articula_bench_character.glb";
    std::size_t bytes = 0, keys = 0;
    for (auto _ : state) {
        const GltfDocument doc = readGltfDocument(kAvatar);
        if (!write) {
            benchmark::DoNotOptimize(doc.model.accessors.size());
            continue;
        }
        state.PauseTiming();  // the deltas stand for the deformer's output
        const MorphTargets targets = fifteenVisemes(doc, recipes);
        state.ResumeTiming();
        const SpeechAnimation speech =
            speechAnimation(library(), timeline, recipes, 30.0, "speech");
        CharacterExportOptions options;
        if (state.range(0) == 3) options.compress = GltfCompression::Meshopt;
        const CharacterExportSummary s =
            writeCharacterGltf(doc, targets, speech.animation, options, out);
        bytes = s.bytes;
        keys = s.keys;
    }
    std::filesystem::remove(out);
    state.SetLabel(write ? "15 visemes, " + std::to_string(timeline.duration()).substr(0, 5) +
                               " s, " + std::to_string(keys) + " keys, " +
                               std::to_string(bytes / 1000) + " kB"
                         : "read");
}
BENCHMARK(BM_CharacterExport)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
