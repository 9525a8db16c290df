#include "articula/speech/cue_writer.hpp"

#include <cmath>
#include <stdexcept>

#include "articula/io/strict_json.hpp"

namespace articula {
namespace {

struct CentiCue {
    long long start, end;  // centiseconds
    std::string value;
};

// Rhubarb's own resolution: boundaries on 0.01 s, empty cues dropped, equal neighbours
// merged, the first cue from 0.
std::vector<CentiCue> centiseconds(const CueTrack& track) {
    std::vector<CentiCue> out;
    auto add = [&](long long s, long long e, const std::string& value) {
        if (!out.empty() && out.back().value == value)
            out.back().end = e;
        else
            out.push_back({s, e, value});
    };
    const std::string idle(idleShape(*track.set));
    long long reached = 0;
    for (const MouthCue& cue : track.cues) {
        const long long s = std::max(reached, std::llround(cue.start * 100.0));
        const long long e = std::llround(cue.end * 100.0);
        if (e <= s) continue;
        if (s > reached) add(reached, s, idle);  // a gap (or the start) shows the idle shape
        add(s, e, cue.value);
        reached = e;
    }
    return out;
}

std::string seconds(long long cs) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%lld.%02lld", cs / 100, cs % 100);
    return buf;
}

std::string xmlEscaped(std::string_view s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

long long durationCs(const CueTrack& track, const std::vector<CentiCue>& cues) {
    const long long end = cues.empty() ? 0 : cues.back().end;
    return std::max(end, std::llround(track.duration * 100.0));
}

std::size_t writeTsv(const CueTrack& track, std::ostream& out) {
    const auto cues = centiseconds(track);
    for (const CentiCue& c : cues) out << seconds(c.start) << '\t' << c.value << '\n';
    // Rhubarb's last line: the end of the recording, the mouth closed.
    out << seconds(durationCs(track, cues)) << '\t' << idleShape(*track.set) << '\n';
    return cues.size();
}

std::size_t writeJson(const CueTrack& track, std::ostream& out) {
    const auto cues = centiseconds(track);
    const std::string file =
        OrderedJson(track.soundFile).dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
    out << "{\n  \"metadata\": {\n    \"soundFile\": " << file
        << ",\n    \"duration\": " << seconds(durationCs(track, cues));
    if (!track.lowConfidence.empty()) {
        out << ",\n    \"lowConfidence\": [";
        for (std::size_t k = 0; k < track.lowConfidence.size(); ++k)
            out << (k ? ", " : "")
                << "{ \"start\": " << seconds(std::llround(track.lowConfidence[k].start * 100.0))
                << ", \"end\": " << seconds(std::llround(track.lowConfidence[k].end * 100.0))
                << " }";
        out << "]";
    }
    out << "\n  },\n  \"mouthCues\": [\n";
    for (std::size_t k = 0; k < cues.size(); ++k)
        out << "    { \"start\": " << seconds(cues[k].start)
            << ", \"end\": " << seconds(cues[k].end) << ", \"value\": \"" << cues[k].value << "\" }"
            << (k + 1 < cues.size() ? ",\n" : "\n");
    out << "  ]\n}\n";
    return cues.size();
}

std::size_t writeXml(const CueTrack& track, std::ostream& out) {
    const auto cues = centiseconds(track);
    out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<rhubarbResult>\n  <metadata>\n"
        << "    <soundFile>" << xmlEscaped(track.soundFile) << "</soundFile>\n"
        << "    <duration>" << seconds(durationCs(track, cues)) << "</duration>\n"
        << "  </metadata>\n  <mouthCues>\n";
    for (const CentiCue& c : cues)
        out << "    <mouthCue start=\"" << seconds(c.start) << "\" end=\"" << seconds(c.end)
            << "\">" << c.value << "</mouthCue>\n";
    out << "  </mouthCues>\n</rhubarbResult>\n";
    return cues.size();
}

// Rhubarb's dat: on its centisecond cues, a key at the frame each cue starts in (frame
// 1 + floor(fps * start), an earlier cue keeping a frame two cues start in), and a closed
// mouth at the frame the track ends in (one later when that frame has a key already).
std::size_t writeDat(const CueTrack& track, std::ostream& out, const CueWriteOptions& o) {
    const bool pb = o.prestonBlairNames && *track.set == MouthSet::Rhubarb;
    auto name = [&](const std::string& shape) {
        return pb ? std::string(prestonBlairName(shape)) : shape;
    };
    // (1e-9: a centisecond on a frame's start, 0.25 s at 24 fps, is that frame, not the one
    // before it by a rounding of the product.)
    auto frameOf = [&](long long cs) {
        return 1 + static_cast<long long>(o.fps * static_cast<double>(cs) / 100.0 + 1e-9);
    };
    out << "MohoSwitch1\n";
    const auto cues = centiseconds(track);
    long long last = 0;
    std::size_t keys = 0;
    for (const CentiCue& c : cues) {
        const long long frame = frameOf(c.start);
        if (frame == last) continue;
        out << frame << ' ' << name(c.value) << '\n';
        last = frame;
        ++keys;
    }
    long long end = frameOf(durationCs(track, cues));
    if (end == last) ++end;
    out << end << ' ' << name(std::string(idleShape(*track.set))) << '\n';
    return keys;
}

}  // namespace

std::string_view cueFormatName(CueFormat format) {
    switch (format) {
        case CueFormat::MohoDat:
            return "dat";
        case CueFormat::RhubarbTsv:
            return "rhubarb-tsv";
        case CueFormat::RhubarbJson:
            return "rhubarb-json";
        case CueFormat::RhubarbXml:
            return "rhubarb-xml";
    }
    return "dat";
}

std::optional<CueFormat> parseCueFormat(std::string_view name) {
    for (CueFormat f :
         {CueFormat::MohoDat, CueFormat::RhubarbTsv, CueFormat::RhubarbJson, CueFormat::RhubarbXml})
        if (name == cueFormatName(f)) return f;
    return std::nullopt;
}

std::string_view prestonBlairName(std::string_view s) {
    static const std::pair<const char*, const char*> names[] = {
        {"A", "MBP"}, {"B", "etc"}, {"C", "E"}, {"D", "AI"},  {"E", "O"},
        {"F", "U"},   {"G", "FV"},  {"H", "L"}, {"X", "rest"}};
    for (const auto& [letter, name] : names)
        if (s == letter) return name;
    return s;
}

std::size_t writeCues(const CueTrack& track, CueFormat format, std::ostream& out,
                      const CueWriteOptions& options) {
    if (!track.set) throw std::invalid_argument("a cue file needs a mouth set (rhubarb or oculus)");
    if (!(options.fps > 0) || !std::isfinite(options.fps))
        throw std::invalid_argument("cue fps must be > 0");
    std::size_t written = 0;
    switch (format) {
        case CueFormat::MohoDat:
            written = writeDat(track, out, options);
            break;
        case CueFormat::RhubarbTsv:
            written = writeTsv(track, out);
            break;
        case CueFormat::RhubarbJson:
            written = writeJson(track, out);
            break;
        case CueFormat::RhubarbXml:
            written = writeXml(track, out);
            break;
    }
    out.flush();
    if (!out) throw std::runtime_error("cannot write the cue file");
    return written;
}

}  // namespace articula
