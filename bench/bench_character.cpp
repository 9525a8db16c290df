// The character (docs/CHARACTER.md), against the goals:
//   BM_CharacterFit/valid    `character fit` of the VALID avatar (read, parts, landmarks, fit,
//                            retarget, bind): goal <= 5 s on one core
//   BM_CharacterDeform/...   one frame of a two-pose mix on a bound skin (the VALID avatar's
//                            22,102-vertex skin; the ICT head's 26,719 vertices): goal <= 1 ms
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>

#include "articula/character/character_fit.hpp"
#include "articula/character/deformer.hpp"
#include "articula/library/library_io.hpp"

namespace {

using namespace articula;
using namespace articula::character;

const std::string kValid =
    std::string(ARTICULA_TEST_DATA) + "/heads/valid-avatar/White_M_1_Casual.glb";
const std::string kIct =
    std::string(ARTICULA_TEST_DATA) + "/heads/ict-facekit/generic_neutral_mesh.obj";

const PoseLibrary& library() {
    static const PoseLibrary lib = *loadLibrary(defaultLibraryPath()).library;
    return lib;
}

void BM_CharacterFit(benchmark::State& state) {
    for (auto _ : state) {
        FittedCharacter f = fitCharacter(kValid, library(), {});
        benchmark::DoNotOptimize(f.file.figures.meanPercent);
    }
    state.SetLabel("valid");
}
BENCHMARK(BM_CharacterFit)
    ->Name("BM_CharacterFit/valid")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

void BM_CharacterDeform(benchmark::State& state, const std::string& path) {
    static std::map<std::string, std::unique_ptr<FittedCharacter>> cache;
    auto& f = cache[path];
    if (!f) f = std::make_unique<FittedCharacter>(fitCharacter(path, library(), {}));
    const Deformer deformer(f->file, f->mesh);
    const PoseLibrary& lib = f->file.library;
    const std::vector<PoseWeight> mix = {{lib.poseIndex("а"), 0.6}, {lib.poseIndex("у"), 0.4}};
    std::vector<std::vector<glm::vec3>> out;
    std::size_t vertices = 0;
    for (int k : deformer.movingPrimitives())
        vertices += f->mesh.primitives[std::size_t(k)].positions.size();
    for (auto _ : state) {
        deformer.deform(mix, out);
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["moving_vertices"] = double(deformer.boundVertices());
    state.counters["primitive_vertices"] = double(vertices);
}
BENCHMARK_CAPTURE(BM_CharacterDeform, valid, kValid)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CharacterDeform, ict, kIct)->Unit(benchmark::kMicrosecond);

}  // namespace
