#include "articula/align/forced_alignment.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "articula/align/bilabial_closures.hpp"
#include "articula/align/minimum_durations.hpp"
#include "articula/align/pocketsphinx_alignment.hpp"
#include "articula/audio/audio_file.hpp"
#include "articula/audio/spectral_features.hpp"

namespace articula {
namespace {

constexpr int kAlignRate = 16000;
constexpr double kPad = 0.3;  // seconds of silence around both signals' features

struct Prepared {
    SpectralFeatures features;
    VoiceActivity activity;
    FeatureMatrix matrix;
    std::vector<bool> quiet;  // per matrix frame: under the speech threshold (a free warp run)
};

Prepared prepare(const AudioClip& clip, const AlignOptions& o) {
    Prepared p;
    FeatureOptions features;
    features.floorQuantile = o.floorQuantile;
    // Voice activity on the clip itself; the warp's features on the clip with kPad seconds of
    // silence on both sides, so each signal's edges have silence to pair with (eSpeak starts
    // speaking at once, a recording may too).
    AudioClip at16k = resampled(clip, kAlignRate);
    p.activity = detectVoiceActivity(spectralFeatures(at16k, features), o.activity);
    const auto padSamples = static_cast<std::size_t>(std::lround(kPad * kAlignRate));
    at16k.samples.insert(at16k.samples.begin(), padSamples, 0.0f);
    at16k.samples.insert(at16k.samples.end(), padSamples, 0.0f);
    p.features = spectralFeatures(at16k, features);
    const std::size_t n = p.features.frames(), d = p.features.dimension;
    const std::size_t width = 2 * d + 1;  // cepstra, their deltas, loudness
    p.matrix.frames = n;
    p.matrix.dimension = width;
    p.matrix.values.resize(n * width);
    for (std::size_t k = 0; k < n; ++k) {
        float* row = p.matrix.values.data() + k * width;
        std::copy_n(p.features.frame(k), d, row);
        // Deltas: the regression slope over +-2 frames (edges clamped).
        const std::size_t prev1 = k > 0 ? k - 1 : 0, prev2 = k > 1 ? k - 2 : 0;
        const std::size_t next1 = std::min(n - 1, k + 1), next2 = std::min(n - 1, k + 2);
        for (std::size_t c = 0; c < d; ++c)
            row[d + c] = static_cast<float>(o.deltaWeight) *
                         (p.features.frame(next1)[c] - p.features.frame(prev1)[c] +
                          2.0f * (p.features.frame(next2)[c] - p.features.frame(prev2)[c])) /
                         10.0f;
        const float loud = std::clamp(
            (p.features.energyDb[k] - static_cast<float>(p.activity.thresholdDb)) / 10.0f, -1.0f,
            1.0f);
        row[2 * d] = loud * static_cast<float>(o.loudnessWeight);
    }
    p.quiet.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        p.quiet[k] = p.features.energyDb[k] < static_cast<float>(p.activity.thresholdDb);
    return p;
}

FeatureMatrix slice(const FeatureMatrix& m, std::size_t from, std::size_t to) {
    FeatureMatrix s;
    s.frames = to - from;
    s.dimension = m.dimension;
    s.values.assign(m.values.begin() + static_cast<long>(from * m.dimension),
                    m.values.begin() + static_cast<long>(to * m.dimension));
    return s;
}

// Phonemes under `threshold` flagged low, each word as confident as its least confident
// phoneme, runs of flagged phonemes the take's low-confidence spans (both aligners).
void flagLowConfidence(Alignment& a, double threshold) {
    for (AlignedWord& w : a.words) w.confidence = 1.0;
    a.lowConfidenceSpans.clear();
    for (std::size_t k = 0; k < a.phonemes.size(); ++k) {
        AlignedPhoneme& p = a.phonemes[k];
        p.lowConfidence = p.confidence < threshold;
        if (p.word >= 0 && static_cast<std::size_t>(p.word) < a.words.size()) {
            AlignedWord& w = a.words[static_cast<std::size_t>(p.word)];
            w.confidence = std::min(w.confidence, p.confidence);
        }
        if (!p.lowConfidence) continue;
        if (k > 0 && a.phonemes[k - 1].lowConfidence && !a.lowConfidenceSpans.empty())
            a.lowConfidenceSpans.back().end = p.end;
        else
            a.lowConfidenceSpans.push_back({p.start, p.end});
    }
}

struct SegmentPoint {
    std::size_t rec = 0, ref = 0;  // frames
};

// The transcript's words in bytes [from, to): runs between ASCII spaces with a letter or a
// digit (any non-ASCII byte counts: UTF-8 letters), ASCII punctuation trimmed off.
std::vector<std::pair<std::size_t, std::size_t>> wordsIn(std::string_view text, std::size_t from,
                                                         std::size_t to) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    auto isSpace = [](unsigned char c) { return std::isspace(c) != 0; };
    auto isPunct = [](unsigned char c) { return c < 0x80 && std::ispunct(c) != 0; };
    std::size_t k = from;
    while (k < to) {
        while (k < to && isSpace(static_cast<unsigned char>(text[k]))) ++k;
        std::size_t a = k;
        while (k < to && !isSpace(static_cast<unsigned char>(text[k]))) ++k;
        std::size_t b = k;
        while (a < b && isPunct(static_cast<unsigned char>(text[a]))) ++a;
        while (b > a && isPunct(static_cast<unsigned char>(text[b - 1]))) --b;
        if (b > a) out.push_back({a, b - a});
    }
    return out;
}

std::size_t characters(std::string_view utf8) {
    std::size_t n = 0;
    for (unsigned char c : utf8) n += (c & 0xC0) != 0x80;
    return n;
}

// eSpeak reads some unstressed words together ("to be": one word event for "to" whose
// phonemes are "t@bi"), so the words after it until the next event have no event of their own.
// Each such run of transcript words shares its event's phonemes, in order, in proportion to
// the words' letters (at least one each while there are phonemes), so every word gets a span.
void splitMergedWords(Alignment& a, std::string_view transcript) {
    std::vector<std::vector<std::size_t>> byWord(a.words.size());  // phonemes in time order
    for (std::size_t k = 0; k < a.phonemes.size(); ++k)
        if (a.phonemes[k].word >= 0 && static_cast<std::size_t>(a.phonemes[k].word) < byWord.size())
            byWord[static_cast<std::size_t>(a.phonemes[k].word)].push_back(k);
    std::vector<int> newWord(a.phonemes.size(), -1);
    std::vector<AlignedWord> words;
    for (std::size_t w = 0; w < a.words.size(); ++w) {
        const AlignedWord& word = a.words[w];
        const std::size_t next =
            w + 1 < a.words.size() ? a.words[w + 1].textOffset : transcript.size();
        const std::size_t after = word.textOffset + word.textLength;
        const auto extra = after < next ? wordsIn(transcript, after, next)
                                        : std::vector<std::pair<std::size_t, std::size_t>>{};
        const std::size_t base = words.size();
        const std::vector<std::size_t>& own = byWord[w];
        for (std::size_t k : own) newWord[k] = static_cast<int>(base);
        words.push_back(word);
        if (extra.empty()) continue;
        std::vector<std::size_t> letters{std::max<std::size_t>(1, characters(word.text))};
        for (const auto& [offset, length] : extra) {
            AlignedWord added;
            added.textOffset = offset;
            added.textLength = length;
            added.text = std::string(transcript.substr(offset, length));
            letters.push_back(std::max<std::size_t>(1, characters(added.text)));
            words.push_back(std::move(added));
        }
        // Phonemes own[cut[j]] .. own[cut[j + 1] - 1] go to the j-th word of the run.
        double total = 0;
        for (std::size_t l : letters) total += static_cast<double>(l);
        const std::size_t n = letters.size(), m = own.size();
        std::vector<std::size_t> cut(n + 1, m);
        cut[0] = 0;
        double sum = 0;
        for (std::size_t j = 1; j < n; ++j) {
            sum += static_cast<double>(letters[j - 1]);
            const auto wanted =
                static_cast<std::size_t>(std::lround(sum / total * static_cast<double>(m)));
            // At least one phoneme a word while there are enough.
            const std::size_t lo = std::min(cut[j - 1] + 1, m);
            const std::size_t hi = m > n - j ? m - (n - j) : lo;
            cut[j] = std::clamp(wanted, lo, std::max(lo, hi));
        }
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t i = cut[j]; i < cut[j + 1]; ++i)
                newWord[own[i]] = static_cast<int>(base + j);
    }
    for (std::size_t k = 0; k < a.phonemes.size(); ++k) a.phonemes[k].word = newWord[k];
    a.words = std::move(words);
}

