// The Ukrainian library (poses/uk.json): a pose for each of the 33 letters and the apostrophe,
// the reduced vowels eSpeak NG's "uk" voice emits, and the map from its mnemonics (the voice
// uses the Russian phoneme table) to them. Sounds Ukrainian shares with Russian take the
// Russian poses unchanged.
#include <algorithm>
#include <stdexcept>

#include "library_maker.hpp"

namespace articula::make {

LanguageSpec ukrainian() {
    using namespace shape;
    const LanguageSpec ru = russian();
    auto fromRu = [&ru](const std::string& key) {
        for (const PoseSpec& p : ru.poses)
            if (p.key == key) return p;
        throw std::logic_error("the Russian library has no pose " + key);
    };
    LanguageSpec uk;
    uk.code = "uk";
    uk.name = "Ukrainian (default head)";
    uk.alphabet = "абвгґдеєжзиіїйклмнопрстуфхцчшщьюяʼ";
    for (const char* key :
         {"rest", "а", "б", "в", "д", "ж", "з", "й", "к", "л", "м", "н", "о", "п",
          "р",    "с", "т", "у", "ф", "х", "ц", "ш", "ь", "ю", "я", "ɐ", "ə", "ɪ"})
        uk.poses.push_back(fromRu(key));
    for (PoseSpec& p : uk.poses)
        if (p.key == "в")
            p.description =
                "Labiodental [ʋ]: the lower lip drawn up and in under the upper teeth line (also "
                "where speakers say [w], before consonants and at a word's end).";
    const std::vector<PoseSpec> own = {
        // Vowels: и is [ɪ] (Russian ы-like, less spread than і), е is open-mid [ɛ], є ї carry
        // the j-glide.
        {"и",
         "y",
         "Near-close vowel [ɪ]: spread less than i, the jaw a little lower.",
         {.jaw = -0.32, .spread = 0.30, .cornerLift = 0.03},
         {},
         kVowel},
        {"і",
         "i",
         "Close front vowel [i]: lips spread widest, jaw nearly closed.",
         {.jaw = -0.25, .spread = 0.50, .cornerLift = 0.08, .upperLipUp = 0.04},
         {},
         kVowel},
        {"ї",
         "ji",
         "j-glide + i: the shape of i, a touch less spread.",
         {.jaw = -0.24, .spread = 0.46, .cornerLift = 0.07, .upperLipUp = 0.03},
         {},
         kVowel},
        {"е",
         "e",
         "Open-mid front vowel [ɛ]: slightly open and slightly spread.",
         {.jaw = -0.60, .spread = 0.20, .cornerLift = 0.03},
         {},
         kVowel},
        {"є",
         "je",
         "j-glide + e: spread, the jaw half open.",
         {.jaw = -0.50, .spread = 0.35, .cornerLift = 0.05},
         {},
         kVowel},
        // Consonants Ukrainian has of its own.
        {"г",
         "h",
         "Voiced glottal fricative [ɦ]: the lips take no part, jaw open-ish.",
         {.jaw = -0.50},
         {},
         kConsonant},
        {"ґ", "g", "Velar stop [g]: jaw open-ish, lips neutral.", kVelar, {}, kConsonant},
        {"ч",
         "ch",
         "Hard post-alveolar affricate [tʃ]: lips rounded and pushed out a little.",
         {.jaw = -0.26, .spread = -0.18, .lowerLipOut = 0.18, .upperLipOut = 0.18},
         {},
         kConsonant},
        {"щ",
         "shch",
         "[ʃtʃ]: as sh, a little less rounded.",
         {.jaw = -0.28, .spread = -0.15, .lowerLipOut = 0.18, .upperLipOut = 0.18},
         {},
         kConsonant},
        // The apostrophe separates: after a hard consonant the я ю є ї that follows starts with
        // its own [j] (м'ясо [mjaso]), so it is the j-glide's shape, briefly, not a pause.
        {"ʼ",
         "apostrophe",
         "Apostrophe: the j-glide that separates a hard consonant from я ю є ї.",
         {.jaw = -0.22, .spread = 0.30, .cornerLift = 0.04},
         {},
         kConsonant,
         false,
         0.08},
    };
    uk.poses.insert(uk.poses.end(), own.begin(), own.end());
    // In the alphabet's order (rest first, the reduced vowels last), as an animator reads it.
    auto rank = [&uk](const PoseSpec& p) {
        if (p.key == kRestPoseKey) return std::string::size_type{0};
        const auto at = uk.alphabet.find(p.key);
        return at == std::string::npos ? uk.alphabet.size() + 1 : at + 1;
    };
    std::stable_sort(uk.poses.begin(), uk.poses.end(),
                     [&rank](const PoseSpec& a, const PoseSpec& b) { return rank(a) < rank(b); });
    // The apostrophe as typed: ' (U+0027) and ’ (U+2019) as well as ʼ (U+02BC).
    uk.aliases = {{"'", "ʼ"}, {"’", "ʼ"}};
    uk.espeakVoice = "uk";
    uk.phonemes = espeakPauses();
    const std::map<std::string, std::string> map = {
        {"a", "а"},  {"A", "а"},   {"V", "ɐ"},   {"V#", "ɐ"},  {"a#", "ə"},  {"@", "ə"},
        {"@-", "ə"}, {"ja", "я"},  {"ja#", "я"}, {"e", "е"},   {"E", "е"},   {"E2", "е"},
        {"E%", "е"}, {"E3", "є"},  {"E#", "и"},  {"i", "і"},   {"I", "и"},   {"I#", "и"},
        {"I2", "ɪ"}, {"I3", "ɪ"},  {"I^", "й"},  {"y", "и"},   {"o", "о"},   {"O", "о"},
        {"8", "о"},  {"Y", "о"},   {"u", "у"},   {"u#", "у"},  {"u\"", "ю"}, {"ju", "ю"},
        {"p", "п"},  {"b", "б"},   {"m", "м"},   {"m;", "м"},  {"f", "ф"},   {"v", "в"},
        {"w", "у"},  {"t", "т"},   {"t;", "т"},  {"d", "д"},   {"d;", "д"},  {"n", "н"},
        {"n_", "н"}, {"n#", "н"},  {"n^", "н"},  {"l", "л"},   {"l^", "л"},  {"l/", "л"},
        {"r", "р"},  {"R", "р"},   {"R4", "р"},  {"s", "с"},   {"s;", "с"},  {"z", "з"},
        {"z;", "з"}, {"ts", "ц"},  {"S", "ш"},   {"Z", "ж"},   {"S;", "щ"},  {"Z;", "ж"},
        {"tS", "ч"}, {"tS;", "ч"}, {"dZ", "ж"},  {"dZ;", "ж"}, {"k", "к"},   {"g", "ґ"},
        {"x", "х"},  {"h", "г"},   {"Q", "г"},   {"j", "й"},   {"c", "к"},   {"J", "ґ"},
        {"C", "х"},  {"?", "ə"},   {";", "ь"},
    };
    uk.phonemes.insert(map.begin(), map.end());
    // English words in Ukrainian text: the nearest Ukrainian sound's pose.
    addEnglishLoans(
        uk.phonemes,
        {{"rest", "rest"}, {"iː", "і"}, {"ɪ", "и"},  {"ɛ", "е"},  {"æ", "я"},  {"ɑ", "а"},
         {"ʌ", "ɐ"},       {"ɔ", "о"},  {"ʊ", "у"},  {"uː", "у"}, {"ə", "ə"},  {"ɝ", "ə"},
         {"eɪ", "е"},      {"aɪ", "а"}, {"ɔɪ", "о"}, {"aʊ", "а"}, {"oʊ", "о"}, {"p", "п"},
         {"b", "б"},       {"m", "м"},  {"f", "ф"},  {"v", "в"},  {"θ", "т"},  {"ð", "д"},
         {"t", "т"},       {"d", "д"},  {"n", "н"},  {"l", "л"},  {"s", "с"},  {"z", "з"},
         {"ʃ", "ш"},       {"ʒ", "ж"},  {"tʃ", "ч"}, {"dʒ", "ж"}, {"ɹ", "р"},  {"k", "к"},
         {"g", "ґ"},       {"ŋ", "н"},  {"h", "г"},  {"w", "у"},  {"j", "й"}});
    // As Russian's, but е is [ɛ] (no э) and и is [ɪ]: і stands for ih.
    uk.rhubarbPoses = {{"A", "м"}, {"B", "с"}, {"C", "е"}, {"D", "а"},   {"E", "о"},
                       {"F", "у"}, {"G", "ф"}, {"H", "л"}, {"X", "rest"}};
    uk.oculusPoses = {{"sil", "rest"}, {"PP", "м"}, {"FF", "ф"}, {"TH", "т"}, {"DD", "д"},
                      {"kk", "к"},     {"CH", "ш"}, {"SS", "с"}, {"nn", "н"}, {"RR", "р"},
                      {"aa", "а"},     {"E", "е"},  {"ih", "і"}, {"oh", "о"}, {"ou", "у"}};
    return uk;
}

}  // namespace articula::make
