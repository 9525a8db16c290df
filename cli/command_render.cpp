// articula render: still images of the head (PNG), headless.
#include <cstdio>
#include <memory>
#include <regex>
#include <stdexcept>

#include "articula/render/offscreen_renderer.hpp"
#include "command_registry.hpp"
#include "head_source.hpp"

namespace articula::cli {
namespace {

struct RenderOptions {
    std::string output;
    std::string size = "800x800";
    std::string view = "front";
    bool net = false;
    HeadSourceOptions source;
};

std::pair<int, int> parseSize(const std::string& s) {
    std::smatch m;
    static const std::regex re("^([0-9]{1,5})x([0-9]{1,5})$");
    if (!std::regex_match(s, m, re))
        throw CLI::ValidationError("--size", "expected WxH, got '" + s + "'");
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
        throw CLI::ValidationError("--size", "each side must be in 16..8192, got " + s);
    return {w, h};
}

int runRender(const RenderOptions& o) {
    const auto [w, h] = parseSize(o.size);
    const LoadedHead head = loadHead(o.source);
    render::OffscreenRenderer renderer(head.model, w, h);
    render::DrawOptions draw;
    draw.controlNet = o.net;
    const auto view = render::parseViewPreset(o.view);
    const render::Image image = renderer.render(head.net, render::Camera::preset(*view), draw);
    render::writePng(o.output, image);
    std::fprintf(stderr, "articula render: wrote %s (%dx%d)\n", o.output.c_str(), w, h);
    return 0;
}

const bool registered =
    registerCommand("render", "Render the head to a PNG (no display needed)", [](CLI::App& sub) {
        auto o = std::make_shared<RenderOptions>();
        sub.add_option("-o,--output", o->output, "PNG file to write")->required();
        sub.add_option("--size", o->size, "image size WxH")->capture_default_str();
        sub.add_option("--view", o->view, "camera: front, three-quarter or side")
            ->check(CLI::IsMember({"front", "three-quarter", "side"}))
            ->capture_default_str();
        sub.add_flag("--net", o->net, "draw the control net's wireframe over the surface");
        addHeadSourceOptions(sub, o->source);
        sub.callback([o] { parseSize(o->size); });
        return [o] { return runRender(*o); };
    });

}  // namespace
}  // namespace articula::cli
