#include "articula/align/take.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "articula/io/atomic_file.hpp"
#include "articula/io/json_reader.hpp"
#include "articula/io/strict_json.hpp"
#include "articula/io/terminal_text.hpp"

namespace articula {
namespace {

constexpr std::uintmax_t kMaxTakeBytes = 64u << 20;
constexpr double kMaxTakeSeconds = 1e9;

double micro(double t) {
    return std::round(t * 1e6) / 1e6;
}

OrderedJson spanJson(const TimeSpan& s) {
    return OrderedJson::array({micro(s.start), micro(s.end)});
}

const char* edgeName(BoundaryCorrection::Edge e) {
    return e == BoundaryCorrection::Edge::Start ? "start" : "end";
}

// A time in seconds, kept to the microsecond as takeToJson writes it: what is checked is
// what a save writes, so a take that reads once reads again after a save.
// Times beyond kMaxTakeSeconds (far past any recording) are refused: they would not stay
// finite in microseconds.
bool readTime(JsonReader& r, const OrderedJson& v, const std::string& at, double& out) {
    double t = 0;
    if (!r.number(v, at, t)) return false;
    if (!(std::fabs(t) <= kMaxTakeSeconds)) {
        r.error(at, "must be a time of at most " + jsonNumberText(kMaxTakeSeconds) +
                        " seconds, got " + jsonNumberText(t));
        return false;
    }
    out = micro(t);
    return true;
}

// A word's or a phoneme's confidence, in 0..1.
void readConfidence(JsonReader& r, const OrderedJson& v, const std::string& at, double& out) {
    r.numberBy(
        v, at,
        [](double c) { return c >= 0 && c <= 1 ? std::string() : std::string("must be in 0..1"); },
        out);
}

bool readSpan(JsonReader& r, const OrderedJson& v, const std::string& at, TimeSpan& out) {
    if (!r.tuple(v, at, 2, "[start, end]")) return false;
    bool ok = readTime(r, v[0], pointerAt(at, std::size_t{0}), out.start) &&
              readTime(r, v[1], pointerAt(at, std::size_t{1}), out.end);
    if (ok && !(out.start >= 0 && out.end >= out.start)) {
        r.error(at, "must be [start, end] with 0 <= start <= end");
        return false;
    }
    return ok;
}

void readAlignment(JsonReader& r, const OrderedJson& v, const std::string& at, const Take& take,
                   Alignment& a) {
    JsonFields f;
    if (!r.object(v, at, {"duration", "phonemes", "words", "pauses", "low_confidence", "aligner"},
                  f))
        return;
    if (auto* x = f.get("aligner")) r.string(*x, at + "/aligner", a.aligner);
    if (auto* d = r.required(f, "duration", at);
        d && r.positive(*d, at + "/duration", a.duration) &&
        readTime(r, *d, at + "/duration", a.duration) && !(a.duration > 0))
        r.error(at + "/duration", "must be at least a microsecond (0.000001), got " +
                                      jsonNumberText(d->get<double>()));
    if (auto* words = r.required(f, "words", at)) {
        if (!words->is_array()) {
            r.error(at + "/words", "must be an array, got " + describeJson(*words));
        } else {
            for (std::size_t k = 0; k < words->size(); ++k) {
                const std::string wp = pointerAt(at + "/words", k);
                JsonFields wf;
                AlignedWord w;
                if (!r.object((*words)[k], wp,
                              {"text", "offset", "length", "start", "end", "confidence"}, wf))
                    continue;
                long long offset = 0, length = 0;
                if (auto* x = r.required(wf, "offset", wp)) r.integer(*x, wp + "/offset", offset);
                if (auto* x = r.required(wf, "length", wp)) r.integer(*x, wp + "/length", length);
                const auto size = static_cast<long long>(take.transcript.size());
                if (offset < 0 || length < 0 || offset > size || length > size - offset)
                    r.error(wp, "offset and length must lie inside the transcript (" +
                                    std::to_string(take.transcript.size()) + " bytes)");
                else {
                    w.textOffset = static_cast<std::size_t>(offset);
                    w.textLength = static_cast<std::size_t>(length);
                    w.text = take.transcript.substr(w.textOffset, w.textLength);
                }
                if (auto* x = wf.get("text");
                    x && x->is_string() && x->get<std::string>() != w.text)
                    r.error(wp + "/text", "is not the transcript's bytes at offset " +
                                              std::to_string(offset) + " (" +
                                              quoteForMessage(w.text) + ")");
                if (auto* x = r.required(wf, "start", wp)) readTime(r, *x, wp + "/start", w.start);
                if (auto* x = r.required(wf, "end", wp)) readTime(r, *x, wp + "/end", w.end);
                if (auto* x = wf.get("confidence"))
                    readConfidence(r, *x, wp + "/confidence", w.confidence);
                a.words.push_back(std::move(w));
            }
        }
    }
    if (auto* phonemes = r.required(f, "phonemes", at)) {
        if (!phonemes->is_array()) {
            r.error(at + "/phonemes", "must be an array, got " + describeJson(*phonemes));
        } else {
            double previousEnd = 0;
            for (std::size_t k = 0; k < phonemes->size(); ++k) {
                const std::string pp = pointerAt(at + "/phonemes", k);
                JsonFields pf;
                AlignedPhoneme p;
                if (!r.object((*phonemes)[k], pp,
                              {"phoneme", "start", "end", "word", "confidence", "low_confidence"},
                              pf))
                    continue;
                if (auto* x = r.required(pf, "phoneme", pp))
                    r.string(*x, pp + "/phoneme", p.mnemonic);
                bool times = true;
                if (auto* x = r.required(pf, "start", pp))
                    times &= readTime(r, *x, pp + "/start", p.start);
                if (auto* x = r.required(pf, "end", pp))
                    times &= readTime(r, *x, pp + "/end", p.end);
                if (times && !(p.start >= previousEnd - 1e-6 && p.end >= p.start &&
                               p.end <= a.duration + 1e-6))
                    r.error(pp, "must start at or after the previous phoneme's end (" +
                                    jsonNumberText(previousEnd) +
                                    ") and end after its start, "
                                    "inside the recording");
                previousEnd = p.end;
                if (auto* x = pf.get("word")) {
                    long long word = -1;
                    if (r.integer(*x, pp + "/word", word)) {
                        if (word < -1 || word >= static_cast<long long>(a.words.size()))
                            r.error(pp + "/word", "must be -1 or a word index below " +
                                                      std::to_string(a.words.size()));
                        else
                            p.word = static_cast<int>(word);
                    }
                }
                if (auto* x = pf.get("confidence"))
                    readConfidence(r, *x, pp + "/confidence", p.confidence);
                if (auto* x = pf.get("low_confidence"))
                    r.boolean(*x, pp + "/low_confidence", p.lowConfidence);
                a.phonemes.push_back(std::move(p));
            }
        }
    }
    for (const char* name : {"pauses", "low_confidence"}) {
        const OrderedJson* spans = f.get(name);
        if (!spans) continue;
        const std::string sp = at + "/" + name;
        if (!spans->is_array()) {
            r.error(sp, "must be an array, got " + describeJson(*spans));
            continue;
        }
        for (std::size_t k = 0; k < spans->size(); ++k) {
            TimeSpan s;
            if (readSpan(r, (*spans)[k], pointerAt(sp, k), s))
                (std::string(name) == "pauses" ? a.pauses : a.lowConfidenceSpans).push_back(s);
        }
    }
}

}  // namespace

Take parseTake(std::string_view json, const std::string& name) {
    StrictJson doc = parseStrictJson(json);
    JsonReader r;
    r.addParseProblems(doc.problems);
    Take take;
    JsonFields f;
    if (doc.ok() &&
        r.object(doc.value, "",
                 {"format_version", "recording", "transcript", "voice", "alignment", "corrections"},
                 f)) {
        if (auto* v = r.required(f, "format_version", ""))
            r.integerIn(*v, "/format_version", 1, kTakeFormatVersion, take.formatVersion);
        if (auto* v = r.required(f, "recording", "")) {
            if (r.string(*v, "/recording", take.recording) && take.recording.empty())
                r.error("/recording", "must name the recording's file");
        }
        if (auto* v = r.required(f, "transcript", "")) r.string(*v, "/transcript", take.transcript);
        if (auto* v = r.required(f, "voice", "")) {
            if (r.string(*v, "/voice", take.voice) && take.voice.empty())
                r.error("/voice", "must name an eSpeak NG voice, e.g. \"en\"");
        }
        if (auto* v = f.get("alignment"); v && !v->is_null()) {
            Alignment a;
            readAlignment(r, *v, "/alignment", take, a);
            take.alignment = std::move(a);
        }
        if (auto* v = f.get("corrections")) {
            if (!v->is_array()) {
                r.error("/corrections", "must be an array, got " + describeJson(*v));
            } else {
                const std::size_t phonemes = take.alignment ? take.alignment->phonemes.size() : 0;
                for (std::size_t k = 0; k < v->size(); ++k) {
                    const std::string cp = pointerAt("/corrections", k);
                    JsonFields cf;
                    if (!r.object((*v)[k], cp, {"phoneme", "edge", "time"}, cf)) continue;
                    BoundaryCorrection c;
                    long long index = 0;
                    if (auto* x = r.required(cf, "phoneme", cp);
                        x && r.integer(*x, cp + "/phoneme", index)) {
                        if (index < 0 || static_cast<std::size_t>(index) >= phonemes)
                            r.error(cp + "/phoneme", "names no phoneme of the alignment (it has " +
                                                         std::to_string(phonemes) + ")");
                        c.phoneme = static_cast<std::size_t>(std::max(0LL, index));
                    }
                    std::string edge;
                    if (auto* x = r.required(cf, "edge", cp);
                        x && r.string(*x, cp + "/edge", edge)) {
                        if (edge == "start")
                            c.edge = BoundaryCorrection::Edge::Start;
                        else if (edge == "end")
                            c.edge = BoundaryCorrection::Edge::End;
                        else
                            r.error(cp + "/edge",
                                    "must be \"start\" or \"end\", got " + quoteForMessage(edge));
                    }
                    if (auto* x = r.required(cf, "time", cp)) {
                        if (readTime(r, *x, cp + "/time", c.time) &&
                            (c.time < 0 ||
                             (take.alignment && c.time > take.alignment->duration + 1e-6)))
                            r.error(cp + "/time", "must lie inside the recording");
                    }
                    take.corrections.push_back(c);
                }
            }
        }
    }
    bool fatal = false;
    std::string message;
    for (const JsonProblem& p : r.problems()) {
        if (!p.fatal) continue;
        fatal = true;
        if (!message.empty()) message += '\n';
        // The pointer and the message quote the file's keys and values: one problem a line,
        // shown, never obeyed (a key may hold a newline or a terminal escape).
        message += printable(name) + ":";
        if (p.line > 0) message += std::to_string(p.line) + ":" + std::to_string(p.column) + ":";
        if (!p.pointer.empty()) message += " " + printable(p.pointer) + ":";
        message += " " + printable(p.message);
    }
    if (fatal) throw TakeError(message);
    return take;
}

Take readTake(const std::string& path) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxTakeBytes)
        throw TakeError(path + ": larger than 64 MiB; not a take file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw TakeError(path + ": cannot be read");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return parseTake(bytes.str(), path);
}

