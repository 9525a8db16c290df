#include "articula/library/voice_library.hpp"

#include <filesystem>

#include "articula/library/library_io.hpp"

namespace articula {

std::string voiceLanguage(std::string_view voice) {
    if (const auto slash = voice.rfind('/'); slash != std::string_view::npos)
        voice.remove_prefix(slash + 1);
    std::string language;
    for (const char c : voice) {
        if (c == '-' || c == '_' || c == '+') break;
        language += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    }
    return language;
}

std::optional<std::string> shippedLibraryForVoice(std::string_view voice) {
    const std::string language = voiceLanguage(voice);
    if (language != "en" && language != "ru" && language != "uk") return std::nullopt;
    std::string path = shippedPosesDir() + "/" + language + ".json";
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) return std::nullopt;
    return path;
}

std::optional<std::string> libraryVoiceMismatch(const PoseLibrary& library,
                                                const std::string& libraryPath,
                                                std::string_view voice) {
    const std::string libraryLanguage = voiceLanguage(library.language);
    const std::string spoken = voiceLanguage(voice);
    if (libraryLanguage.empty() || spoken.empty() || libraryLanguage == spoken) return std::nullopt;
    std::string message = libraryPath + ": the library is for language \"" + libraryLanguage +
                          "\", the voice \"" + std::string(voice) + "\" speaks \"" + spoken +
                          "\": give ";
    if (shippedLibraryForVoice(voice))
        message += "--library poses/" + spoken + ".json, or ";
    else
        message += "a library for \"" + spoken + "\", or ";
    return message + "--force to use this library anyway";
}

}  // namespace articula
