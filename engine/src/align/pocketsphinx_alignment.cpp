#include "articula/align/pocketsphinx_alignment.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>

#include "articula/align/minimum_durations.hpp"
#include "articula/audio/audio_file.hpp"
#include "articula/voice/espeak_synth.hpp"

#if ARTICULA_HAVE_POCKETSPHINX
#include <pocketsphinx.h>
#include <sphinxbase/jsgf.h>

#include "pocketsphinx_decode.hpp"
#endif

#ifndef ARTICULA_POCKETSPHINX_MODELDIR
#define ARTICULA_POCKETSPHINX_MODELDIR "/usr/share/pocketsphinx/model"
#endif

namespace articula {
namespace {

struct Word {
    std::string text;  // lower case
    std::size_t offset = 0, length = 0;
};

// Runs of letters (ASCII or any UTF-8 byte >= 0x80) and apostrophes.
std::vector<Word> transcriptWords(std::string_view t) {
    std::vector<Word> words;
    std::size_t k = 0;
    auto inWord = [&](unsigned char c) { return std::isalnum(c) || c == '\'' || c >= 0x80; };
    while (k < t.size()) {
        while (k < t.size() && !inWord(static_cast<unsigned char>(t[k]))) ++k;
        const std::size_t start = k;
        while (k < t.size() && inWord(static_cast<unsigned char>(t[k]))) ++k;
        if (k == start) break;
        Word w;
        w.offset = start;
        w.length = k - start;
        for (std::size_t j = start; j < k; ++j)
            w.text += static_cast<char>(std::tolower(static_cast<unsigned char>(t[j])));
        while (!w.text.empty() && w.text.front() == '\'') {
            w.text.erase(0, 1);
        }
        while (!w.text.empty() && w.text.back() == '\'') w.text.pop_back();
        if (!w.text.empty()) words.push_back(std::move(w));
    }
    return words;
}

using Dictionary = std::map<std::string, std::vector<std::vector<std::string>>>;

// CMUdict's text ("word PH ON ES" and "word(2) ..." lines), read once; "" when missing.
const std::string& cmudictText() {
    static const std::string text = [] {
        std::ifstream in(std::string(ARTICULA_POCKETSPHINX_MODELDIR) + "/en-us/cmudict-en-us.dict",
                         std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }();
    return text;
}

// The pronunciations of `words` only (parsing all 135,000 entries cost more than the
// decoding of a short line).
Dictionary cmudict(const std::vector<Word>& words) {
    std::set<std::string, std::less<>> wanted;
    for (const Word& w : words) wanted.insert(w.text);
    Dictionary d;
    const std::string& text = cmudictText();
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t eol = text.find('\n', at);
        if (eol == std::string::npos) eol = text.size();
        const std::string_view line(text.data() + at, eol - at);
        at = eol + 1;
        std::size_t k = line.find(' ');
        if (k == std::string_view::npos) continue;
        std::string_view word = line.substr(0, k);
        if (const auto paren = word.find('('); paren != std::string_view::npos)
            word = word.substr(0, paren);
        const auto found = wanted.find(word);
        if (found == wanted.end()) continue;
        std::vector<std::string> phones;
        while (k < line.size()) {
            while (k < line.size() && line[k] == ' ') ++k;
            const std::size_t s = k;
            while (k < line.size() && line[k] != ' ' && line[k] != '\r') ++k;
            if (k > s) phones.emplace_back(line.substr(s, k - s));
            if (k < line.size() && line[k] == '\r') break;
        }
        if (!phones.empty()) d[*found].push_back(std::move(phones));
    }
    return d;
}

// eSpeak NG's English phonemes of a word CMUdict lacks, as ARPAbet (the model's phones);
// empty when eSpeak is missing or gives a phoneme the table does not know.
std::vector<std::string> espeakPronunciation(const std::string& word) {
    static const std::map<std::string, std::vector<std::string>, std::less<>> table = {
        {"a", {"AE"}},         {"a2", {"AE"}},      {"a#", {"AH"}},        {"A:", {"AA"}},
        {"A@", {"AA", "R"}},   {"aI", {"AY"}},      {"aI@", {"AY", "ER"}}, {"aU", {"AW"}},
        {"aU@", {"AW", "ER"}}, {"@", {"AH"}},       {"@2", {"AH"}},        {"@5", {"AH"}},
        {"@L", {"AH", "L"}},   {"3", {"ER"}},       {"3:", {"ER"}},        {"b", {"B"}},
        {"d", {"D"}},          {"d#", {"D"}},       {"D", {"DH"}},         {"dZ", {"JH"}},
        {"e", {"EH"}},         {"E", {"EH"}},       {"E2", {"EH"}},        {"e#", {"EH"}},
        {"e@", {"EH", "R"}},   {"eI", {"EY"}},      {"f", {"F"}},          {"g", {"G"}},
        {"h", {"HH"}},         {"i", {"IY"}},       {"i:", {"IY"}},        {"I", {"IH"}},
        {"I2", {"IH"}},        {"I#", {"IH"}},      {"i@", {"IY", "AH"}},  {"i@3", {"IY", "R"}},
        {"IR", {"IH", "R"}},   {"j", {"Y"}},        {"k", {"K"}},          {"x", {"K"}},
        {"l", {"L"}},          {"l-", {"AH", "L"}}, {"m", {"M"}},          {"m-", {"AH", "M"}},
        {"n", {"N"}},          {"n-", {"AH", "N"}}, {"N", {"NG"}},         {"0", {"AA"}},
        {"0#", {"AA"}},        {"O", {"AO"}},       {"O:", {"AO"}},        {"O@", {"AO", "R"}},
        {"o@", {"AO", "R"}},   {"OI", {"OY"}},      {"oU", {"OW"}},        {"oU#", {"OW"}},
        {"p", {"P"}},          {"r", {"R"}},        {"r-", {"ER"}},        {"s", {"S"}},
        {"S", {"SH"}},         {"t", {"T"}},        {"t2", {"T"}},         {"t#", {"T"}},
        {"T", {"TH"}},         {"tS", {"CH"}},      {"u:", {"UW"}},        {"U", {"UH"}},
        {"U@", {"UH", "R"}},   {"V", {"AH"}},       {"VR", {"AH", "R"}},   {"v", {"V"}},
        {"w", {"W"}},          {"w#", {"W"}},       {"z", {"Z"}},          {"z#", {"Z"}},
        {"Z", {"ZH"}}};
    if (!espeakAvailable()) return {};
    SynthesisOptions options;
    options.voice = "en-us";
    Synthesis synthesis;
    try {
        synthesis = synthesize(word, options);
    } catch (const std::exception&) {
        return {};
    }
    std::vector<std::string> phones;
    for (const PhonemeEvent& e : synthesis.phonemes) {
        if (isPausePhoneme(e.mnemonic)) continue;
        std::string m = e.mnemonic;
        while (!m.empty() && (m[0] == '\'' || m[0] == ',' || m[0] == '%' || m[0] == '='))
            m.erase(0, 1);
        const auto found = table.find(m);
        if (found == table.end()) return {};
        phones.insert(phones.end(), found->second.begin(), found->second.end());
    }
    return phones;
}

// CMUdict's pronunciations of the words, and eSpeak's for those it lacks.
Dictionary pronunciations(const std::vector<Word>& words) {
    Dictionary d = cmudict(words);
    for (const Word& w : words)
        if (!d.count(w.text))
            if (std::vector<std::string> phones = espeakPronunciation(w.text); !phones.empty())
                d[w.text].push_back(std::move(phones));
    return d;
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::string espeakMnemonicOfArpabet(std::string_view phone) {
    static const std::map<std::string, std::string, std::less<>> table = {
        {"AA", "A:"}, {"AE", "a"},  {"AH", "V"}, {"AO", "O:"}, {"AW", "aU"}, {"AY", "aI"},
        {"B", "b"},   {"CH", "tS"}, {"D", "d"},  {"DH", "D"},  {"EH", "E"},  {"ER", "3:"},
        {"EY", "eI"}, {"F", "f"},   {"G", "g"},  {"HH", "h"},  {"IH", "I"},  {"IY", "i:"},
        {"JH", "dZ"}, {"K", "k"},   {"L", "l"},  {"M", "m"},   {"N", "n"},   {"NG", "N"},
        {"OW", "oU"}, {"OY", "OI"}, {"P", "p"},  {"R", "r"},   {"S", "s"},   {"SH", "S"},
        {"T", "t"},   {"TH", "T"},  {"UH", "U"}, {"UW", "u:"}, {"V", "v"},   {"W", "w"},
        {"Y", "j"},   {"Z", "z"},   {"ZH", "Z"}};
    const auto it = table.find(phone);
    return it == table.end() ? std::string() : it->second;
}

std::vector<std::string> pocketsphinxUnknownWords(std::string_view transcript) {
    std::vector<std::string> unknown;
    const std::vector<Word> words = transcriptWords(transcript);
    const Dictionary d = pronunciations(words);
    for (const Word& w : words)
        if (!d.count(w.text)) unknown.push_back(w.text);
    return unknown;
}

#if ARTICULA_HAVE_POCKETSPHINX

bool pocketsphinxAvailable() {
    static const bool available = !cmudictText().empty();
    return available;
}

Alignment alignWithPocketSphinx(const AudioClip& recording, std::string_view transcript,
                                double minWordSeconds) {
    if (recording.samples.empty()) throw std::invalid_argument("the recording is empty");
    const std::vector<Word> words = transcriptWords(transcript);
    if (words.empty()) throw std::invalid_argument("the transcript has no words");
    const Dictionary dictionary = pronunciations(words);
    std::set<std::string> phones;
    std::string grammar = "#JSGF V1.0;\ngrammar transcript;\npublic <s> =";
    for (const Word& w : words) {
        const auto found = dictionary.find(w.text);
        if (found == dictionary.end())
            throw std::invalid_argument("\"" + w.text +
                                        "\" is neither in PocketSphinx's dictionary nor spoken "
                                        "by eSpeak NG in phones it knows");
        grammar += " (";
        for (std::size_t k = 0; k < found->second.size(); ++k) {
            grammar += k ? " |" : "";
            for (const std::string& p : found->second[k]) {
                grammar += " " + lower(p);
                phones.insert(p);
            }
        }
        grammar += " )";
    }
    grammar += ";\n";

    // The phone dictionary: a temporary file (ps_init reads -dict from a path).
    char path[] = "/tmp/articula-phones-XXXXXX";
    const int fd = mkstemp(path);
    if (fd < 0) throw std::runtime_error("cannot create a temporary phone dictionary");
    {
        std::string text;
        for (const std::string& p : phones) text += lower(p) + " " + p + "\n";
        const bool ok = write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
        close(fd);
        if (!ok) {
            unlink(path);
            throw std::runtime_error("cannot write a temporary phone dictionary");
        }
    }
    const std::string hmm = std::string(ARTICULA_POCKETSPHINX_MODELDIR) + "/en-us/en-us";
    static std::mutex decoderMutex;  // sphinxbase's logging and globals are not thread-safe
    std::lock_guard lock(decoderMutex);
    cmd_ln_t* config = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmm.c_str(), "-dict", path,
                                   "-logfn", "/dev/null", nullptr);
    ps_decoder_t* decoder = config ? ps_init(config) : nullptr;
    unlink(path);
    if (!decoder) {
        if (config) cmd_ln_free_r(config);
        throw std::runtime_error("PocketSphinx cannot load its model " + hmm);
    }
    const std::unique_ptr<ps_decoder_t, int (*)(ps_decoder_t*)> owned(decoder, ps_free);
    cmd_ln_free_r(config);  // the decoder keeps its own reference
    // The grammar parsed, built and freed here rather than by ps_set_jsgf_string, which in
    // 5prealpha never frees the parsed grammar (LeakSanitizer: jsgf_grammar_new's allocations).
    const std::unique_ptr<jsgf_t, void (*)(jsgf_t*)> jsgf(
        jsgf_parse_string(grammar.c_str(), nullptr), jsgf_grammar_free);
    jsgf_rule_t* rule = jsgf ? jsgf_get_public_rule(jsgf.get()) : nullptr;
    fsg_model_t* fsg = rule ? jsgf_build_fsg(jsgf.get(), rule, ps_get_logmath(decoder),
                                             cmd_ln_float32_r(ps_get_config(decoder), "-lw"))
                            : nullptr;
    const int set = fsg ? ps_set_fsg(decoder, "transcript", fsg) : -1;
    if (fsg) fsg_model_free(fsg);  // the search keeps its own reference
    if (set < 0 || ps_set_search(decoder, "transcript") < 0)
        throw std::invalid_argument("PocketSphinx refuses the transcript's grammar");
    decodeUtterance(decoder, recording);

    Alignment a;
    a.duration = recording.duration();
    for (const Word& w : words)
        a.words.push_back(AlignedWord{w.text, w.offset, w.length, 0, 0, 1.0});
    for (AlignedWord& w : a.words)
        w.text = std::string(transcript.substr(w.textOffset, w.textLength));
    // Phones in order; the k-th word's phones are the next ones its pronunciation has, so
    // count them off the decoded sequence by the pronunciations' lengths (the decoder chose
    // one of them: the first whose phones match).
    struct Segment {
        std::string phone;
        double start, end;
        double score;  // acoustic score a frame (<= 0: against the best senone of each frame)
    };
    std::vector<Segment> segments;
    for (ps_seg_t* seg = ps_seg_iter(decoder); seg; seg = ps_seg_next(seg)) {
        int sf = 0, ef = 0;
        ps_seg_frames(seg, &sf, &ef);
        int32 ascr = 0, lscr = 0, lback = 0;
        ps_seg_prob(seg, &ascr, &lscr, &lback);
        const char* name = ps_seg_word(seg);
        std::string phone = name ? name : "";
        const double s = sf * 0.01, e = std::min(a.duration, (ef + 1) * 0.01);
        if (phone.empty() || phone[0] == '<' || phone[0] == '[' || phone == "sil") {
            if (e > s) a.pauses.push_back({s, e});
            continue;
        }
        for (char& c : phone) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        segments.push_back({phone, s, e, static_cast<double>(ascr) / std::max(1, ef - sf + 1)});
    }
    if (segments.empty())
        throw std::invalid_argument("PocketSphinx found no path through the transcript");
    // Confidence from the phone's acoustic score a frame (ps_seg_prob; the model scores each
    // frame against its best senone, so 0 is a perfect match) against the utterance's median
    // phone: 1 up to the median, 0.5 at 2.5 times it, 0 at 4 times. A phone the path
    // squeezes into frames it hardly matches scores 4-8 times the median (a word the
    // transcript has and the actor does not say: "not" added to LibriVox 0930); on the
    // LibriVox clips 9 % of the phones are flagged.
    std::vector<double> scores;
    for (const Segment& g : segments) scores.push_back(g.score);
    std::nth_element(scores.begin(), scores.begin() + static_cast<long>(scores.size() / 2),
                     scores.end());
    const double median = std::min(-1e-6, scores[scores.size() / 2]);
    auto confidenceOf = [&](const Segment& g) {
        return std::clamp((4.0 - g.score / median) / 3.0, 0.0, 1.0);
    };
    std::size_t at = 0;
    for (std::size_t k = 0; k < words.size(); ++k) {
        const auto& prons = dictionary.at(words[k].text);
        std::size_t take = 0;
        for (const auto& pron : prons) {
            if (at + pron.size() > segments.size()) continue;
            bool match = true;
            for (std::size_t j = 0; j < pron.size() && match; ++j)
                match = segments[at + j].phone == pron[j];
            if (match) {
                take = std::max(take, pron.size());
            }
        }
        if (take == 0)
            throw std::invalid_argument("PocketSphinx's path does not spell \"" + words[k].text +
                                        "\"");
        for (std::size_t j = 0; j < take; ++j, ++at) {
            AlignedPhoneme p;
            p.mnemonic = espeakMnemonicOfArpabet(segments[at].phone);
            p.start = segments[at].start;
            p.end = segments[at].end;
            p.confidence = confidenceOf(segments[at]);
            p.word = static_cast<int>(k);
            a.phonemes.push_back(std::move(p));
        }
    }
    enforceMinimumDurations(a, 0.015, minWordSeconds);
    return a;
}

#else

bool pocketsphinxAvailable() {
    return false;
}

Alignment alignWithPocketSphinx(const AudioClip&, std::string_view, double) {
    throw std::runtime_error(
        "this build has no PocketSphinx (configure with "
        "-DARTICULA_WITH_POCKETSPHINX=ON and libpocketsphinx-dev)");
}

#endif

}  // namespace articula