std::string takeToJson(const Take& take) {
    OrderedJson j = OrderedJson::object();
    j["format_version"] = take.formatVersion;
    j["recording"] = take.recording;
    j["transcript"] = take.transcript;
    j["voice"] = take.voice;
    if (take.alignment) {
        const Alignment& a = *take.alignment;
        OrderedJson aj = OrderedJson::object();
        aj["duration"] = micro(a.duration);
        OrderedJson words = OrderedJson::array();
        for (const AlignedWord& w : a.words)
            words.push_back({{"text", w.text},
                             {"offset", w.textOffset},
                             {"length", w.textLength},
                             {"start", micro(w.start)},
                             {"end", micro(w.end)},
                             {"confidence", std::round(w.confidence * 1000) / 1000}});
        OrderedJson phonemes = OrderedJson::array();
        for (const AlignedPhoneme& p : a.phonemes)
            phonemes.push_back({{"phoneme", p.mnemonic},
                                {"start", micro(p.start)},
                                {"end", micro(p.end)},
                                {"word", p.word},
                                {"confidence", std::round(p.confidence * 1000) / 1000},
                                {"low_confidence", p.lowConfidence}});
        aj["words"] = std::move(words);
        aj["phonemes"] = std::move(phonemes);
        OrderedJson pauses = OrderedJson::array(), low = OrderedJson::array();
        for (const TimeSpan& s : a.pauses) pauses.push_back(spanJson(s));
        for (const TimeSpan& s : a.lowConfidenceSpans) low.push_back(spanJson(s));
        aj["pauses"] = std::move(pauses);
        aj["low_confidence"] = std::move(low);
        if (!a.aligner.empty()) aj["aligner"] = a.aligner;
        j["alignment"] = std::move(aj);
    }
    OrderedJson corrections = OrderedJson::array();
    for (const BoundaryCorrection& c : take.corrections)
        corrections.push_back(
            {{"phoneme", c.phoneme}, {"edge", edgeName(c.edge)}, {"time", micro(c.time)}});
    j["corrections"] = std::move(corrections);
    return j.dump(2) + "\n";
}

