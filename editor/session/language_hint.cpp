#include "session/language_hint.hpp"

#include <array>

#include "articula/io/utf8.hpp"

namespace articula::editor {
namespace {

Script scriptOf(char32_t c) {
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
        (c >= 0xC0 && c <= 0x24F && c != 0xD7 && c != 0xF7))
        return Script::Latin;
    if (c >= 0x400 && c <= 0x52F) return Script::Cyrillic;
    if (c >= 0x370 && c <= 0x3FF) return Script::Greek;
    return Script::Unknown;
}

}  // namespace

Script dominantScript(std::string_view text) {
    std::array<std::size_t, 4> counts{};
    std::size_t letters = 0;
    for (const CodePoint& cp : decodeUtf8(text, Utf8Mode::Lenient).codePoints) {
        const Script s = scriptOf(cp.value);
        if (s == Script::Unknown) continue;
        ++counts[static_cast<std::size_t>(s)];
        ++letters;
    }
    for (std::size_t s = 1; s < counts.size(); ++s)
        if (2 * counts[s] > letters) return static_cast<Script>(s);
    return Script::Unknown;
}

Script voiceScript(std::string_view voice) {
    // The language before any region or variant ("en-us", "roa/it" -> "it").
    if (const auto slash = voice.rfind('/'); slash != std::string_view::npos)
        voice.remove_prefix(slash + 1);
    const std::string_view lang = voice.substr(0, voice.find_first_of("-_+"));
    for (std::string_view l :
         {"ru", "uk", "be", "bg", "mk", "sr", "kk", "ky", "tt", "ba", "cv", "mn", "tg"})
        if (lang == l) return Script::Cyrillic;
    for (std::string_view l :
         {"en", "de", "fr", "es", "it", "pt", "nl", "pl", "cs", "sk", "sl", "hr", "bs", "ro",
          "hu", "fi", "et", "lv", "lt", "sv", "da", "nb", "no", "is", "ga", "cy", "eu", "ca",
          "gl", "tr", "az", "sq", "mt", "af", "sw", "id", "ms", "vi", "eo", "la"})
        if (lang == l) return Script::Latin;
    if (lang == "el" || lang == "grc") return Script::Greek;
    return Script::Unknown;
}

std::string scriptName(Script s) {
    switch (s) {
        case Script::Latin:
            return "Latin";
        case Script::Cyrillic:
            return "Cyrillic";
        case Script::Greek:
            return "Greek";
        case Script::Unknown:
            break;
    }
    return "unknown";
}

std::optional<std::string> languageMismatch(std::string_view transcript, std::string_view voice) {
    const Script text = dominantScript(transcript), reads = voiceScript(voice);
    if (text == Script::Unknown || reads == Script::Unknown || text == reads) return std::nullopt;
    const std::string v(voice);
    const std::string example = text == Script::Latin ? " (File › Open…, e.g. poses/en.json)"
                                : text == Script::Cyrillic ? " (File › Open…, e.g. poses/ru.json)"
                                                           : " (File › Open…)";
    return "The transcript is written in " + scriptName(text) +
           " letters, but the take's voice is " + v + ", which reads " + scriptName(reads) +
           ": open a library with a voice for the transcript's language" + example +
           " and open the audio again, or type the transcript as it is spoken in " + v + ".";
}

}  // namespace articula::editor
