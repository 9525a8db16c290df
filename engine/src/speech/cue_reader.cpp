// Cue files in (cue_reader.hpp). Every format is read into the same CueTrack; each check
// that fails names its place: line:column for the line formats and XML, a JSON pointer for
// JSON (the strict parser's line:column for its syntax errors).
#include "articula/speech/cue_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <pugixml.hpp>
#include <vector>

#include "articula/io/json_reader.hpp"
#include "articula/io/strict_json.hpp"
#include "articula/io/utf8.hpp"

namespace articula {
namespace {

constexpr double kTimeSlack = 1e-9;  // seconds two times may differ by and still be equal

std::string quotedText(std::string_view s) {
    return quoteForMessage(shortenForMessage(s));
}

struct Field {
    std::string_view text;
    std::size_t offset;
};

struct Line {
    std::size_t number;  // 1-based
    std::size_t offset;  // of its first byte
    std::vector<Field> fields;
};

class LineFile {
  public:
    explicit LineFile(std::string_view bytes) : bytes_(bytes), index_(bytes) {
        std::size_t pos = bytes.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0, number = 1;
        while (pos < bytes.size()) {
            std::size_t end = bytes.find('\n', pos);
            if (end == std::string_view::npos) end = bytes.size();
            Line line{number++, pos, {}};
            std::size_t k = pos;
            while (k < end) {
                while (k < end && (bytes[k] == ' ' || bytes[k] == '\t' || bytes[k] == '\r')) ++k;
                const std::size_t start = k;
                while (k < end && bytes[k] != ' ' && bytes[k] != '\t' && bytes[k] != '\r') ++k;
                if (k > start) line.fields.push_back({bytes.substr(start, k - start), start});
            }
            lines_.push_back(std::move(line));
            pos = end + 1;
        }
    }
    const std::vector<Line>& lines() const { return lines_; }
    CueError error(std::size_t offset, const std::string& message) const {
        const LineColumn at = index_.at(offset);
        return CueError(at.line, at.column, message);
    }
    // The line's text after its first field (a Papagayo name or text may contain spaces).
    std::string_view rest(const Line& line) const {
        std::size_t end = bytes_.find('\n', line.offset);
        if (end == std::string_view::npos) end = bytes_.size();
        std::string_view s = bytes_.substr(line.offset, end - line.offset);
        while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
            s.remove_suffix(1);
        while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
        return s;
    }
    std::size_t endOffset() const { return bytes_.size(); }