// Whether the aligned phoneme sounding at `t` (or starting within 40 ms after it) is a stop
// or an affricate (p b t d k g, t# d#, t; p; ..., tS dZ): a silence ending there is its
// closure.
bool stopBurstAt(const std::vector<AlignedPhoneme>& phonemes, double t) {
    for (const AlignedPhoneme& p : phonemes) {
        if (p.end <= t) continue;
        if (p.start > t + 0.04) return false;
        const std::string& m = p.mnemonic;
        if (m.empty() || std::string_view("pbtdkg").find(m[0]) == std::string_view::npos)
            return false;
        return m.size() == 1 || !std::isalpha(static_cast<unsigned char>(m[1])) || m[1] == 'S' ||
               m[1] == 'Z';
    }
    return false;
}

// The silence `s` becomes a pause: the phonemes are clipped out of it (one wholly inside it
// collapses to its nearer edge, its confidence halved).
void clipOutOfSilence(Alignment& out, const TimeSpan& s) {
    out.pauses.push_back(s);
    for (AlignedPhoneme& p : out.phonemes) {
        if (s.end <= p.start || s.start >= p.end) continue;
        if (s.start <= p.start && p.end <= s.end) {
            p.end = p.start = (p.start - s.start < s.end - p.end) ? s.start : s.end;
            p.confidence *= 0.5;
        } else if (s.start <= p.start) {
            p.start = s.end;
        } else if (p.end <= s.end) {
            p.end = s.start;
        } else if (s.start - p.start >= p.end - s.end) {
            p.end = s.start;
        } else {
            p.start = s.end;
        }
    }
}

}  // namespace

