#include "render_motion.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "articula/audio/temporary_wav.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/render/character_scene.hpp"
#include "articula/render/frame_sink.hpp"
#include "articula/render/phrase_frames.hpp"
#include "articula/render/video_render.hpp"

namespace articula::cli {
namespace {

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
    // The character's mesh (Assimp in its own process, or a glTF decoded) and its binding load
    // on a second thread while the phrase is read and spoken: a short phrase's video spent a
    // third of its time before the first frame.
    std::future<render::CharacterScene> characterLoad;
    if (!o.character.empty())
        characterLoad = std::async(std::launch::async, [&o] {
            return render::loadCharacterScene(
                o.character, o.view,
                o.mouthFraming ? render::CharacterFraming::Mouth : render::CharacterFraming::Face);
        });
    Phrase phrase = preparePhrase(o.phrase, "render");
    const Timeline& timeline = *phrase.timeline;
    const PoseField field(phrase.library);
    // A video carries what is heard (the espeak speech, the recording); PNG frames cannot, so
    // say where it is.
    std::optional<TemporaryWav> wav;
    if (phrase.audio) {
        if (render::frameSinkKind(o.output) == render::FrameSinkKind::Video)
            wav.emplace(o.output, *phrase.audio);
        else
            std::fprintf(stderr,
                         "articula render: PNG frames carry no sound; `articula say ... --wav "
                         "FILE` writes the speech on the same clock\n");
    }
    // ffmpeg starts (its libraries, x264) while the character's binding is still being made.
    auto sink = render::openFrameSink(o.output, o.width, o.height, o.fps, wav ? wav->path() : "");
    std::optional<render::CharacterScene> character;
    if (characterLoad.valid()) {
        try {
            character.emplace(characterLoad.get());
        } catch (const character::CharacterError& e) {
            throw PhraseError(1, e.what());
        }
        for (const auto& note : character->notes)
            std::fprintf(stderr, "articula render: %s\n", printable(note).c_str());
    }

    render::VideoSettings settings;
    settings.width = o.width;
    settings.height = o.height;
    settings.view = o.view;
    settings.controlNet = o.net;
    settings.caption = o.caption && o.phrase.cues.empty();  // a cue file has no text to show
    settings.captionText = phrase.input.bytes;
    // FXAA by default, the built-in head's too: on llvmpipe 4x multisampling costs about as
    // much as the rest of the frame (bench/RESULTS.md); --antialias msaa keeps it.
    const Antialias aa = o.antialias != Antialias::Default ? o.antialias : Antialias::Fxaa;
    settings.multisamples = aa == Antialias::Msaa ? 4 : 0;
    settings.smoothEdges = aa == Antialias::Fxaa;
    const std::size_t frames = frameCount(timeline.duration(), o.fps);
    const bool tty = o.progress && isatty(STDERR_FILENO);
    const auto start = std::chrono::steady_clock::now();
    // ARTICULA_RENDER_PHASES=1 prints where the time went (with a glFinish a frame).
    const char* phasesEnv = std::getenv("ARTICULA_RENDER_PHASES");
    const bool phases = phasesEnv && std::string(phasesEnv) == "1";
    render::VideoTimes times;
    const auto progress = [&](std::size_t done, std::size_t total) {
        if (tty && (done % 5 == 0 || done == total))
            drawProgress(
                done, total,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        return true;
    };
    const render::VideoSampler head = render::phraseFrames(timeline, field, o.fps);
    if (character)
        render::renderMeshVideo(character->scene, character->camera, settings, frames,
                                render::characterFrames(*character, head), *sink, progress,
                                phases ? &times : nullptr);
    else
        render::renderVideo(phrase.library.head, settings, frames, head, *sink, progress,
                            phases ? &times : nullptr);
    if (tty) std::fputc('\n', stderr);
    std::fprintf(stderr,
                 "articula render: wrote %s (%zu frames, %.2f s at %g fps, %dx%d%s%s%s)%s\n",
                 o.output.c_str(), frames, timeline.duration(), o.fps, o.width, o.height,
                 wav && phrase.audioPath.empty() ? ", with the speech as AAC" : "",
                 wav && !phrase.audioPath.empty() ? ", with the recording " : "",
                 wav && !phrase.audioPath.empty() ? phrase.audioPath.c_str() : "",
                 phrase.rough ? " (ROUGH: audio-only lip sync, no transcript)" : "");
    if (phases) {
        const double n = frames ? double(frames) / 1000.0 : 1.0;
        std::fprintf(stderr,
                     "articula render: %zu frames in %.2f s (%.1f fps), tessellation %dx%d; ms a "
                     "frame: sample %.2f, draw %.2f, read-back %.2f, caption %.2f, waiting for "
                     "the writer %.2f; finishing %.2f s\n",
                     frames, times.total, times.total > 0 ? frames / times.total : 0.0,
                     times.sampling.su, times.sampling.sv, times.sample / n, times.draw / n,
                     times.readBack / n, times.caption / n, times.queueWait / n, times.finish);
    }
    return 0;
}

}  // namespace articula::cli
