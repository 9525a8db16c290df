// articula-character-render-bench CHAR.json [--size WxH] [--text T] [--rounds N] [--cli PATH]:
// issue 19's goal, `articula render TEXT --character CHAR.json` at 640x480 in at most 4x the
// time ffmpeg takes to encode the same frames, measured in the same run (the machine is
// shared: quote `lscpu`'s model and the load this prints).
//
// First, in this process, the engine's own drawing (articula/render/character_scene.hpp, as
// the CLI's) renders the frames into memory, each pass timed (CPU a frame) and compared:
//   full mesh             every triangle of the file drawn every frame (no simplification,
//                         no still picture)
//   simplified            what stands still or rides on the jaw simplified
//                         (MeshScene::simplifyPixels), no still picture
//   as rendered           the default: simplified, and what never changes drawn once
//                         (MeshScene::keepStill); these are the frames the encode gets
//   msaa 4x               the default with 4x multisampling instead of FXAA
// Then, N rounds one after the other (default 3), each:
//   render --character    the real command as a user runs it (a child process: loading the
//                         character, drawing, FXAA, the caption, ffmpeg), its wall time
//   ffmpeg alone          the same frames piped into the same ffmpeg command (openFrameSink:
//                         libx264 veryfast) alone, its wall time
// and the ratio of the two, round by round, with the load average.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "articula/character/character_mesh.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/render/character_scene.hpp"
#include "articula/render/phrase_frames.hpp"
#include "articula/speech/text_to_sounds.hpp"
#include "articula/speech/timeline.hpp"
#include "video_bench_support.hpp"

extern char** environ;

using namespace articula;
using bench::childCpuSeconds;
using bench::cpuSeconds;
using bench::MemorySink;
using bench::seconds;

namespace {

// Pixels (of the larger count over all frames) whose channels differ by more than `by`.
std::size_t mostDiffering(const MemorySink& a, const MemorySink& b, int by, std::size_t& frame) {
    std::size_t worst = 0;
    for (std::size_t k = 0; k < a.frames.size() && k < b.frames.size(); ++k) {
        const auto& x = a.frames[k].rgb;
        const auto& y = b.frames[k].rgb;
        std::size_t differ = 0;
        for (std::size_t i = 0; i + 2 < x.size() && i + 2 < y.size(); i += 3)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(x[i + c]) - int(y[i + c])) > by) {
                    ++differ;
                    break;
                }
        if (differ > worst) worst = differ, frame = k;
    }
    return worst;
}

struct Child {
    double wall = 0, cpu = 0;  // seconds; cpu: the command's and its children's (ffmpeg)
    int status = -1;
};

// Runs argv with its output thrown away.
Child run(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    Child c;
    const auto start = std::chrono::steady_clock::now();
    pid_t pid = -1;
    if (posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
        posix_spawn_file_actions_destroy(&actions);
        return c;
    }
    posix_spawn_file_actions_destroy(&actions);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);  // the child's own time and its reaped children's
    c.wall = seconds(start);
    auto s = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
    c.cpu = s(usage.ru_utime) + s(usage.ru_stime);
    c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return c;
}

double load1() {
    double l[1] = {0};
    return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

}  // namespace