  private:
    std::string_view bytes_;
    LineIndex index_;
    std::vector<Line> lines_;
};

bool isComment(const Line& line) {
    return !line.fields.empty() && line.fields[0].text.front() == '#';
}

// A time in seconds: a finite decimal number >= 0.
double timeField(const LineFile& file, const Field& f, const char* what) {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(f.text.data(), f.text.data() + f.text.size(), v);
    if (ec != std::errc() || ptr != f.text.data() + f.text.size() || !std::isfinite(v))
        throw file.error(f.offset, std::string(what) + " must be a number of seconds, got " +
                                       quotedText(f.text));
    if (v < 0)
        throw file.error(f.offset, std::string(what) + " must be >= 0, got " + quotedText(f.text));
    return v;
}

long long wholeField(const LineFile& file, const Field& f, const std::string& what, long long min) {
    long long v = 0;
    const auto [ptr, ec] = std::from_chars(f.text.data(), f.text.data() + f.text.size(), v);
    if (ec != std::errc() || ptr != f.text.data() + f.text.size() || v < min || v > (1LL << 40))
        throw file.error(f.offset, what + " must be a whole number >= " + std::to_string(min) +
                                       ", got " + quotedText(f.text));
    return v;
}

MouthCue cueOf(double start, double end, const Field& value) {
    return MouthCue{start, end, std::string(value.text), value.offset, value.text.size(), {}};
}

// ---- Line formats ------------------------------------------------------------------------

CueTrack readTsv(const LineFile& file, std::size_t columns) {
    CueTrack track;
    const Line* previous = nullptr;
    double previousTime = 0.0;
    std::size_t firstLine = 0;
    for (const Line& line : file.lines()) {
        if (line.fields.empty() || isComment(line)) continue;
        if (firstLine == 0) firstLine = line.number;
        if (line.fields.size() != columns) {
            const std::size_t at = line.fields.size() > columns ? line.fields[columns].offset
                                                                : line.fields.back().offset;
            throw file.error(at, "expected " + std::to_string(columns) + " fields (" +
                                     (columns == 2 ? "START SHAPE" : "START END KEY") +
                                     ", as on line " + std::to_string(firstLine) + "), got " +
                                     std::to_string(line.fields.size()));
        }
        const double start = timeField(file, line.fields[0], "the start");
        if (columns == 2) {  // Rhubarb: each line starts a cue; the last one is the end
            if (previous && start < previousTime - kTimeSlack)
                throw file.error(line.fields[0].offset, "the time " +
                                                            std::string(line.fields[0].text) +
                                                            " is before the previous line's " +
                                                            std::string(previous->fields[0].text));
            // A line at the time of the one before still has its shape checked (an empty cue,
            // dropped once the set is known), as the last line's.
            if (previous)
                track.cues.push_back(
                    cueOf(previousTime, std::max(start, previousTime), previous->fields[1]));
            previous = &line;
            previousTime = std::max(start, previousTime);
            track.duration = previousTime;
            continue;
        }
        const double end = timeField(file, line.fields[1], "the end");
        if (!(end > start))
            throw file.error(line.fields[1].offset, "the cue ends (" +
                                                        std::string(line.fields[1].text) +
                                                        ") where or before it starts (" +
                                                        std::string(line.fields[0].text) + ")");
        if (!track.cues.empty() && start < track.cues.back().end - kTimeSlack)
            throw file.error(line.fields[0].offset,
                             "the cue starts (" + std::string(line.fields[0].text) +
                                 ") before the previous one ends (" +
                                 jsonNumberText(track.cues.back().end) + ")");
        track.cues.push_back(cueOf(start, end, line.fields[2]));
        track.duration = end;
    }
    if (firstLine == 0) throw file.error(0, "no cues: the file is empty");
    // Rhubarb's last line ends the track; its shape is still checked (an empty cue, dropped
    // once the set is known).
    if (previous) track.cues.push_back(cueOf(previousTime, previousTime, previous->fields[1]));
    return track;
}

CueTrack readDat(const LineFile& file, double fps) {
    CueTrack track;
    bool header = false;
    struct Key {
        long long frame;
        Field name;
    };
    std::vector<Key> keys;
    for (const Line& line : file.lines()) {
        if (line.fields.empty()) continue;
        if (!header) {  // detection found "MohoSwitch1" first
            header = true;
            if (line.fields.size() > 1)
                throw file.error(line.fields[1].offset, "the header line is \"MohoSwitch1\" alone");
            continue;
        }
        if (line.fields.size() != 2)
            throw file.error(line.fields.size() > 2 ? line.fields[2].offset : line.fields[0].offset,
                             "expected FRAME NAME, got " + std::to_string(line.fields.size()) +
                                 (line.fields.size() == 1 ? " field" : " fields"));
        const long long frame = wholeField(file, line.fields[0], "the frame", 1);
        if (!keys.empty() && frame < keys.back().frame)
            throw file.error(line.fields[0].offset, "frame " + std::to_string(frame) +
                                                        " is before the previous key's " +
                                                        std::to_string(keys.back().frame));
        if (!keys.empty() && frame == keys.back().frame)  // the later key of a frame is shown
            keys.back().name = line.fields[1];
        else
            keys.push_back({frame, line.fields[1]});
    }
    if (keys.empty()) throw file.error(file.endOffset(), "no switch keys after \"MohoSwitch1\"");
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const long long next = k + 1 < keys.size() ? keys[k + 1].frame : keys[k].frame + 1;
        track.cues.push_back(cueOf(static_cast<double>(keys[k].frame - 1) / fps,
                                   static_cast<double>(next - 1) / fps, keys[k].name));
    }
    track.duration = track.cues.back().end;
    return track;
}

// A Papagayo project: header, then voices of phrases of words of phonemes, each with counts.
class PgoReader {
  public:
    explicit PgoReader(const LineFile& file) : file_(file) {
        for (const Line& line : file.lines()) lines_.push_back(&line);
    }