void writeTake(const std::string& path, const Take& take) {
    writeFileAtomically(path, takeToJson(take));
}

std::string recordingPath(const std::string& takePath, const Take& take) {
    const std::filesystem::path recording(take.recording);
    if (recording.is_absolute()) return take.recording;
    return (std::filesystem::path(takePath).parent_path() / recording).string();
}

std::vector<AlignmentAnchor> anchorsOf(const std::vector<BoundaryCorrection>& corrections) {
    std::vector<AlignmentAnchor> anchors;
    for (const BoundaryCorrection& c : corrections)
        if (c.edge == BoundaryCorrection::Edge::Start) anchors.push_back({c.phoneme, c.time});
    std::sort(
        anchors.begin(), anchors.end(),
        [](const AlignmentAnchor& a, const AlignmentAnchor& b) { return a.phoneme < b.phoneme; });
    std::vector<AlignmentAnchor> increasing;
    for (const AlignmentAnchor& a : anchors)
        if (increasing.empty() ||
            (a.phoneme > increasing.back().phoneme && a.time > increasing.back().time))
            increasing.push_back(a);
    return increasing;
}

double moveBoundary(Alignment& a, std::size_t k, BoundaryCorrection::Edge edge, double time) {
    if (k >= a.phonemes.size()) return time;
    AlignedPhoneme& p = a.phonemes[k];
    if (edge == BoundaryCorrection::Edge::Start) {
        const double lo = k > 0 ? a.phonemes[k - 1].start : 0.0;
        time = std::clamp(time, lo, p.end);
        if (k > 0 && std::abs(a.phonemes[k - 1].end - p.start) < 1e-9)
            a.phonemes[k - 1].end = time;
        else if (k > 0)
            a.phonemes[k - 1].end = std::min(a.phonemes[k - 1].end, time);
        p.start = time;
    } else {
        const double hi = k + 1 < a.phonemes.size() ? a.phonemes[k + 1].end : a.duration;
        time = std::clamp(time, p.start, hi);
        if (k + 1 < a.phonemes.size()) {
            AlignedPhoneme& next = a.phonemes[k + 1];
            if (std::abs(next.start - p.end) < 1e-9)
                next.start = time;
            else
                next.start = std::max(next.start, time);
        }
        p.end = time;
    }
    updateWordSpans(a);
    return time;
}

