// articula-render-bench [LIBRARY] [--size WxH] [--text T]: frames per second of the phrase
// video renderer (what `articula render TEXT -o out.mp4` does) beside ffmpeg's own encode
// rate of the same frames, in the same run:
//   render only            the frames rendered (with the caption) into memory
//   ffmpeg only            those frames piped into the same ffmpeg command (H.264) alone
//   render + encode        the whole export, frames rendered while the writer thread encodes
// each for the settings of today and for the old ones (320x240 samples, 4x MSAA, no writer
// thread). Wall-clock times: the machine is shared; run it a few times.
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

#include "articula/head/muscle_field.hpp"
#include "articula/library/library_io.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/head_scene.hpp"
#include "articula/render/video_render.hpp"
#include "articula/speech/text_to_sounds.hpp"
#include "articula/speech/timeline.hpp"
#include "video_bench_support.hpp"

using namespace articula;
using bench::childCpuSeconds;
using bench::cpuSeconds;
using bench::MemorySink;
using bench::seconds;

namespace {

struct Row {
    std::string what;
    double fps;
    std::string detail;
};

}  // namespace

int main(int argc, char** argv) {
    std::string libraryPath = "poses/ru.json", text = "Мама мыла раму";
    int width = 640, height = 480;
    for (int k = 1; k < argc; ++k) {
        const std::string a = argv[k];
        if (a == "--size" && k + 1 < argc) {
            if (std::sscanf(argv[++k], "%dx%d", &width, &height) != 2) return 2;
        } else if (a == "--text" && k + 1 < argc) {
            text = argv[++k];
        } else {
            libraryPath = a;
        }
    }
    const LoadResult loaded = loadLibrary(libraryPath);
    if (!loaded.ok()) {
        std::fprintf(stderr, "%s", loaded.formatted().c_str());
        return 1;
    }
    const PoseLibrary& lib = *loaded.library;
    TextOptions textOptions;
    textOptions.lenient = true;
    const Timeline timeline(lib, textToSounds(text, lib, textOptions).sounds, TimelineOptions{});
    const PoseField field(lib);
    const double fps = 30.0;
    const std::size_t frames = frameCount(timeline.duration(), fps);
    std::vector<PoseWeight> state;
    const render::VideoSampler sampler = [&](std::size_t k, render::VideoFrameContent& c) {
        const double t = frameTime(k, fps);
        timeline.stateAt(t, state);
        field.net(state, c.net);
        const Sound& s = timeline.sounds()[timeline.soundAt(t)].sound;
        c.captionOffset = s.offset;
        c.captionLength = s.length;
    };
    const std::string video = (std::filesystem::temp_directory_path() /
                               ("articula-render-bench-" + std::to_string(::getpid()) + ".mp4"))
                                  .string();

    render::VideoSettings now;
    now.width = width;
    now.height = height;
    now.captionText = text;
    render::VideoSettings before = now;
    before.sampling = render::Sampling{render::kDefaultSamplesU, render::kDefaultSamplesV};
    before.multisamples = 4;
    before.queueDepth = 0;

    std::vector<Row> rows;
    MemorySink kept;
    // Render-only passes: the old and today's settings, and what each change alone does.
    struct Variant {
        std::string name;
        render::VideoSettings settings;
    };
    std::vector<Variant> variants = {{"before", before}};
    if (std::getenv("ARTICULA_BENCH_VARIANTS")) {
        for (auto [su, sv, ms] : {std::tuple{320, 240, 0},
                                  {160, 120, 4},
                                  {160, 120, 0},
                                  {240, 180, 4},
                                  {240, 180, 0}}) {
            render::VideoSettings v = before;
            v.sampling = render::Sampling{su, sv};
            v.multisamples = ms;
            variants.push_back(
                {std::to_string(su) + "x" + std::to_string(sv) + " " + std::to_string(ms) + "x",
                 v});
        }
    }
    variants.push_back({"today", now});
    for (const Variant& v : variants) {
        MemorySink memory;
        render::VideoTimes times;
        const double cpu0 = cpuSeconds();
        render::renderVideo(lib.head, v.settings, frames, sampler, memory, {}, &times);
        const double cpu = cpuSeconds() - cpu0;
        const double n = double(frames) / 1000.0;
        char detail[240];
        std::snprintf(detail, sizeof detail,
                      "CPU %.1f ms a frame; %dx%d samples, %dx MSAA; wall ms a frame: draw %.1f, "
                      "read-back %.1f, caption %.2f, sample %.2f",
                      cpu / n, times.sampling.su, times.sampling.sv, v.settings.multisamples,
                      times.draw / n, times.readBack / n, times.caption / n, times.sample / n);
        rows.push_back({"render only (" + v.name + ")", frames / times.total, detail});
        if (const char* dir = std::getenv("ARTICULA_BENCH_DUMP"); dir && frames > 40)
            render::writePng(std::string(dir) + "/" + v.name + ".png", memory.frames[40]);
        if (v.name == "today") kept = std::move(memory);
    }
    {
        const auto start = std::chrono::steady_clock::now();
        const double child0 = childCpuSeconds();
        auto sink = render::openFrameSink(video, width, height, fps);
        for (const render::Image& f : kept.frames) sink->write(f);
        sink->finish();
        const double fpsWall = frames / seconds(start);
        char detail[160];
        std::snprintf(detail, sizeof detail,
                      "ffmpeg's CPU %.1f ms a frame; libx264 veryfast, yuv420p, raw RGB on a pipe",
                      (childCpuSeconds() - child0) * 1000.0 / double(frames));
        rows.push_back({"ffmpeg only (the same frames)", fpsWall, detail});
    }
    for (const auto* settings : {&before, &now}) {
        const std::string name = settings == &now ? "today" : "before";
        const auto start = std::chrono::steady_clock::now();
        const double cpu0 = cpuSeconds() + childCpuSeconds();
        {
            auto sink = render::openFrameSink(video, width, height, fps);
            render::renderVideo(lib.head, *settings, frames, sampler, *sink);
        }
        const double fpsWall = frames / seconds(start);
        const double cpu = (cpuSeconds() + childCpuSeconds() - cpu0) * 1000.0 / double(frames);
        char detail[200];
        std::snprintf(
            detail, sizeof detail,
            "CPU %.1f ms a frame with ffmpeg's (at most %.0f frames/s on 2 idle "
            "cores); %s",
            cpu, 2000.0 / cpu,
            settings->queueDepth ? "writer thread" : "frames written on the render thread");
        rows.push_back({"render + encode (" + name + ")", fpsWall, detail});
    }
    std::filesystem::remove(video);

    std::printf("articula-render-bench: \"%s\", %zu frames at %dx%d (%s)\n", text.c_str(), frames,
                width, height, libraryPath.c_str());
    for (const Row& r : rows)
        std::printf("  %-32s %6.1f frames/s   %s\n", r.what.c_str(), r.fps, r.detail.c_str());
    return 0;
}
