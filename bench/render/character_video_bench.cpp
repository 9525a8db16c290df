// articula-character-render-bench CHAR.json [--size WxH] [--text T]: `articula render TEXT
// --character CHAR.json` against ffmpeg's own encode of the same frames, in the same run
// (issue: at most 4x the encode). Passes, wall clock (the machine is shared: run it a few
// times, and quote `lscpu`'s model):
//   render only (full)     the character's frames into memory, FXAA on each, every triangle of
//                          the file (before the simplification: MeshScene::simplifyPixels)
//   render only (fxaa)     the same as `render` draws it (the default): what stands still or
//                          rides on the jaw simplified; the pixels that differ from the full
//                          mesh's frames are counted (most in one frame, by more than 24/255)
//   render only (msaa 4x)  the same with 4x multisampling instead, for the comparison
//   ffmpeg only            the fxaa frames piped into the same ffmpeg command (H.264) alone
//   render + encode        the whole export, frames rendered while the writer thread encodes
// The character's mesh and drawing are the engine's (articula/render/character_scene.hpp), as the
// CLI's.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "articula/character/character_mesh.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/render/character_scene.hpp"
#include "articula/render/phrase_frames.hpp"
#include "articula/speech/text_to_sounds.hpp"
#include "articula/speech/timeline.hpp"
#include "video_bench_support.hpp"

using namespace articula;
using bench::childCpuSeconds;
using bench::cpuSeconds;
using bench::MemorySink;
using bench::seconds;

int main(int argc, char** argv) {
    std::string characterPath, text = "Мама мыла раму";
    int width = 640, height = 480;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--size" && k + 1 < argc) {
            if (std::sscanf(argv[++k], "%dx%d", &width, &height) != 2) return 2;
        } else if (a == "--text" && k + 1 < argc) {
            text = argv[++k];
        } else {
            characterPath = a;
        }
    }
    if (characterPath.empty()) {
        std::fprintf(stderr, "usage: %s CHAR.json [--size WxH] [--text T]\n", argv[0]);
        return 2;
    }
    try {
        const render::CharacterScene video =
            render::loadCharacterScene(characterPath, render::ViewPreset::Front);
        const PoseLibrary& lib = video.file->library;
        TextOptions textOptions;
        textOptions.lenient = true;
        const Timeline timeline(lib, textToSounds(text, lib, textOptions).sounds,
                                TimelineOptions{});
        const PoseField field(lib);
        const double fps = 30.0;
        const std::size_t frames = frameCount(timeline.duration(), fps);
        const render::VideoSampler head = render::phraseFrames(timeline, field, fps);
        const auto sampler = render::characterFrames(video, head);
        render::VideoSettings fxaa;
        fxaa.width = width;
        fxaa.height = height;
        fxaa.captionText = text;
        fxaa.multisamples = 0;
        fxaa.smoothEdges = true;
        render::VideoSettings msaa = fxaa;
        msaa.multisamples = 4;
        msaa.smoothEdges = false;

        std::printf(
            "articula-character-render-bench: \"%s\", %zu frames at %dx%d, %zu vertices (%s)\n",
            text.c_str(), frames, width, height, video.mesh->vertexCount(), characterPath.c_str());
        render::MeshScene full = video.scene;
        full.simplifyPixels = -1.0f;
        MemorySink kept, fullFrames;
        double renderOnly = 0;
        struct Pass {
            const char* name;
            const render::MeshScene* scene;
            const render::VideoSettings* settings;
        };
        for (const Pass& pass :
             {Pass{"full   ", &full, &fxaa}, Pass{"fxaa   ", &video.scene, &fxaa},
              Pass{"msaa 4x", &video.scene, &msaa}}) {
            MemorySink memory;
            render::VideoTimes times;
            const double cpu0 = cpuSeconds();
            render::renderMeshVideo(*pass.scene, video.camera, *pass.settings, frames, sampler,
                                    memory, {}, &times);
            const double n = double(frames) / 1000.0;
            std::printf(
                "  render only (%s)       %6.2f s  %5.1f frames/s   CPU %.1f ms a frame; "
                "wall ms a frame: draw %.1f, read-back %.1f, sample %.2f\n",
                pass.name, times.total, frames / times.total, (cpuSeconds() - cpu0) / n,
                times.draw / n, times.readBack / n, times.sample / n);
            if (pass.scene == &full) fullFrames = std::move(memory);
            if (pass.scene == &video.scene && pass.settings == &fxaa) {
                renderOnly = times.total;
                kept = std::move(memory);
            }
        }
        std::size_t worst = 0, worstFrame = 0;
        for (std::size_t k = 0; k < kept.frames.size() && k < fullFrames.frames.size(); ++k) {
            const auto& a = kept.frames[k].rgb;
            const auto& b = fullFrames.frames[k].rgb;
            std::size_t differ = 0;
            for (std::size_t i = 0; i + 2 < a.size() && i + 2 < b.size(); i += 3)
                for (int c = 0; c < 3; ++c)
                    if (std::abs(int(a[i + c]) - int(b[i + c])) > 24) {
                        ++differ;
                        break;
                    }
            if (differ > worst) worst = differ, worstFrame = k;
        }
        std::printf(
            "  simplified vs full mesh: at most %zu of %d pixels differ by > 24/255 "
            "(frame %zu)\n",
            worst, width * height, worstFrame);
        const std::string out =
            (std::filesystem::temp_directory_path() /
             ("articula-character-bench-" + std::to_string(::getpid()) + ".mp4"))
                .string();
        auto start = std::chrono::steady_clock::now();
        double child0 = childCpuSeconds();
        {
            auto sink = render::openFrameSink(out, width, height, fps);
            for (const auto& f : kept.frames) sink->write(f);
            sink->finish();
        }
        const double encode = seconds(start);
        std::printf(
            "  ffmpeg only              %6.2f s  %5.1f frames/s   ffmpeg's CPU %.1f ms a frame\n",
            encode, frames / encode, (childCpuSeconds() - child0) * 1000.0 / double(frames));
        start = std::chrono::steady_clock::now();
        render::VideoTimes times;
        {
            auto sink = render::openFrameSink(out, width, height, fps);
            render::renderMeshVideo(video.scene, video.camera, fxaa, frames, sampler, *sink, {},
                                    &times);
        }
        const double whole = seconds(start);
        std::filesystem::remove(out);
        const double n = double(frames) / 1000.0;
        std::printf(
            "  render + encode (fxaa)   %6.2f s  %5.1f frames/s   wall ms a frame: draw %.1f, "
            "waiting for the writer %.1f; the encoder's finish %.0f ms\n",
            whole, frames / whole, times.draw / n, times.queueWait / n, times.finish * 1000.0);
        std::printf(
            "  ratio to the encode alone: render + encode %.2fx, render only %.2fx "
            "(goal: at most 4x)\n",
            whole / encode, renderOnly / encode);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