int main(int argc, char** argv) {
    std::string characterPath, text = "Мама мыла раму", cli = ARTICULA_CLI;
    int width = 640, height = 480, rounds = 3;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--size" && k + 1 < argc) {
            if (std::sscanf(argv[++k], "%dx%d", &width, &height) != 2) return 2;
        } else if (a == "--text" && k + 1 < argc) {
            text = argv[++k];
        } else if (a == "--rounds" && k + 1 < argc) {
            rounds = std::clamp(std::atoi(argv[++k]), 1, 50);
        } else if (a == "--cli" && k + 1 < argc) {
            cli = argv[++k];
        } else {
            characterPath = a;
        }
    }
    if (characterPath.empty()) {
        std::fprintf(stderr,
                     "usage: %s CHAR.json [--size WxH] [--text T] [--rounds N] [--cli PATH]\n",
                     argv[0]);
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
        // The CLI's settings for a character's video (cli/render_motion.cpp).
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
            "articula-character-render-bench: \"%s\", %zu frames at %dx%d, %zu vertices (%s), "
            "load %.2f\n",
            text.c_str(), frames, width, height, video.mesh->vertexCount(), characterPath.c_str(),
            load1());
        render::MeshScene full = video.scene, simplified = video.scene;
        full.simplifyPixels = -1.0f;
        full.keepStill = false;
        simplified.keepStill = false;
        MemorySink fullFrames, simplifiedFrames, kept;
        struct Pass {
            const char* name;
            const render::MeshScene* scene;
            const render::VideoSettings* settings;
            MemorySink* keep;
        };
        for (const Pass& pass : {Pass{"full mesh  ", &full, &fxaa, &fullFrames},
                                 Pass{"simplified ", &simplified, &fxaa, &simplifiedFrames},
                                 Pass{"as rendered", &video.scene, &fxaa, &kept},
                                 Pass{"msaa 4x    ", &video.scene, &msaa, nullptr}}) {
            MemorySink memory;
            render::VideoTimes times;
            const double cpu0 = cpuSeconds();
            render::renderMeshVideo(*pass.scene, video.camera, *pass.settings, frames, sampler,
                                    memory, {}, &times);
            const double n = double(frames) / 1000.0;
            std::printf(
                "  render only (%s)  %6.2f s  CPU %.1f ms a frame; wall ms a frame: draw %.1f, "
                "read-back %.1f, sample %.2f\n",
                pass.name, times.total, (cpuSeconds() - cpu0) / n, times.draw / n,
                times.readBack / n, times.sample / n);
            if (pass.keep) *pass.keep = std::move(memory);
        }
        std::size_t at = 0;
        const std::size_t simplifiedDiffer = mostDiffering(simplifiedFrames, fullFrames, 24, at);
        std::printf(
            "  simplified vs full mesh: at most %zu of %d pixels differ by > 24/255 "
            "(frame %zu)\n",
            simplifiedDiffer, width * height, at);
        const std::size_t stillDiffer = mostDiffering(kept, simplifiedFrames, 24, at);
        std::size_t stillAt = 0;
        const std::size_t stillAny = mostDiffering(kept, simplifiedFrames, 0, stillAt);
        std::printf(
            "  still picture vs drawn each frame: at most %zu pixels differ by > 24/255 "
            "(frame %zu), %zu by any (frame %zu)\n",
            stillDiffer, at, stillAny, stillAt);

        const auto temp = std::filesystem::temp_directory_path();
        const std::string pid = std::to_string(::getpid());
        const std::string encoded = (temp / ("articula-character-bench-" + pid + ".mp4")).string();
        const std::string rendered =
            (temp / ("articula-character-bench-" + pid + "-cli.mp4")).string();
        char size[32];
        std::snprintf(size, sizeof size, "%dx%d", width, height);
        const std::vector<std::string> command = {
            cli, "render", text, "--character", characterPath, "--size", size, "-o", rendered};
        std::printf(
            "  each round: `articula render \"%s\" --character %s --size %s -o OUT.mp4` "
            "(%s), then ffmpeg alone on the same frames\n",
            text.c_str(), characterPath.c_str(), size, cli.c_str());
        std::vector<double> ratios;
        for (int r = 0; r < rounds; ++r) {
            const double loadBefore = load1();
            const Child whole = run(command);
            if (whole.status != 0) {
                std::fprintf(stderr, "%s render failed (exit status %d)\n", cli.c_str(),
                             whole.status);
                return 1;
            }
            const auto start = std::chrono::steady_clock::now();
            const double child0 = childCpuSeconds();
            {
                auto sink = render::openFrameSink(encoded, width, height, fps);
                for (const auto& f : kept.frames) sink->write(f);
                sink->finish();
            }
            const double encode = seconds(start);
            const double encodeCpu = childCpuSeconds() - child0;
            ratios.push_back(whole.wall / encode);
            std::printf(
                "  round %d (load %.2f): render --character %5.2f s (CPU %.2f s, ffmpeg's "
                "included), ffmpeg alone %5.2f s (CPU %.2f s): %.2fx\n",
                r + 1, loadBefore, whole.wall, whole.cpu, encode, encodeCpu, ratios.back());
        }
        std::filesystem::remove(encoded);
        std::filesystem::remove(rendered);
        std::sort(ratios.begin(), ratios.end());
        std::printf(
            "  ratio render --character / ffmpeg alone: median %.2fx, %.2f-%.2fx over %d "
            "rounds (goal: at most 4x), load now %.2f\n",
            ratios[ratios.size() / 2], ratios.front(), ratios.back(), rounds, load1());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