std::optional<std::pair<std::size_t, std::size_t>> wordPhonemes(const Alignment& a,
                                                                std::size_t word) {
    std::optional<std::pair<std::size_t, std::size_t>> range;
    for (std::size_t k = 0; k < a.phonemes.size(); ++k)
        if (a.phonemes[k].word == static_cast<int>(word)) {
            if (!range) range = std::pair{k, k};
            range->second = k;
        }
    return range;
}

namespace {

// Maps phonemes [first, last] from the span [a0, a1] onto [b0, b1], each edge at the same
// fraction of it (a span of no length: the phonemes share the new one evenly).
void rescale(Alignment& al, std::size_t first, std::size_t last, double a0, double a1, double b0,
             double b1) {
    const double n = static_cast<double>(last - first + 1);
    auto map = [&](double t, double even) {
        const double f = a1 - a0 > 1e-12 ? (t - a0) / (a1 - a0) : even;
        return b0 + std::clamp(f, 0.0, 1.0) * (b1 - b0);
    };
    for (std::size_t k = first; k <= last; ++k) {
        AlignedPhoneme& p = al.phonemes[k];
        p.start = map(p.start, static_cast<double>(k - first) / n);
        p.end = map(p.end, static_cast<double>(k - first + 1) / n);
    }
}

}  // namespace