    CueTrack read() {
        CueTrack track;
        next("the header");  // detection checked "lipsync version 1"
        track.soundFile = std::string(file_.rest(next("the sound file")));
        const long long fps = whole(next("the frame rate"), "the frame rate", 1);
        const long long soundFrames =
            whole(next("the length in frames"), "the length in frames", 0);
        const long long voices = whole(next("the number of voices"), "the number of voices", 0);
        long long endFrame = soundFrames;
        if (voices > 0) {  // the first voice drives the face
            next("the voice's name");
            next("the voice's text");
            const long long phrases =
                whole(next("the number of phrases"), "the number of phrases", 0);
            long long reached = 0;
            for (long long p = 0; p < phrases; ++p) {
                next("the phrase's text");
                const long long start =
                    whole(next("the phrase's start frame"), "the phrase's start frame", 0);
                const long long end =
                    whole(next("the phrase's end frame"), "the phrase's end frame", start);
                const long long words =
                    whole(next("the number of words"), "the number of words", 0);
                std::vector<std::pair<long long, Field>> phonemes;
                for (long long w = 0; w < words; ++w) {
                    const Line& word = next("a word (TEXT START END PHONEMES)");
                    if (word.fields.size() != 4)
                        throw file_.error(word.fields.back().offset,
                                          "expected a word: TEXT START END PHONEMES, got " +
                                              std::to_string(word.fields.size()) + " fields");
                    wholeField(file_, word.fields[1], "the word's start frame", 0);
                    wholeField(file_, word.fields[2], "the word's end frame", 0);
                    const long long count =
                        wholeField(file_, word.fields[3], "the number of phonemes", 0);
                    for (long long k = 0; k < count; ++k) {
                        const Line& ph = next("a phoneme (FRAME NAME)");
                        if (ph.fields.size() != 2)
                            throw file_.error(ph.fields.back().offset,
                                              "expected a phoneme: FRAME NAME, got " +
                                                  std::to_string(ph.fields.size()) + " fields");
                        phonemes.push_back(
                            {wholeField(file_, ph.fields[0], "the phoneme's frame", 0),
                             ph.fields[1]});
                    }
                }
                std::stable_sort(phonemes.begin(), phonemes.end(),
                                 [](const auto& a, const auto& b) { return a.first < b.first; });
                for (std::size_t k = 0; k < phonemes.size(); ++k) {
                    const long long from = std::max(phonemes[k].first, reached);
                    const long long to = k + 1 < phonemes.size()
                                             ? phonemes[k + 1].first
                                             : std::max(end + 1, phonemes[k].first + 1);
                    if (to <= from) continue;
                    track.cues.push_back(cueOf(double(from) / double(fps), double(to) / double(fps),
                                               phonemes[k].second));
                    reached = to;
                    endFrame = std::max(endFrame, to);
                }
            }
        }
        track.duration = double(endFrame) / double(fps);
        return track;
    }

  private:
    const Line& next(const std::string& what) {
        while (at_ < lines_.size() && lines_[at_]->fields.empty() && !wantsText(what)) ++at_;
        if (at_ >= lines_.size())
            throw file_.error(file_.endOffset(), "the file ends where " + what + " should be");
        return *lines_[at_++];
    }
    // Texts may be empty lines (a voice with no text); numbers and names may not.
    static bool wantsText(const std::string& what) {
        return what.find("text") != std::string::npos;
    }
    long long whole(const Line& line, const std::string& what, long long min) {
        if (line.fields.size() != 1)
            throw file_.error(line.fields.empty() ? line.offset : line.fields.back().offset,
                              "expected " + what + " alone on the line");
        return wholeField(file_, line.fields[0], what, min);
    }