bool isPausePhoneme(std::string_view mnemonic) {
    // "_", "_:", "_!": pauses; "(en)", "(ru)": eSpeak's language switches, no sound of their own.
    return mnemonic.empty() || mnemonic.front() == '_' || mnemonic.front() == '(';
}

Alignment alignRecording(const AudioClip& recording, std::string_view transcript,
                         const AlignOptions& options, const std::vector<AlignmentAnchor>& anchors,
                         AlignmentStats* stats) {
    if (recording.samples.empty() || recording.sampleRate <= 0)
        throw std::invalid_argument("align: the recording is empty");
    std::string fallback;
    bool usePocketSphinx = options.aligner == AlignerKind::PocketSphinx;
    if (options.aligner == AlignerKind::Auto && options.voice.rfind("en", 0) == 0 &&
        (options.voice.size() == 2 ||
         !std::isalpha(static_cast<unsigned char>(options.voice[2])))) {
        if (!pocketsphinxAvailable())
            fallback = "this build has no PocketSphinx";
        else if (!anchors.empty())
            fallback = "anchors (corrected boundaries) are aligned with DTW";
        else if (const auto unknown = pocketsphinxUnknownWords(transcript); !unknown.empty())
            fallback = "\"" + unknown.front() +
                       "\" is neither in PocketSphinx's dictionary nor spoken by eSpeak NG";
        else
            usePocketSphinx = true;
    }
    std::optional<Alignment> decoded;
    if (usePocketSphinx) {
        try {
            decoded = alignWithPocketSphinx(recording, transcript);
        } catch (const std::exception& e) {
            // Auto: a recording the decoder finds no path through goes to DTW, saying why.
            if (options.aligner == AlignerKind::PocketSphinx) throw;
            fallback = std::string("PocketSphinx: ") + e.what();
        }
    }
    if (decoded) {
        Alignment a = std::move(*decoded);
        // The recording's silences of minPauseSeconds rest, as with DTW, unless a stop's burst
        // ends them (its closure); a phoneme wholly inside one keeps its place (the model
        // heard it: a quiet m, a final fricative).
        FeatureOptions features;
        features.floorQuantile = options.floorQuantile;
        const VoiceActivity activity = detectVoiceActivity(
            spectralFeatures(resampled(recording, kAlignRate), features), options.activity);
        for (const TimeSpan& s : activity.silences) {
            if (s.end - s.start < options.minPauseSeconds || stopBurstAt(a.phonemes, s.end))
                continue;
            bool inside = false;
            for (const AlignedPhoneme& p : a.phonemes)
                inside = inside || (s.start <= p.start && p.end <= s.end);
            if (!inside) clipOutOfSilence(a, s);
        }
        std::sort(a.pauses.begin(), a.pauses.end(),
                  [](const TimeSpan& x, const TimeSpan& y) { return x.start < y.start; });
        if (options.closuresFromSignal) {
            // A trained model's phone edges are within a frame or two: the signal only
            // corrects them by that much (a reach of 120 ms let an n before an m join its
            // closure, 60-90 ms early).
            ClosureOptions closures = options.closures;
            closures.searchSeconds = std::min(closures.searchSeconds, 0.02);
            closures.reachSeconds = std::min(closures.reachSeconds, 0.03);
            placeBilabialClosures(a, recording, closures);
        }
        enforceMinimumDurations(a, options.minPhonemeSeconds, options.minWordSeconds);
        flagLowConfidence(a, options.lowConfidence);
        a.aligner = "pocketsphinx";
        if (stats) {
            *stats = {};
            stats->aligner = "pocketsphinx";
        }
        return a;
    }
    std::vector<std::string> voices = {options.voice};
    // A voice without a variant: also try eSpeak's female variant f4 and keep the closer
    // match (a high voice against a low reference warps worst; bench/RESULTS.md).
    if (options.tryFemaleVariant && options.voice.find('+') == std::string::npos)
        voices.push_back(options.voice + "+f4");
    std::optional<Alignment> best;
    AlignmentStats bestStats;
    for (const std::string& voice : voices) {
        SynthesisOptions synthesis;
        synthesis.voice = voice;
        const Synthesis reference = synthesize(transcript, synthesis);
        AlignmentStats s;
        Alignment a = alignToReference(recording, reference, transcript, options, anchors, &s);
        if (!best || s.meanPathCost < bestStats.meanPathCost) {
            best = std::move(a);
            bestStats = s;
            bestStats.voice = voice;
        }
    }
    bestStats.aligner = "dtw";
    best->aligner = "dtw";
    bestStats.fallback = fallback;
    if (stats) *stats = bestStats;
    return std::move(*best);
}

