#pragma once
// Which shipped pose library speaks a voice's language, and whether a library fits a voice,
// so a run that names only a voice (or only a library) cannot lip-sync one language with
// another's poses without saying so.
//
// A voice is an eSpeak NG voice name: "en", "en-us", "en+f4", "gmw/en-US", "ru", "uk"; its
// language is the primary subtag, lower case ("en"). A library's language is its
// "language" member (BCP 47, e.g. "ru"; empty: no language, fits every voice).
#include <optional>
#include <string>
#include <string_view>

#include "articula/head/pose_library.hpp"

namespace articula {

// The primary language subtag of an eSpeak voice name or a BCP 47 tag, lower case: the part
// after the last '/' and before the first '-', '_' or '+'. "" for an empty name.
std::string voiceLanguage(std::string_view voice);

// shippedPosesDir() + "/<language>.json" when the shipped libraries have one for the voice's
// language (en, ru, uk), else nullopt.
std::optional<std::string> shippedLibraryForVoice(std::string_view voice);

// nullopt when `library` fits `voice` (the same language, or the library names none); else
// the refusal, naming both: `<libraryPath>: the library is for language "ru", the voice "en"
// speaks "en": give --library poses/en.json (or --force to use this library anyway)`.
std::optional<std::string> libraryVoiceMismatch(const PoseLibrary& library,
                                                const std::string& libraryPath,
                                                std::string_view voice);

}  // namespace articula
