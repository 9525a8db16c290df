#include "articula/align/letter_phonemes.hpp"

#include <limits>
#include <map>
#include <string_view>

namespace articula {
namespace {

// The sounds a letter may be, as the first character of an eSpeak mnemonic (stress marks
// and length/palatalisation marks stripped). Lower-case Cyrillic and Latin.
const std::map<std::string, std::string, std::less<>>& letterSounds() {
    static const std::map<std::string, std::string, std::less<>> sounds = {
        {"а", "aAV@"},   {"б", "bp"},     {"в", "vfwu"}, {"г", "ghGx"}, {"ґ", "g"},
        {"д", "dt"},     {"е", "eEiIj@"}, {"ё", "oOj"},  {"є", "eEj"},  {"ж", "Zz"},
        {"з", "zs"},     {"и", "iIy1j"},  {"і", "iI"},   {"ї", "ij"},   {"й", "ji"},
        {"к", "kg"},     {"л", "lL"},     {"м", "m"},    {"н", "nN"},   {"о", "oOaA@V"},
        {"п", "pb"},     {"р", "rR"},     {"с", "sz"},   {"т", "td"},   {"у", "uUw"},
        {"ф", "fv"},     {"х", "xhk"},    {"ц", "t"},    {"ч", "t"},    {"ш", "S"},
        {"щ", "St"},     {"ы", "y1iI"},   {"э", "eE"},   {"ю", "juU"},  {"я", "jaAiI@"},
        {"a", "aAV@eE"}, {"b", "b"},      {"c", "kst"},  {"d", "dt"},   {"e", "eEiI@3"},
        {"f", "f"},      {"g", "gdZ"},    {"h", "h"},    {"i", "iIa"},  {"j", "dj"},
        {"k", "k"},      {"l", "l"},      {"m", "m"},    {"n", "nN"},   {"o", "oO0aA@Vu"},
        {"p", "p"},      {"q", "k"},      {"r", "r"},    {"s", "sz"},   {"t", "tTD"},
        {"u", "uUVj@"},  {"v", "v"},      {"w", "wu"},   {"x", "kz"},   {"y", "jiIa"},
        {"z", "zs"}};
    return sounds;
}

bool silentLetter(std::string_view l) {
    return l == "ь" || l == "ъ" || l == "'" || l == "ʼ" || l == "’";
}

// Letters that are two sounds: iotated vowels (j + vowel), щ (S; + tS;).
bool twoSoundLetter(std::string_view l) {
    return l == "я" || l == "ю" || l == "е" || l == "ё" || l == "є" || l == "ї" || l == "щ";
}

char soundOf(const std::string& mnemonic) {
    for (char c : mnemonic)
        if (c != '\'' && c != ',' && c != '%' && c != '=') return c;
    return '\0';
}

std::string lowerCyrillic(const std::string& s) {
    // The letters' capitals: А..Я (U+0410..U+042F) -> а..я, Ё -> ё, Є Ї І Ґ -> є ї і ґ; ASCII.
    static const std::map<std::string, std::string> upper = {
        {"Ё", "ё"}, {"Є", "є"}, {"Ї", "ї"}, {"І", "і"}, {"Ґ", "ґ"}};
    if (const auto it = upper.find(s); it != upper.end()) return it->second;
    if (s.size() == 2 && static_cast<unsigned char>(s[0]) == 0xD0) {
        const unsigned char c = static_cast<unsigned char>(s[1]);
        if (c >= 0x90 && c <= 0x9F) return std::string{'\xD0', static_cast<char>(c + 0x20)};
        if (c >= 0xA0 && c <= 0xAF) return std::string{'\xD1', static_cast<char>(c - 0x20)};
    }
    if (s.size() == 1 && s[0] >= 'A' && s[0] <= 'Z')
        return std::string(1, static_cast<char>(s[0] + 32));
    return s;
}

}  // namespace

std::optional<std::vector<LetterSpan>> lettersToPhonemes(
    const std::vector<std::string>& letters, const std::vector<std::string>& mnemonics) {
    const std::size_t n = letters.size(), m = mnemonics.size();
    if (n == 0) return std::nullopt;
    std::vector<std::string> lower(n);
    for (std::size_t i = 0; i < n; ++i) lower[i] = lowerCyrillic(letters[i]);
    auto fits = [&](std::size_t i, std::size_t j) {
        const auto it = letterSounds().find(lower[i]);
        const char c = soundOf(mnemonics[j]);
        return it != letterSounds().end() && c != '\0' && it->second.find(c) != std::string::npos;
    };
    constexpr int kInf = std::numeric_limits<int>::max() / 4;
    // cost[i][j]: the first i letters on the first j phonemes; from[i][j] the step taken.
    std::vector<std::vector<int>> cost(n + 1, std::vector<int>(m + 1, kInf));
    std::vector<std::vector<int>> from(n + 1, std::vector<int>(m + 1, -1));
    cost[0][0] = 0;
    for (std::size_t i = 0; i <= n; ++i)
        for (std::size_t j = 0; j <= m; ++j) {
            const int c = cost[i][j];
            if (c >= kInf) continue;
            auto relax = [&](std::size_t ni, std::size_t nj, int add, int step) {
                if (ni <= n && nj <= m && c + add < cost[ni][nj]) {
                    cost[ni][nj] = c + add;
                    from[ni][nj] = step;
                }
            };
            if (i < n) relax(i + 1, j, silentLetter(lower[i]) ? 0 : 3, 0);  // silent letter
            if (i < n && j < m)
                relax(i + 1, j + 1, silentLetter(lower[i]) ? 3 : (fits(i, j) ? 0 : 2), 1);
            if (i < n && j + 1 < m && twoSoundLetter(lower[i]))
                relax(i + 1, j + 2,
                      (soundOf(mnemonics[j]) == 'j' || soundOf(mnemonics[j]) == 'S') ? 0 : 3, 2);
            if (i > 0 && j < m) relax(i, j + 1, 2, 3);  // a phoneme no letter writes
        }
    if (cost[n][m] >= kInf || cost[n][m] > 2 * static_cast<int>((n + 2) / 3)) return std::nullopt;
    std::vector<LetterSpan> spans(n);
    std::size_t i = n, j = m;
    std::size_t end = m;  // the current letter's end (phonemes it absorbed)
    while (i > 0 || j > 0) {
        const int step = from[i][j];
        if (step == 3) {
            --j;
            continue;
        }
        const std::size_t take = step == 0 ? 0 : static_cast<std::size_t>(step);
        spans[i - 1] = {j - take, end};
        j -= take;
        --i;
        end = j;
    }
    for (LetterSpan& s : spans)
        if (s.end < s.first) s.end = s.first;
    return spans;
}

}  // namespace articula