    const LineFile& file_;
    std::vector<const Line*> lines_;
    std::size_t at_ = 0;
};

// ---- JSON --------------------------------------------------------------------------------

double jsonTime(const OrderedJson& v, const std::string& ptr) {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
        throw CueError(ptr, "must be a number of seconds, got " + describeJson(v));
    const double t = v.get<double>();
    if (t < 0) throw CueError(ptr, "must be >= 0, got " + describeJson(v));
    return t;
}

CueTrack readJson(std::string_view bytes) {
    StrictJson doc = parseStrictJson(bytes);
    for (const JsonProblem& p : doc.problems)
        if (p.fatal) {
            if (p.line > 0) throw CueError(p.line, p.column, p.message);
            throw CueError(p.pointer, p.message);
        }
    const OrderedJson& root = doc.value;
    if (!root.is_object())
        throw CueError("", "a Rhubarb JSON file is an object {metadata, mouthCues}, got " +
                               describeJson(root));
    CueTrack track;
    if (auto m = root.find("metadata"); m != root.end()) {
        if (!m->is_object())
            throw CueError("/metadata", "must be an object, got " + describeJson(*m));
        if (auto f = m->find("soundFile"); f != m->end()) {
            if (!f->is_string())
                throw CueError("/metadata/soundFile", "must be a string, got " + describeJson(*f));
            track.soundFile = f->get<std::string>();
        }
        if (auto d = m->find("duration"); d != m->end())
            track.duration = jsonTime(*d, "/metadata/duration");
    }
    const auto cues = root.find("mouthCues");
    if (cues == root.end()) throw CueError("/mouthCues", "required field is missing");
    if (!cues->is_array())
        throw CueError("/mouthCues", "must be an array, got " + describeJson(*cues));
    for (std::size_t k = 0; k < cues->size(); ++k) {
        const OrderedJson& c = (*cues)[k];
        const std::string ptr = pointerAt("/mouthCues", k);
        if (!c.is_object())
            throw CueError(ptr, "a cue is an object {start, end, value}, got " + describeJson(c));
        for (const char* name : {"start", "end", "value"})
            if (!c.contains(name))
                throw CueError(pointerAt(ptr, name), "required field is missing");
        const double start = jsonTime(c["start"], ptr + "/start");
        const double end = jsonTime(c["end"], ptr + "/end");
        if (!c["value"].is_string() || c["value"].get<std::string>().empty())
            throw CueError(ptr + "/value",
                           "must be a mouth shape name, got " + describeJson(c["value"]));
        if (end < start)
            throw CueError(ptr + "/end", "the cue ends (" + jsonNumberText(end) +
                                             ") before it starts (" + jsonNumberText(start) + ")");
        if (!track.cues.empty() && start < track.cues.back().end - kTimeSlack)
            throw CueError(ptr + "/start", "the cue starts (" + jsonNumberText(start) +
                                               ") before the previous one ends (" +
                                               jsonNumberText(track.cues.back().end) + ")");
        // An empty cue is kept until its shape is checked (resolveSet), then dropped.
        track.cues.push_back(
            MouthCue{start, end, c["value"].get<std::string>(), 0, 0, ptr + "/value"});
    }
    for (const MouthCue& c : track.cues)  // the last cue that lasts (empty ones are dropped)
        if (c.end > c.start) track.duration = std::max(track.duration, c.end);
    return track;
}

// ---- XML ---------------------------------------------------------------------------------

class XmlFile {
  public:
    explicit XmlFile(std::string_view bytes) : index_(bytes) {}
    CueError at(std::ptrdiff_t offset, const std::string& message) const {
        const LineColumn lc =
            index_.at(static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, offset)));
        return CueError(lc.line, lc.column, message);
    }
    CueError at(const pugi::xml_node& node, const std::string& message) const {
        return at(node.offset_debug(), message);
    }
    double time(const pugi::xml_node& cue, const char* name) const {
        const pugi::xml_attribute a = cue.attribute(name);
        if (!a)
            throw at(cue, "<mouthCue> needs the attribute " + std::string(name) + "=\"SECONDS\"");
        const std::string_view s = a.value();
        double v = 0.0;
        const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v) ||
            v < 0)
            throw at(cue,
                     std::string(name) + " must be a number of seconds >= 0, got " + quotedText(s));
        return v;
    }

  private:
    LineIndex index_;
};

std::string trimmed(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return std::string(s);
}

