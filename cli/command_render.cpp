// articula render: stills, contact sheets and the face speaking a phrase, headless.
//   articula render -o head.png [--library F --pose K] [--view V] [--size WxH] [--net]
//   articula render --contact-sheet [--library F] -o sheet.png
//   articula render TEXT -o out.mp4 | -o frames/%05d.png
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>

#include "articula/io/atomic_file.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/library/library_io.hpp"
#include "articula/render/character_scene.hpp"
#include "articula/render/contact_sheet.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/offscreen_renderer.hpp"
#include "command_registry.hpp"
#include "finite_range.hpp"
#include "head_source.hpp"
#include "render_motion.hpp"

namespace articula::cli {
namespace {

struct RenderOptions {
    std::string output;
    std::string size;  // default per mode: 800x800 still, 720x720 video
    std::string view = "front";
    bool net = false;
    bool contactSheet = false;
    int columns = 6;
    double fps = 30.0;
    bool noCaption = false;
    std::string character;
    std::string antialias = "default";
    std::string framing = "face";
    HeadSourceOptions source;
    PhraseOptions phrase;
};

std::pair<int, int> parseSize(const std::string& s) {
    const std::size_t x = s.find('x');
    auto digits = [](const std::string& d) {
        return !d.empty() && d.size() <= 5 &&
               d.find_first_not_of("0123456789") == std::string::npos;
    };
    if (x == std::string::npos || !digits(s.substr(0, x)) || !digits(s.substr(x + 1)))
        throw CLI::ValidationError("--size", "expected WxH, got '" + s + "'");
    const int w = std::stoi(s.substr(0, x)), h = std::stoi(s.substr(x + 1));
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
        throw CLI::ValidationError("--size", "each side must be in 16..8192, got " + s);
    return {w, h};
}

int usage(const std::string& message) {
    std::fprintf(stderr, "articula render: %s\n", message.c_str());
    return 2;
}

// Inputs are loaded before this runs: what fails in here is the environment (no GL, an
// unwritable output, ffmpeg), exit 3.
template <class Render>
int renderOrExit3(Render&& render) {
    try {
        return render();
    } catch (const PhraseError&) {
        throw;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "articula render: %s\n", printable(e.what(), Newlines::Keep).c_str());
        return 3;
    }
}

int runRender(RenderOptions& o) {
    const auto view = *render::parseViewPreset(o.view);
    const bool motion = hasPhrase(o.phrase);
    if (motion && o.contactSheet) return usage("a phrase and --contact-sheet exclude each other");
    if (motion) {
        if (!o.source.pose.empty()) return usage("--pose shows one pose; a phrase has many");
        if (render::frameSinkKind(o.output) == render::FrameSinkKind::Invalid)
            return usage(
                "for a phrase, -o must be a video (.mp4, .mkv, .mov) or a PNG frame "
                "pattern such as frames/%05d.png, got '" +
                o.output + "'");
        MotionOptions m;
        m.phrase = o.phrase;
        m.phrase.library = o.source.library;
        if (!o.character.empty()) {
            if (!o.source.library.empty())
                return usage("--character brings its own library: drop --library");
            m.character = o.character;
            m.mouthFraming = o.framing == "mouth";
            m.phrase.library = o.character;  // the fitted library speaks
        }
        m.antialias = o.antialias == "msaa"   ? Antialias::Msaa
                      : o.antialias == "fxaa" ? Antialias::Fxaa
                      : o.antialias == "none" ? Antialias::None
                                              : Antialias::Default;
        m.output = o.output;
        std::tie(m.width, m.height) = parseSize(o.size.empty() ? "720x720" : o.size);
        m.view = view;
        m.fps = o.fps;
        m.caption = !o.noCaption;
        m.net = o.net;
        try {
            // The phrase (text, library) fails as a PhraseError; anything else is the output.
            return renderOrExit3([&] {
                if (render::frameSinkKind(m.output) == render::FrameSinkKind::Video)
                    checkReplaceableFile(m.output);  // not /dev/null, no 0444 file
                return renderMotion(m);
            });
        } catch (const PhraseError& e) {
            std::fprintf(stderr, "articula render: %s\n",
                         printable(e.what(), Newlines::Keep).c_str());
            return e.code;
        }
    }
    if (!o.character.empty()) {
        if (o.contactSheet || !o.source.library.empty())
            return usage(
                "--character brings its own mesh and library: drop --contact-sheet and "
                "--library");
        int cw = 0, ch = 0;
        std::tie(cw, ch) = parseSize(o.size.empty() ? "800x800" : o.size);
        std::optional<render::CharacterScene> video;
        Pose pose;
        try {
            video.emplace(render::loadCharacterScene(o.character, view,
                                                     o.framing == "mouth"
                                                         ? render::CharacterFraming::Mouth
                                                         : render::CharacterFraming::Face));
            pose =
                o.source.pose.empty() ? Pose{} : render::characterStillPose(*video, o.source.pose);
        } catch (const character::CharacterError& e) {
            std::fprintf(stderr, "articula render: %s\n", printable(e.what()).c_str());
            return 1;
        }
        return renderOrExit3([&] {
            const render::Image image = render::renderCharacterStill(*video, pose, cw, ch);
            writePngOutput(o.output, image);
            std::fprintf(stderr, "articula render: wrote %s (%dx%d, %s)\n", o.output.c_str(), cw,
                         ch, o.source.pose.empty() ? "at rest" : printable(o.source.pose).c_str());
            return 0;
        });
    }
    if (o.contactSheet) {
        if (!o.source.pose.empty()) return usage("--pose and --contact-sheet exclude each other");
        const PoseLibrary library =
            loadLibraryOrThrow(o.source.library.empty() ? defaultLibraryPath() : o.source.library);
        render::ContactSheetOptions sheet;
        sheet.columns = o.columns;
        sheet.view = view;
        if (!o.size.empty()) std::tie(sheet.cellWidth, sheet.cellHeight) = parseSize(o.size);
        const render::SheetSize size = render::contactSheetSize(library.poses.size(), sheet);
        if (size.width > render::kMaxContactSheetSide || size.height > render::kMaxContactSheetSide)
            return usage("the contact sheet would be " + std::to_string(size.width) + "x" +
                         std::to_string(size.height) + " pixels (" +
                         std::to_string(library.poses.size()) + " poses); at most " +
                         std::to_string(render::kMaxContactSheetSide) +
                         " on a side: use a smaller --size or other --columns");
        return renderOrExit3([&] {
            const render::Image image = render::renderContactSheet(library, sheet);
            writePngOutput(o.output, image);
            std::fprintf(stderr, "articula render: wrote %s (%zu poses, %dx%d)\n", o.output.c_str(),
                         library.poses.size(), image.width, image.height);
            return 0;
        });
    }
    int w = 0, h = 0;  // not a structured binding: clang 14 cannot capture one in the lambda
    std::tie(w, h) = parseSize(o.size.empty() ? "800x800" : o.size);
    const LoadedHead head = loadHead(o.source);
    return renderOrExit3([&] {
        render::OffscreenRenderer renderer(head.model, w, h);
        render::DrawOptions draw;
        draw.controlNet = o.net;
        const render::Image image = renderer.render(head.net, render::Camera::preset(view), draw);
        writePngOutput(o.output, image);
        std::fprintf(stderr, "articula render: wrote %s (%dx%d)\n", o.output.c_str(), w, h);
        return 0;
    });
}

const bool registered = registerCommand(
    "render", "Render the head, a pose, a contact sheet or a spoken phrase (no display needed)",
    [](CLI::App& sub) {
        auto o = std::make_shared<RenderOptions>();
        addPhraseOptions(sub, o->phrase,
                         "a phrase to speak: renders a video or PNG frames instead of a still");
        sub.remove_option(sub.get_option("--library"));
        sub.add_option("-o,--output", o->output,
                       "PNG for a still or a contact sheet; for a phrase a video (.mp4, .mkv, "
                       ".mov; H.264) or a frame pattern (frames/%05d.png, numbered from 0)")
            ->required();
        sub.add_option(
            "--size", o->size,
            "image size WxH (default 800x800 still, 720x720 video; for a contact "
            "sheet the size of one cell, default 220x220, the whole sheet at most 8192 a side)");
        sub.add_option("--view", o->view, "camera: front, three-quarter or side")
            ->check(CLI::IsMember({"front", "three-quarter", "side"}))
            ->capture_default_str();
        sub.add_flag("--net", o->net, "draw the control net's wireframe over the surface");
        addHeadSourceOptions(sub, o->source);
        sub.add_flag("--contact-sheet", o->contactSheet,
                     "every pose of the library in one labelled image");
        sub.add_option("--columns", o->columns, "contact sheet columns")
            ->check(finiteRange(1, 64))
            ->capture_default_str();
        sub.add_option("--fps", o->fps, "video frames per second (frame k at t = k/fps)")
            ->check(finiteRange(1.0, 240.0))
            ->capture_default_str();
        sub.add_option("--character", o->character,
                       "a character file (articula character fit): the user's own mesh speaks "
                       "the phrase, lit, with its base-colour textures; without a phrase a still, "
                       "--pose KEY a library pose or an Oculus viseme (viseme_PP or PP)");
        sub.add_option("--framing", o->framing,
                       "with --character: the whole face, or a close-up of the mouth")
            ->check(CLI::IsMember({"face", "mouth"}))
            ->capture_default_str();
        sub.add_option("--antialias", o->antialias,
                       "video edges: fxaa (on each frame, the default: far cheaper on a "
                       "software GL), msaa (4x multisampling), none")
            ->check(CLI::IsMember({"default", "msaa", "fxaa", "none"}))
            ->capture_default_str();
        sub.add_flag("--no-caption", o->noCaption,
                     "video: no subtitle of the phrase with the current sound highlighted");
        sub.callback([o] {
            if (!o->size.empty()) parseSize(o->size);
        });
        sub.footer(
            "Exit codes: 0 ok, 1 bad input (library, text), 2 bad usage, 3 cannot "
            "write or render (no GL, no ffmpeg).");
        return [o] { return runRender(*o); };
    });

}  // namespace
}  // namespace articula::cli