double moveWordBoundary(Alignment& a, std::size_t word, BoundaryCorrection::Edge edge,
                        double time) {
    const auto range = wordPhonemes(a, word);
    if (!range) return time;
    const auto [first, last] = *range;
    auto& ps = a.phonemes;
    const double start = ps[first].start, end = ps[last].end;
    // The neighbour across the moved edge, when it touches it: the phonemes of its word (or
    // the one phoneme of no word) scale too; across a pause only the pause changes.
    auto sameWord = [&](std::size_t k, std::size_t j) {
        return ps[k].word >= 0 && ps[k].word == ps[j].word;
    };
    if (edge == BoundaryCorrection::Edge::Start) {
        std::optional<std::size_t> from;
        if (first > 0 && std::abs(ps[first - 1].end - start) < 1e-9) {
            from = first - 1;
            while (*from > 0 && sameWord(*from - 1, first - 1)) --*from;
        }
        const double lo = from ? ps[*from].start : first > 0 ? ps[first - 1].end : 0.0;
        time = std::clamp(time, lo, end);
        if (from) rescale(a, *from, first - 1, lo, start, lo, time);
        rescale(a, first, last, start, end, time, end);
    } else {
        std::optional<std::size_t> to;
        if (last + 1 < ps.size() && std::abs(ps[last + 1].start - end) < 1e-9) {
            to = last + 1;
            while (*to + 1 < ps.size() && sameWord(*to + 1, last + 1)) ++*to;
        }
        const double hi = to ? ps[*to].end : last + 1 < ps.size() ? ps[last + 1].start : a.duration;
        time = std::clamp(time, start, hi);
        rescale(a, first, last, start, end, start, time);
        if (to) rescale(a, last + 1, *to, end, hi, time, hi);
    }
    updateWordSpans(a);
    return time;
}

void updateWordSpans(Alignment& a) {
    for (AlignedWord& w : a.words) w.start = w.end = -1;
    for (const AlignedPhoneme& q : a.phonemes) {
        if (q.word < 0 || static_cast<std::size_t>(q.word) >= a.words.size()) continue;
        AlignedWord& w = a.words[static_cast<std::size_t>(q.word)];
        w.start = w.start < 0 ? q.start : std::min(w.start, q.start);
        w.end = std::max(w.end, q.end);
    }
    for (AlignedWord& w : a.words)
        if (w.start < 0) w.start = w.end = 0;
}

void applyCorrections(Alignment& a, const std::vector<BoundaryCorrection>& corrections) {
    for (const BoundaryCorrection& c : corrections) moveBoundary(a, c.phoneme, c.edge, c.time);
}

}  // namespace articula
