// articula export: the spoken phrase as a file other tools read. One table maps --format to
// its writer, so a format is one entry and one function (docs/GLTF.md for glTF; the cue
// formats dispatch to export_cues.hpp, docs/CUES.md).
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "articula/exchange/gltf_export.hpp"
#include "articula/io/atomic_output_stream.hpp"
#include "command_registry.hpp"
#include "export_character.hpp"
#include "export_cues.hpp"
#include "finite_range.hpp"
#include "phrase.hpp"

namespace articula::cli {
namespace {

struct ExportOptions {
    PhraseOptions phrase;
    std::string format = "glb";
    CueExportOptions cues;
    std::string output;  // cue formats: standard output when not given
    bool allPoses = false;
    bool bake = false;
    double fps = 30.0;
    CLI::Option* fpsOption = nullptr;
    int su = 160;
    int sv = 120;
    CharacterExportCliOptions character;  // --character: the user's own file (export_character.hpp)
};

// Writes through `write` to the output: a file atomically, "-" standard output. Returns 0,
// or 3 when the output cannot be written (the message printed). What `write` throws
// otherwise passes on.
int writeThrough(const std::string& output, const std::function<void(std::ostream&)>& write) {
    if (output == "-") {
        std::ios::sync_with_stdio(false);
        try {
            write(std::cout);
        } catch (const std::runtime_error&) {
            std::cout.setstate(std::ios::badbit);
        }
        std::cout.flush();
        if (!std::cout) {
            std::fprintf(stderr, "articula export: cannot write to standard output\n");
            return 3;
        }
        return 0;
    }
    try {
        AtomicOutputStream out(output);
        write(out);
        if (!out.error().empty()) throw std::runtime_error(out.error());
        out.commit();
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 3;
    }
    return 0;
}

int exportGltf(const ExportOptions& o, const Phrase& phrase) {
    GltfExportOptions g;
    g.container = o.format == "gltf" ? GltfContainer::Text : GltfContainer::Binary;
    g.su = o.su;
    g.sv = o.sv;
    g.allPoses = o.allPoses;
    g.bake = o.bake;
    g.fps = o.fps;
    g.animationName = gltfAnimationName(phraseName(o.phrase, phrase));
    const Timeline& timeline = *phrase.timeline;
    GltfExportSummary summary;
    try {
        summary = planGltf(phrase.library, timeline, g);  // limits before any output
    } catch (const std::length_error& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 1;
    }
    const int code = writeThrough(
        o.output, [&](std::ostream& out) { writeGltf(out, phrase.library, timeline, g); });
    if (code) return code;
    std::fprintf(stderr,
                 "articula export: wrote %s (%d vertices, %zu morph targets%s, %zu %s keys, "
                 "%.3f s)\n",
                 o.output.c_str(), summary.vertices, summary.targetNames.size(),
                 o.bake ? " (baked frames)" : "", summary.keyFrames, summary.interpolation.c_str(),
                 summary.duration);
    if (!o.bake) {
        const MorphBlendError e = linearMorphError(phrase.library, timeline, o.su, o.sv, o.fps);
        std::fprintf(stderr,
                     "articula export: linear morph blending differs from the model by at most "
                     "%.3g head units (%.3g %% of the head's height) at %.3f s; --bake is exact "
                     "at every frame\n",
                     e.maxError, 100.0 * e.maxError / e.headHeight, e.time);
    }
    return 0;
}

struct ExportFormat {
    const char* name;
    int (*write)(const ExportOptions&, const Phrase&);
};

// --format values. glb/gltf: docs/GLTF.md.
const std::vector<ExportFormat>& exportFormats() {
    static const std::vector<ExportFormat> formats = {
        {"glb", exportGltf},
        {"gltf", exportGltf},
    };
    return formats;
}

// As `articula mesh`: su * sv at most 512 x 512 samples.
constexpr long long kMaxMeshSamples = 512 * 512;

int runExport(const ExportOptions& o) {
    if (!o.character.character.empty()) {
        if (o.bake || o.allPoses || o.format != "glb") {
            std::fprintf(
                stderr,
                "articula export: --character writes the character's own file: --format, --bake "
                "and --all-poses do not apply (the output's extension picks .glb, .gltf or "
                ".vrm)\n");
            return 2;
        }
        CharacterExportCliOptions c = o.character;
        c.fps = o.fps;
        return exportCharacter(c, o.phrase, o.output);
    }
    if (!o.character.visemes.empty() || o.character.replace || o.character.compress != "none") {
        std::fprintf(stderr,
                     "articula export: --visemes, --replace and --compress need --character\n");
        return 2;
    }
    if (isCueExportFormat(o.format)) {
        CueExportOptions cues = o.cues;
        if (o.fpsOption->count() > 0) cues.fps = o.fps;
        return exportCues(o.format, o.phrase, cues, o.output.empty() ? "-" : o.output);
    }
    if (o.output.empty()) {  // a binary glb must not pour onto a terminal by default
        std::fprintf(stderr, "articula export: --format %s needs -o FILE (- for standard output)\n",
                     o.format.c_str());
        return 2;
    }
    if (o.bake && o.allPoses) {
        std::fprintf(stderr,
                     "articula export: --bake makes a target per frame, --all-poses one per pose: "
                     "give one of them\n");
        return 2;
    }
    if (static_cast<long long>(o.su) * o.sv > kMaxMeshSamples) {
        std::fprintf(stderr,
                     "articula export: --su x --sv must be at most %lld samples, got %d x %d\n",
                     kMaxMeshSamples, o.su, o.sv);
        return 2;
    }
    const ExportFormat* format = nullptr;
    for (const auto& f : exportFormats())
        if (o.format == f.name) format = &f;
    if (!format) {  // the option's validator lists the same names
        std::fprintf(stderr, "articula export: unknown --format %s\n", o.format.c_str());
        return 2;
    }
    Phrase phrase;
    try {
        phrase = preparePhrase(o.phrase, "export");
    } catch (const PhraseError& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return e.code;
    }
    return format->write(o, phrase);
}

const bool registered = registerCommand(
    "export",
    "Export the spoken phrase: glTF 2.0 (glb, gltf) with morph targets and animation, or "
    "lip-sync cue files (Moho .dat, Rhubarb TSV/JSON/XML)",
    [](CLI::App& sub) {
        auto o = std::make_shared<ExportOptions>();
        addPhraseOptions(sub, o->phrase, "the text to speak (UTF-8); - reads stdin");
        std::vector<std::string> names;
        for (const auto& f : exportFormats()) names.push_back(f.name);
        for (const auto& f : cueExportFormats()) names.push_back(f);
        sub.add_option("--format", o->format,
                       "glb, gltf (docs/GLTF.md); dat, rhubarb-tsv, rhubarb-json, rhubarb-xml "
                       "(lip-sync cues, docs/CUES.md)")
            ->check(CLI::IsMember(names))
            ->capture_default_str();
        sub.add_option("-o,--output", o->output,
                       "file to write (atomically); - is stdout (required for glb and gltf; the "
                       "cue formats go to stdout without it)");
        addCueExportOptions(sub, o->cues);
        addCharacterExportOptions(sub, o->character);
        sub.add_flag("--all-poses", o->allPoses,
                     "glTF: a morph target for every pose of the library (named by key), not "
                     "only those the text uses (not with --bake)");
        sub.add_flag("--bake", o->bake,
                     "glTF: one morph target per frame (t = k/fps and the end), each the exact "
                     "mesh of that frame, instead of one per pose");
        o->fpsOption =
            sub.add_option(
                   "--fps", o->fps,
                   "glTF: frames of --bake, and the weights' samples for --blend dominance "
                   "(default "
                   "30); cue formats: the frame rate every closure lasts a frame of and nothing "
                   "shorter shows at (default --dat-fps, 24)")
                ->check(finiteRange(1.0, 1000.0))
                ->capture_default_str();
        sub.add_option("--su", o->su, "mesh samples around the head (u)")
            ->check(finiteRange(3, 4096))
            ->capture_default_str();
        sub.add_option("--sv", o->sv, "mesh samples bottom to top (v)")
            ->check(finiteRange(2, 4096))
            ->capture_default_str();
        sub.footer(
            "glTF: one mesh ((su+1) x sv vertices: the seam column twice, so UV = (u, v) runs "
            "0..1), the head's colours as a base-colour texture, morph targets named in "
            "mesh.extras.targetNames, one animation of the weights (LINEAR keys at the sound "
            "boundaries for --blend linear, STEP for hold, CUBICSPLINE for eased, sampled at "
            "--fps for dominance). Limits: morph targets x vertices <= 16777216, animation "
            "weights <= 16777216. Cue files: the library's cue_map (or --cue-map) gives the mouth "
            "shapes, docs/CUES.md. Exit codes: 0 ok, 1 bad input (library, UTF-8, cue file, a "
            "limit, a pose without a shape), 2 bad usage, 3 cannot write the output. "
            "docs/GLTF.md.");
        return [o] { return runExport(*o); };
    });

}  // namespace
}  // namespace articula::cli
