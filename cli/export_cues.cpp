#include "export_cues.hpp"

#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "articula/io/atomic_output_stream.hpp"
#include "articula/speech/cue_rules.hpp"
#include "articula/speech/cue_writer.hpp"
#include "finite_range.hpp"

namespace articula::cli {

const std::vector<std::string>& cueExportFormats() {
    static const std::vector<std::string> formats{"dat", "rhubarb-tsv", "rhubarb-json",
                                                  "rhubarb-xml"};
    return formats;
}

bool isCueExportFormat(const std::string& format) {
    return parseCueFormat(format).has_value();
}

void addCueExportOptions(CLI::App& sub, CueExportOptions& o) {
    sub.add_option("--mouth-set", o.mouthSet,
                   "cue formats: the shapes written, rhubarb (A-H, X) or oculus (the 15 "
                   "visemes), through the library's cue map")
        ->check(CLI::IsMember({"rhubarb", "oculus"}))
        ->capture_default_str();
    sub.add_option(
           "--dat-fps", o.datFps,
           "dat: frames per second (Moho's project rate); also the cue rules' rate unless --fps")
        ->check(finiteRange(1.0, 1000.0))
        ->capture_default_str();
    sub.add_flag("--preston-blair", o.prestonBlair,
                 "dat: Preston Blair names (MBP etc E AI O U FV L rest) instead of A-H, X, as "
                 "OpenToonz needs");
    sub.add_option("--sound-file", o.soundFile,
                   "rhubarb-json/xml: the recording named in the metadata");
}

int exportCues(const std::string& formatName, const PhraseOptions& phraseOptions,
               const CueExportOptions& o, const std::string& output) {
    const CueFormat format = *parseCueFormat(formatName);
    const MouthSet set = *parseMouthSet(o.mouthSet);
    if (o.prestonBlair && (format != CueFormat::MohoDat || set != MouthSet::Rhubarb)) {
        std::fprintf(stderr,
                     "articula export: --preston-blair names Rhubarb shapes in a dat file\n");
        return 2;
    }
    Phrase phrase;
    CueTrack track;
    CueRules rules;
    rules.fps = o.fps.value_or(o.datFps);
    rules.snapToFrames = format == CueFormat::MohoDat;
    try {
        phrase = preparePhrase(phraseOptions, "export");
        track = applyCueRules(cuesFromTimeline(*phrase.timeline, phrase.library, set), rules);
    } catch (const PhraseError& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return e.code;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "articula export: %s: %s\n", phrase.libraryPath.c_str(), e.what());
        return 1;
    }
    track.soundFile = o.soundFile;
    for (const TimeSpan& span : phrase.lowConfidence)
        track.lowConfidence.push_back({span.start, span.end});
    CueWriteOptions write;
    write.fps = rules.fps;  // the dat's frames are the rules' frames
    write.prestonBlairNames = o.prestonBlair;
    std::size_t written = 0;
    try {
        if (output == "-") {
            written = writeCues(track, format, std::cout, write);
            std::fprintf(stderr, "articula export: wrote %zu %s cues (%.2f s)\n", written,
                         std::string(mouthSetName(set)).c_str(), track.duration);
            return 0;
        }
        AtomicOutputStream out(output);
        try {
            written = writeCues(track, format, out, write);
        } catch (const std::runtime_error&) {
            if (!out.error().empty()) throw std::runtime_error(out.error());
            throw;
        }
        out.commit();
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "articula export: %s\n", e.what());
        return 3;
    }
    std::fprintf(stderr, "articula export: wrote %s (%zu %s cues, %.2f s)\n", output.c_str(),
                 written, std::string(mouthSetName(set)).c_str(), track.duration);
    return 0;
}

}  // namespace articula::cli
