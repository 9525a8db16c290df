#pragma once
// A take whose transcript is written in another alphabet than its voice reads (English text
// with the Russian library's voice, "hello" read by "ru") aligns nonsense without a word of
// warning: eSpeak spells the foreign letters out in its own language. The hint names both and
// what to do. Scripts are judged from the letters only (digits, punctuation and spaces do not
// count): the one of more than half of them is the transcript's.
#include <optional>
#include <string>
#include <string_view>

namespace articula::editor {

enum class Script { Unknown, Latin, Cyrillic, Greek };

// The script of more than half of the text's letters (lenient UTF-8), Unknown when no script
// has that many or the text has no letters.
Script dominantScript(std::string_view text);
// The script an eSpeak NG voice reads ("ru", "uk", "be", "bg", "mk", "sr" ... Cyrillic; "en",
// "en-us", "de", "fr" ... Latin; "el" Greek), Unknown for others.
Script voiceScript(std::string_view voice);
std::string scriptName(Script s);  // "Latin", "Cyrillic", "Greek", "unknown"

// The hint for a transcript read by `voice`, or none when they agree (or either is Unknown):
// "The transcript is written in Latin letters, but the take's voice is ru, which reads
// Cyrillic: open a library with a voice for the transcript's language (File › Open…, e.g.
// poses/en.json) and open the audio again, or type the transcript as it is spoken in ru."
std::optional<std::string> languageMismatch(std::string_view transcript, std::string_view voice);

}  // namespace articula::editor