Alignment alignToReference(const AudioClip& recording, const Synthesis& reference,
                           std::string_view transcript, const AlignOptions& o,
                           const std::vector<AlignmentAnchor>& anchors, AlignmentStats* stats) {
    if (recording.samples.empty() || recording.sampleRate <= 0)
        throw std::invalid_argument("align: the recording is empty");
    std::vector<const PhonemeEvent*> spoken;
    for (const PhonemeEvent& e : reference.phonemes)
        if (!isPausePhoneme(e.mnemonic) && e.end > e.start) spoken.push_back(&e);
    if (spoken.empty() || reference.audio.samples.empty())
        throw std::invalid_argument("align: the transcript has nothing to say");
    const double duration = recording.duration();
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        const AlignmentAnchor& a = anchors[k];
        if (a.phoneme >= spoken.size())
            throw std::invalid_argument("align: anchor " + std::to_string(k) + " names phoneme " +
                                        std::to_string(a.phoneme) + " of " +
                                        std::to_string(spoken.size()));
        if (!(a.time >= 0 && a.time <= duration))
            throw std::invalid_argument("align: anchor " + std::to_string(k) +
                                        " is outside the recording");
        if (k > 0 && !(a.phoneme > anchors[k - 1].phoneme && a.time > anchors[k - 1].time))
            throw std::invalid_argument("align: anchors must increase in phoneme and time");
    }

    const Prepared rec = prepare(recording, o);
    const Prepared ref = prepare(reference.audio, o);
    const double pad = kPad;  // both feature sequences start kPad before their clip
    const double hop = rec.features.hopSeconds;
    const std::size_t n = rec.matrix.frames, m = ref.matrix.frames;
    if (n < 2 || m < 2) throw std::invalid_argument("align: the recording is too short");
    auto refFrame = [&](double t) {
        return std::min(m - 1, static_cast<std::size_t>(std::max(0.0, std::round(t / hop))));
    };
    auto recFrame = [&](double t) {
        return std::min(n - 1,
                        static_cast<std::size_t>(std::max(0.0, std::round((t + pad) / hop))));
    };

    // The whole of both padded signals, cut at the anchors: the segments' corners.
    std::vector<SegmentPoint> corners;
    corners.push_back({0, 0});
    for (const AlignmentAnchor& a : anchors) {
        const SegmentPoint p{recFrame(a.time), refFrame(spoken[a.phoneme]->start + pad)};
        if (p.rec > corners.back().rec && p.ref > corners.back().ref) corners.push_back(p);
    }
    corners.push_back({n, m});

    // Per reference column, the recording rows the path pairs with it, and the path's cost.
    std::vector<double> rowLo(m), rowHi(m), cost(m, 0.0);
    std::vector<std::size_t> costCount(m, 0);
    for (std::size_t j = 0; j < m; ++j) rowLo[j] = rowHi[j] = -1;
    // Per recording row, the reference columns the path pairs with it.
    std::vector<std::size_t> colLo(n, m), colHi(n, 0);
    std::vector<float> pathCosts;
    std::size_t visited = 0;
    for (std::size_t s = 0; s + 1 < corners.size(); ++s) {
        const SegmentPoint a = corners[s], b = corners[s + 1];
        if (b.rec <= a.rec || b.ref <= a.ref) {  // degenerate: one side has no frames
            for (std::size_t j = a.ref; j < b.ref && j < m; ++j) rowLo[j] = rowHi[j] = a.rec;
            continue;
        }
        std::size_t cells = 0;
        const WarpQuiet quiet{{rec.quiet.begin() + static_cast<long>(a.rec),
                               rec.quiet.begin() + static_cast<long>(b.rec)},
                              {ref.quiet.begin() + static_cast<long>(a.ref),
                               ref.quiet.begin() + static_cast<long>(b.ref)}};
        const auto path = warpPath(slice(rec.matrix, a.rec, b.rec), slice(ref.matrix, a.ref, b.ref),
                                   o.warp, &cells, &quiet);
        visited += cells;
        for (const WarpCell& c : path) {
            const std::size_t j = a.ref + c.b;
            const double row = static_cast<double>(a.rec + c.a);
            if (rowLo[j] < 0) rowLo[j] = rowHi[j] = row;
            rowLo[j] = std::min(rowLo[j], row);
            rowHi[j] = std::max(rowHi[j], row);
            const std::size_t i = a.rec + c.a;
            colLo[i] = std::min(colLo[i], j);
            colHi[i] = std::max(colHi[i], j);
            cost[j] += c.cost;
            ++costCount[j];
            pathCosts.push_back(c.cost);
        }
    }
    // Columns no segment covers (before the first, after the last) hold to their neighbour.
    for (std::size_t j = 1; j < m; ++j)
        if (rowLo[j] < 0) rowLo[j] = rowHi[j] = rowHi[j - 1] < 0 ? 0 : rowHi[j - 1];
    for (std::size_t j = m; j-- > 1;)
        if (rowLo[j - 1] < 0) rowLo[j - 1] = rowHi[j - 1] = rowLo[j];
    if (rowLo[0] < 0) rowLo[0] = rowHi[0] = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (colLo[i] > colHi[i]) colLo[i] = colHi[i] = colHi[i - 1];

    auto mapTime = [&](double t) {
        const double x = t / hop + 0.5;
        const std::size_t j =
            std::min(m - 1, static_cast<std::size_t>(std::max(0.0, std::floor(x))));
        const double frac = std::clamp(x - static_cast<double>(j), 0.0, 1.0);
        const double row = rowLo[j] - 0.5 + frac * (rowHi[j] - rowLo[j] + 1.0);
        return std::clamp(row * hop - pad, 0.0, duration);
    };

    // The reference is silent where eSpeak says a pause (or nothing) — not where it is quiet.
    std::vector<bool> refSpoken(m, false);
    for (const PhonemeEvent* e : spoken)
        for (std::size_t j = refFrame(e->start + pad); j < refFrame(e->end + pad) && j < m; ++j)
            refSpoken[j] = true;
    std::vector<float> sortedCosts = pathCosts;
    std::nth_element(sortedCosts.begin(), sortedCosts.begin() + sortedCosts.size() / 2,
                     sortedCosts.end());
    const double median = std::max(1e-6, static_cast<double>(sortedCosts[sortedCosts.size() / 2]));

    Alignment out;
    out.duration = duration;
    for (const WordEvent& w : reference.words) {
        AlignedWord word;
        word.textOffset = std::min(w.textOffset, transcript.size());
        word.textLength = std::min(w.textLength, transcript.size() - word.textOffset);
        word.text = std::string(transcript.substr(word.textOffset, word.textLength));
        out.words.push_back(std::move(word));
    }
    for (const PhonemeEvent* e : spoken) {
        AlignedPhoneme p;
        p.mnemonic = e->mnemonic;
        p.word =
            (e->word >= 0 && static_cast<std::size_t>(e->word) < out.words.size()) ? e->word : -1;
        p.start = mapTime(e->start + pad);
        p.end = std::max(p.start, mapTime(e->end + pad));
        double sum = 0;
        std::size_t count = 0;
        for (std::size_t j = refFrame(e->start + pad); j <= refFrame(e->end + pad) && j < m; ++j) {
            sum += cost[j];
            count += costCount[j];
        }
        const double ratio = count ? sum / count / median : 1.0;
        p.confidence = std::clamp((2.5 - ratio) / 1.5, 0.0, 1.0);
        const double stretch = (p.end - p.start) / std::max(1e-6, e->end - e->start);
        if (stretch < 0.25 || stretch > 4.0) p.confidence *= 0.5;
        out.phonemes.push_back(std::move(p));
    }
    // Anchored starts are exact, not rounded to frames.
    for (const AlignmentAnchor& a : anchors) {
        out.phonemes[a.phoneme].start = a.time;
        if (a.phoneme > 0)
            out.phonemes[a.phoneme - 1].end = std::min(out.phonemes[a.phoneme - 1].end, a.time);
        out.phonemes[a.phoneme].end = std::max(out.phonemes[a.phoneme].end, a.time);
    }
    for (std::size_t k = 1; k < out.phonemes.size(); ++k) {  // anchors may have pushed past
        out.phonemes[k].start = std::max(out.phonemes[k].start, out.phonemes[k - 1].end);
        out.phonemes[k].end = std::max(out.phonemes[k].end, out.phonemes[k].start);
    }

    // The recording's silences where the text has nothing to say: the warp stands still on
    // the reference there (an actor's pause the synthesis lacks) or pairs it with the
    // reference's own silence (a comma, the edges). A quiet stretch the reference speaks
    // through (a soft fricative, a stop's closure) is not a pause.
    for (const TimeSpan& s : rec.activity.silences) {
        const bool edge = s.start <= 0.0 || s.end >= duration - 1e-9;
        if (!edge && s.end - s.start < o.minPauseSeconds) continue;
        const std::size_t first = recFrame(s.start),
                          lastRow =
                              std::max(first, recFrame(s.end) - (recFrame(s.end) > 0 ? 1 : 0));
        const std::size_t refFrom = colLo[first], refTo = colHi[lastRow];
        std::size_t refSilent = 0;
        for (std::size_t j = refFrom; j <= refTo && j < m; ++j) refSilent += refSpoken[j] ? 0 : 1;
        const double refSpan = static_cast<double>(refTo - refFrom + 1);
        const double recSpan = static_cast<double>(lastRow - first + 1);
        // A silence the reference speaks through is a pause all the same unless it is the
        // closure of the stop whose burst ends it (the lips of p b stay shut there, the rest
        // of the mouth too): the mouth must not stay open through a silence of 0.1 s.
        if (!(refSpan <= 0.3 * recSpan || refSilent >= 0.5 * refSpan) &&
            (edge || stopBurstAt(out.phonemes, s.end)))
            continue;
        clipOutOfSilence(out, s);
    }
    if (o.closuresFromSignal) placeBilabialClosures(out, recording, o.closures, anchors);
    splitMergedWords(out, transcript);
    if (anchors.empty()) enforceMinimumDurations(out, o.minPhonemeSeconds, o.minWordSeconds);
    std::vector<bool> seen(out.words.size(), false);
    for (std::size_t k = 0; k < out.phonemes.size(); ++k) {
        const AlignedPhoneme& p = out.phonemes[k];
        if (p.word >= 0) {
            AlignedWord& w = out.words[static_cast<std::size_t>(p.word)];
            if (!seen[static_cast<std::size_t>(p.word)]) {
                seen[static_cast<std::size_t>(p.word)] = true;
                w.start = p.start;
                w.end = p.end;
            }
            w.start = std::min(w.start, p.start);
            w.end = std::max(w.end, p.end);
        }
    }
    flagLowConfidence(out, o.lowConfidence);
    if (stats) {
        double total = 0;
        for (float c : pathCosts) total += c;
        *stats = {n, m, visited, pathCosts.empty() ? 0.0 : total / pathCosts.size(), "", "", ""};
    }
    return out;
}

}  // namespace articula