CueTrack readXml(std::string_view bytes) {
    const XmlFile file(bytes);
    pugi::xml_document doc;
    const pugi::xml_parse_result parsed =
        doc.load_buffer(bytes.data(), bytes.size(), pugi::parse_default, pugi::encoding_utf8);
    if (!parsed) throw file.at(parsed.offset, std::string("XML: ") + parsed.description());
    const pugi::xml_node root = doc.document_element();
    if (std::string_view(root.name()) != "rhubarbResult")
        throw file.at(root, "the root element must be <rhubarbResult>, got <" +
                                std::string(root.name()) + ">");
    CueTrack track;
    if (const pugi::xml_node meta = root.child("metadata")) {
        track.soundFile = trimmed(meta.child_value("soundFile"));
        if (const pugi::xml_node d = meta.child("duration")) {
            const std::string s = trimmed(d.child_value());
            double v = 0.0;
            const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
            if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v) ||
                v < 0)
                throw file.at(d,
                              "<duration> must be a number of seconds >= 0, got " + quotedText(s));
            track.duration = v;
        }
    }
    const pugi::xml_node cues = root.child("mouthCues");
    if (!cues) throw file.at(root, "<rhubarbResult> has no <mouthCues>");
    for (const pugi::xml_node cue : cues.children()) {
        if (cue.type() != pugi::node_element) continue;
        if (std::string_view(cue.name()) != "mouthCue")
            throw file.at(cue, "expected <mouthCue>, got <" + std::string(cue.name()) + ">");
        const double start = file.time(cue, "start");
        const double end = file.time(cue, "end");
        const std::string value = trimmed(cue.child_value());
        if (value.empty()) throw file.at(cue, "the <mouthCue> has no shape");
        if (end < start)
            throw file.at(cue, "the cue ends (" + jsonNumberText(end) + ") before it starts (" +
                                   jsonNumberText(start) + ")");
        if (!track.cues.empty() && start < track.cues.back().end - kTimeSlack)
            throw file.at(cue, "the cue starts (" + jsonNumberText(start) +
                                   ") before the previous one ends (" +
                                   jsonNumberText(track.cues.back().end) + ")");
        const pugi::xml_node text = cue.first_child();
        const std::size_t offset =
            text ? static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, text.offset_debug()))
                 : static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, cue.offset_debug()));
        track.cues.push_back(MouthCue{start, end, value, offset, value.size(), {}});
    }
    for (const MouthCue& c : track.cues)  // the last cue that lasts (empty ones are dropped)
        if (c.end > c.start) track.duration = std::max(track.duration, c.end);
    return track;
}

// ---- Mouth sets --------------------------------------------------------------------------

const std::vector<std::string>& prestonBlairNames() {
    static const std::vector<std::string> names{"MBP", "etc", "E",  "AI", "O",
                                                "U",   "WQ",  "FV", "L",  "rest"};
    return names;
}

bool contains(const std::vector<std::string>& names, std::string_view s) {
    return std::find(names.begin(), names.end(), s) != names.end();
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : " ") + n;
    return s;
}

// Which set the file's names are in: the first of Rhubarb, Preston Blair, Oculus that has
// them all. Preston Blair names become Rhubarb letters.
void resolveSet(std::string_view bytes, CueTrack& track) {
    enum { kRhubarb = 1, kPreston = 2, kOculus = 4 };
    int candidates = kRhubarb | kPreston | kOculus;
    for (const MouthCue& cue : track.cues) {
        const int in = (isMouthShape(MouthSet::Rhubarb, cue.value) ? kRhubarb : 0) |
                       (contains(prestonBlairNames(), cue.value) ? kPreston : 0) |
                       (isMouthShape(MouthSet::Oculus, cue.value) ? kOculus : 0);
        if (in == 0)
            throw cueErrorAt(
                bytes, cue,
                "unknown mouth shape " + quotedText(cue.value) + ": not a Rhubarb shape (" +
                    joined(mouthShapes(MouthSet::Rhubarb)) + "), a Preston Blair name (" +
                    joined(prestonBlairNames()) + ") or an Oculus viseme (" +
                    joined(mouthShapes(MouthSet::Oculus)) + ")");
        if ((candidates & in) == 0)
            throw cueErrorAt(bytes, cue,
                             "mouth shape " + quotedText(cue.value) +
                                 " is from another set than the cues before it (Rhubarb letters, "
                                 "Preston Blair names and Oculus visemes do not mix)");
        candidates &= in;
    }
    if (candidates & kRhubarb) {
        track.set = MouthSet::Rhubarb;
    } else if (candidates & kPreston) {
        track.set = MouthSet::Rhubarb;
        for (MouthCue& cue : track.cues)
            cue.value = std::string(rhubarbShapeOfPrestonBlair(cue.value));
    } else {
        track.set = MouthSet::Oculus;
    }
}

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.substr(0, prefix.size()) == prefix;
}

}  // namespace

CueError::CueError(std::size_t line, std::size_t column, const std::string& message)
    : std::runtime_error(std::to_string(line) + ":" + std::to_string(column) + ": " + message),
      line_(line),
      message_(message),
      located_(what()) {}

CueError::CueError(std::string pointer, const std::string& message)
    : std::runtime_error(pointer.empty() ? message : pointer + ": " + message),
      message_(message),
      located_(what()) {}

std::string cueErrorMessage(const std::string& file, const CueError& e) {
    return file + (e.hasLine() ? ":" : ": ") + e.located();
}

