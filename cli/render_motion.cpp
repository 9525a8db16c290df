#include "render_motion.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>

#include "articula/head/muscle_field.hpp"
#include "articula/io/utf8.hpp"
#include "articula/render/contact_sheet.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/offscreen_renderer.hpp"
#include "articula/render/text_raster.hpp"
#include "articula/speech/frame_sampler.hpp"

namespace articula::cli {
namespace {

// The phrase along the bottom with the sound being spoken in amber: what a subtitle for
// lip-sync review looks like. Long texts show a window around the current sound.
void drawCaption(render::Image& frame, const render::TextRasterizer& text,
                 const std::string& source, const Sound& sound) {
    const float size = std::max(14.0f, frame.height / 22.0f);
    const int y = frame.height - int(size * 1.6f);
    for (int yy = y - 6; yy < frame.height; ++yy)
        for (int x = 0; x < frame.width; ++x) {
            std::uint8_t* p = frame.pixel(x, yy);
            for (int c = 0; c < 3; ++c) p[c] = std::uint8_t(p[c] / 3);
        }
    std::size_t from = 0, to = source.size();
    const std::size_t window = 120;  // bytes each side (~60 Cyrillic letters)
    if (source.size() > 2 * window) {
        from = sound.offset > window ? sound.offset - window : 0;
        to = std::min(source.size(), sound.offset + window);
        while (from > 0 && (source[from] & 0xC0) == 0x80) --from;  // whole code points
        while (to < source.size() && (source[to] & 0xC0) == 0x80) ++to;
    }
    auto clean = [](std::string s) {
        for (char& c : s)
            if (c == '\n' || c == '\r' || c == '\t') c = ' ';
        return s;
    };
    const std::size_t hs = std::clamp(sound.offset, from, to);
    const std::size_t he = std::clamp(sound.offset + sound.length, hs, to);
    const std::string before = clean(source.substr(from, hs - from));
    const std::string spoken = clean(source.substr(hs, he - hs));
    const std::string after = clean(source.substr(he, to - he));
    const int total = text.measure(before + spoken + after, size);
    int x = std::max(8, (frame.width - total) / 2);
    const unsigned char dim[3] = {200, 200, 200}, amber[3] = {255, 190, 60};
    text.draw(frame, x, y, before, size, dim);
    x += text.measure(before, size);
    text.draw(frame, x, y, spoken, size, amber);
    x += text.measure(spoken, size);
    text.draw(frame, x, y, after, size, dim);
}

void drawProgress(std::size_t done, std::size_t total, double elapsed) {
    const int width = 30;
    const int filled = total ? int(width * done / total) : width;
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%  frame %zu/%zu  %.1f fps ", filled,
                 "##############################", width - filled, "",
                 total ? int(100 * done / total) : 100, done, total,
                 elapsed > 0 ? done / elapsed : 0.0);
    std::fflush(stderr);
}

}  // namespace

int renderMotion(const MotionOptions& o) {
    Phrase phrase = preparePhrase(o.phrase, "render");
    const Timeline& timeline = *phrase.timeline;
    const PoseField field(phrase.library);
    render::OffscreenRenderer renderer(phrase.library.head, o.width, o.height);
    std::unique_ptr<render::TextRasterizer> text;
    if (o.caption) text = std::make_unique<render::TextRasterizer>();
    auto sink = render::openFrameSink(o.output, o.width, o.height, o.fps);

    render::Camera camera = render::Camera::preset(o.view);
    camera.target = {0.0f, -0.1f, 0.1f};
    camera.distance = 3.6f;
    render::DrawOptions draw;
    draw.controlNet = o.net;
    const std::size_t frames = frameCount(timeline.duration(), o.fps);
    const bool tty = o.progress && isatty(STDERR_FILENO);
    const auto start = std::chrono::steady_clock::now();
    SamplerOptions sampling;
    sampling.amplitudes = sampling.landmarks = false;
    sampling.net = true;
    FrameSampler sampler(timeline, field, sampling);
    for (std::size_t k = 0; k < frames; ++k) {
        sampler.sample(frameTime(k, o.fps));
        render::Image frame = renderer.render(sampler.net(), camera, draw);
        if (text) drawCaption(frame, *text, phrase.input.bytes, sampler.timedSound().sound);
        sink->write(frame);
        if (tty && (k % 5 == 0 || k + 1 == frames))
            drawProgress(
                k + 1, frames,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    sink->finish();
    if (tty) std::fputc('\n', stderr);
    std::fprintf(stderr, "articula render: wrote %s (%zu frames, %.2f s at %g fps, %dx%d)\n",
                 o.output.c_str(), frames, timeline.duration(), o.fps, o.width, o.height);
    return 0;
}

}  // namespace articula::cli
