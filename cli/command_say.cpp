// articula say: text to a parameter track (docs/TRACKS.md), streamed frame by frame.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "articula/atomic_output_stream.hpp"
#include "articula/library_io.hpp"
#include "articula/mouth_metrics.hpp"
#include "articula/muscle_field.hpp"
#include "articula/text_to_sounds.hpp"
#include "articula/timeline.hpp"
#include "articula/track_writer.hpp"
#include "articula/utf8.hpp"
#include "command_registry.hpp"

namespace articula::cli {
namespace {

// Texts larger than this are refused: the sounds list costs ~130 bytes a letter.
constexpr std::size_t kMaxTextBytes = 16u << 20;
// Reports beyond this many are counted, not printed one by one.
constexpr std::size_t kMaxPrintedReports = 50;

struct SayOptions {
    std::string text;
    CLI::Option* textOption = nullptr;  // set: the text was given (possibly empty)
    std::string file;
    std::string library;
    double fps = 30;
    std::string blend = "linear";
    double rate = 1.0;
    std::string format = "json";
    std::string output = "-";
    bool net = false;
    bool lenient = false;
    std::optional<double> pauseWord, pauseComma, pauseSentence;
    double padding = 0.2;
};

struct InputText {
    std::string bytes;
    std::string name;  // how reports name it: the file, "<stdin>" or "<text>"
};

std::string readStream(std::istream& in, const std::string& name) {
    std::string bytes;
    char buf[1 << 16];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        bytes.append(buf, static_cast<std::size_t>(in.gcount()));
        if (bytes.size() > kMaxTextBytes)
            throw std::runtime_error(name + ": the text is larger than " +
                                     std::to_string(kMaxTextBytes >> 20) + " MiB");
    }
    if (in.bad()) throw std::runtime_error("cannot read " + name);
    return bytes;
}

InputText readInput(const SayOptions& o) {
    if (!o.file.empty() && o.file != "-") {
        std::ifstream in(o.file, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read " + o.file + ": " + std::strerror(errno));
        return {readStream(in, o.file), o.file};
    }
    if (o.file == "-" || o.text == "-") return {readStream(std::cin, "<stdin>"), "<stdin>"};
    if (o.text.size() > kMaxTextBytes)
        throw std::runtime_error("<text>: the text is larger than 16 MiB");
    return {o.text, "<text>"};
}

void printReports(const InputText& input, const std::vector<TextReport>& reports) {
    if (reports.empty()) return;
    const LineIndex lines(input.bytes);
    for (std::size_t k = 0; k < reports.size() && k < kMaxPrintedReports; ++k) {
        const LineColumn at = lines.at(reports[k].offset);
        std::fprintf(stderr, "articula say: %s:%zu:%zu: %s\n", input.name.c_str(), at.line,
                     at.column, reports[k].message.c_str());
    }
    if (reports.size() > kMaxPrintedReports)
        std::fprintf(stderr, "articula say: %s: ... and %zu more characters without a pose\n",
                     input.name.c_str(), reports.size() - kMaxPrintedReports);
}

void writeFrames(const Timeline& timeline, const PoseField& field, const MouthMeter& meter,
                 const TrackHeader& header, TrackWriter& writer) {
    writer.begin(header, timeline.sounds());
    const std::size_t frames = frameCount(timeline.duration(), header.fps);
    std::vector<PoseWeight> state;
    std::vector<glm::dvec3> net;
    for (std::size_t k = 0; k < frames; ++k) {
        TrackFrame frame;
        frame.t = frameTime(k, header.fps);
        frame.sound = timeline.soundAt(frame.t);
        frame.key = timeline.sounds()[frame.sound].sound.key;
        timeline.stateAt(frame.t, state);
        const std::vector<MuscleActivation> muscles = field.amplitudes(state);
        frame.muscles = muscles;
        field.net(state, net);
        const MouthMetrics mouth = meter.measure(net);
        frame.mouthOpen = mouth.open;
        frame.mouthWidth = mouth.width;
        frame.protrusion = mouth.protrusion;
        frame.net = net;
        writer.frame(frame);
    }
    writer.end();
}

int runSay(const SayOptions& o) {
    const bool haveText = o.textOption->count() > 0;
    if (haveText == !o.file.empty()) {
        std::fprintf(stderr, "articula say: give the text as TEXT, or -f FILE, or - for stdin\n");
        return 2;
    }
    const auto blend = parseBlendMode(o.blend);
    const auto format = parseTrackFormat(o.format);
    if (o.net && format == TrackFormat::Csv) {
        std::fprintf(stderr, "articula say: --net needs --format json (CSV has one row a frame)\n");
        return 2;
    }

    const InputText input = readInput(o);
    const std::string libraryPath = o.library.empty() ? defaultLibraryPath() : o.library;
    const LoadResult loaded = loadLibrary(libraryPath);
    if (!loaded.ok()) {
        std::fputs(loaded.formatted().c_str(), stderr);
        return 1;
    }
    if (!loaded.issues.empty()) std::fputs(loaded.formatted().c_str(), stderr);  // warnings
    const PoseLibrary& library = *loaded.library;

    TextOptions textOptions;
    textOptions.lenient = o.lenient;
    textOptions.rate = o.rate;
    textOptions.wordPause = o.pauseWord;
    textOptions.commaPause = o.pauseComma;
    textOptions.sentencePause = o.pauseSentence;
    SoundSequence sounds;
    try {
        sounds = textToSounds(input.bytes, library, textOptions);
    } catch (const Utf8Error& e) {
        const LineColumn at = LineIndex(input.bytes).at(e.offset());
        std::fprintf(stderr, "articula say: %s:%zu:%zu: %s\n", input.name.c_str(), at.line,
                     at.column, e.what());
        return 1;
    }
    printReports(input, sounds.reports);

    TimelineOptions timelineOptions;
    timelineOptions.blend = *blend;
    timelineOptions.restPadding = o.padding;
    const Timeline timeline(library, std::move(sounds.sounds), timelineOptions);
    const PoseField field(library);
    const MouthMeter meter(library.head);

    TrackHeader header;
    header.library = library.name.empty() ? libraryPath : library.name;
    header.fps = o.fps;
    header.duration = timeline.duration();
    header.blend = *blend;
    for (const Muscle& m : library.muscles) header.muscles.push_back(m.name);
    header.net = o.net;

    if (o.output == "-") {
        std::ios::sync_with_stdio(false);
        try {
            writeFrames(timeline, field, meter, header, *makeTrackWriter(*format, std::cout));
        } catch (const std::runtime_error& e) {
            std::fprintf(stderr, "articula say: stdout: %s\n", e.what());
            return 3;
        }
        return 0;
    }
    try {
        AtomicOutputStream out(o.output);
        try {
            writeFrames(timeline, field, meter, header, *makeTrackWriter(*format, out));
        } catch (const std::runtime_error&) {
            if (!out.error().empty()) throw std::runtime_error(out.error());
            throw;
        }
        out.commit();
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "articula say: %s\n", e.what());
        return 3;
    }
    std::fprintf(stderr, "articula say: wrote %s (%zu sounds, %zu frames, %.3f s)\n",
                 o.output.c_str(), timeline.sounds().size(), frameCount(timeline.duration(), o.fps),
                 timeline.duration());
    return 0;
}

const bool registered = registerCommand(
    "say", "Turn text into a parameter track (JSON or CSV, one frame per line/row)",
    [](CLI::App& sub) {
        auto o = std::make_shared<SayOptions>();
        o->textOption = sub.add_option("TEXT", o->text, "the text to speak (UTF-8); - reads stdin");
        sub.add_option("-f,--file", o->file, "read the text from FILE (- for stdin)");
        sub.add_option("--library", o->library,
                       "pose library JSON (default: the shipped Russian poses/ru.json)");
        sub.add_option("--fps", o->fps, "frames per second, frames at t = k/fps")
            ->check(CLI::Range(1.0, 1000.0))
            ->capture_default_str();
        sub.add_option("--blend", o->blend, "linear (the paper), eased, hold or dominance")
            ->check(CLI::IsMember({"linear", "eased", "hold", "dominance"}))
            ->capture_default_str();
        sub.add_option("--rate", o->rate, "speech rate: every sound and pause lasts 1/R as long")
            ->check(CLI::Range(0.05, 20.0))
            ->capture_default_str();
        sub.add_option("--format", o->format, "track format: json or csv")
            ->check(CLI::IsMember({"json", "csv"}))
            ->capture_default_str();
        sub.add_option("-o,--output", o->output,
                       "file to write (atomically, streamed through a temporary file); - is "
                       "stdout")
            ->capture_default_str();
        sub.add_flag("--net", o->net,
                     "JSON: add each frame's deformed control net, nu*nv [x,y,z], i + nu*j");
        sub.add_flag("--lenient", o->lenient,
                     "replace invalid UTF-8 by U+FFFD (reported) instead of failing");
        sub.add_option("--pause-word", o->pauseWord, "seconds a space / line break pauses")
            ->check(CLI::Range(0.0, 10.0));
        sub.add_option("--pause-comma", o->pauseComma, "seconds , ; : - pause")
            ->check(CLI::Range(0.0, 10.0));
        sub.add_option("--pause-sentence", o->pauseSentence, "seconds . ! ? ... pause")
            ->check(CLI::Range(0.0, 10.0));
        sub.add_option("--padding", o->padding, "seconds of rest before and after the text")
            ->check(CLI::Range(0.0, 10.0))
            ->capture_default_str();
        sub.footer(
            "Reports (letters without a pose, with file:line:column) go to stderr. Exit codes: "
            "0 ok, 1 bad input (library, UTF-8), 2 bad usage, 3 cannot write the output. "
            "Formats: docs/TRACKS.md.");
        return [o] { return runSay(*o); };
    });

}  // namespace
}  // namespace articula::cli