CueError cueErrorAt(std::string_view bytes, const MouthCue& cue, const std::string& message) {
    if (!cue.pointer.empty()) return CueError(cue.pointer, message);
    const LineColumn at = LineIndex(bytes).at(std::min(cue.offset, bytes.size()));
    return CueError(at.line, at.column, message);
}

std::string_view rhubarbShapeOfPrestonBlair(std::string_view name) {
    static const std::pair<const char*, const char*> names[] = {
        {"MBP", "A"}, {"etc", "B"}, {"E", "C"},  {"AI", "D"}, {"O", "E"},
        {"U", "F"},   {"WQ", "F"},  {"FV", "G"}, {"L", "H"},  {"rest", "X"}};
    for (const auto& [pb, letter] : names)
        if (name == pb) return letter;
    return name;
}

namespace {

// No time past kMaxCueSeconds (a cue at 1e308 s made the timeline's ends infinite).
void checkTimes(std::string_view bytes, const CueTrack& track) {
    const std::string limit = std::to_string(static_cast<long>(kMaxCueSeconds)) + " s (48 hours)";
    for (const MouthCue& c : track.cues)
        if (!(c.end <= kMaxCueSeconds))
            throw cueErrorAt(bytes, c,
                             "the cue ends at " + jsonNumberText(c.end) + " s, past " + limit);
    if (!(track.duration <= kMaxCueSeconds))
        throw CueError(
            "", "the track lasts " + jsonNumberText(track.duration) + " s, longer than " + limit);
}

}  // namespace

CueTrack readCueFile(std::string_view bytes, double datFps) {
    if (bytes.size() > kMaxCueFileBytes)
        throw CueError("", "the file is larger than " + std::to_string(kMaxCueFileBytes >> 20) +
                               " MiB, more than a cue file may have");
    // Offsets and columns need well-formed text (a binary file fails here, located).
    for (std::size_t pos = 0; pos < bytes.size();) {
        CodePoint cp;
        std::string reason;
        if (static_cast<unsigned char>(bytes[pos]) < 0x80) {
            if (bytes[pos] == '\0') {
                const LineColumn lc = LineIndex(bytes).at(pos);
                throw CueError(lc.line, lc.column, "a NUL byte: not a text file");
            }
            ++pos;
            continue;
        }
        if (!decodeUtf8At(bytes, pos, cp, reason)) {
            const LineColumn lc = LineIndex(bytes).at(pos);
            throw CueError(lc.line, lc.column, "invalid UTF-8: " + reason);
        }
        pos += cp.length;
    }
    const std::size_t skipped = startsWith(bytes, "\xEF\xBB\xBF") ? 3 : 0;
    const std::size_t first = bytes.find_first_not_of(" \t\r\n", skipped);
    if (first == std::string_view::npos) throw CueError(1, 1, "no cues: the file is empty");
    CueTrack track;
    std::string_view rest = bytes.substr(first);
    if (rest[0] == '{' || rest[0] == '[') {
        track = readJson(bytes);
    } else if (rest[0] == '<') {
        track = readXml(bytes);
    } else if (startsWith(rest, "MohoSwitch1")) {
        if (!(datFps > 0) || !std::isfinite(datFps))
            throw CueError("", "the .dat frame rate must be > 0");
        track = readDat(LineFile(bytes), datFps);
    } else if (startsWith(rest, "lipsync version 1")) {
        track = PgoReader(LineFile(bytes)).read();
    } else {
        const LineFile file(bytes);
        std::size_t columns = 0;
        for (const Line& line : file.lines())
            if (!line.fields.empty() && !isComment(line)) {
                columns = line.fields.size();
                if (columns != 2 && columns != 3)
                    throw file.error(line.fields[0].offset,
                                     "not a cue file: expected START SHAPE (Rhubarb TSV), "
                                     "START END KEY (our pose keys), or a Moho, Papagayo, "
                                     "Rhubarb JSON or XML file; got " +
                                         std::to_string(columns) + " fields");
                break;
            }
        if (columns == 0) throw CueError(1, 1, "no cues: the file is empty");
        track = readTsv(file, columns);
        if (columns == 3) {  // pose keys, no mouth set
            checkTimes(bytes, track);
            return track;
        }
    }
    checkTimes(bytes, track);
    if (track.cues.empty()) throw CueError("", "no cues in the file");
    resolveSet(bytes, track);
    std::erase_if(track.cues, [](const MouthCue& c) { return !(c.end > c.start); });
    return track;
}

}  // namespace articula
