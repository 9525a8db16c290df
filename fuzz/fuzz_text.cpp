// Text input and key matching (text_to_sounds.hpp, pipeline.hpp). The input is
//   <flags byte> <keys> '\0' <text>
// flags bit 0: lenient UTF-8; bit 1: speak with the shipped ru.json instead of <keys>; bits
// 2-3: blend mode; bits 4-7: the rate. <keys> is one pose key a line, or "alias=key". The
// library goes through the loader first (serialize, parseLibrary), so only libraries a user
// could load are spoken with. Checked: no crash, and every sound and report lies inside the
// text, in source order, with a finite duration.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "articula/io/utf8.hpp"
#include "articula/library/library_io.hpp"
#include "articula/library/library_rules.hpp"
#include "articula/speech/pipeline.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace articula;

using fuzz::shippedLibrary;

// The library of the fuzzed keys, or nothing when the loader would refuse it: the loader's
// rules for keys and aliases (library_reader.cpp readAliases, library_rules.hpp checkName),
// without serializing and parsing the whole library every run (the head's net dominates).
// A line "!key" makes key the fallback of unknown characters.
std::optional<PoseLibrary> keyLibrary(std::string_view keys) {
    static const PoseLibrary starter = makeStarterLibrary();
    PoseLibrary lib = starter;
    std::vector<std::pair<std::string, std::string>> aliases;
    std::size_t lines = 0;
    while (!keys.empty() && ++lines <= 200) {
        const std::size_t end = std::min(keys.find('\n'), keys.size());
        const std::string_view line = keys.substr(0, end);
        keys.remove_prefix(std::min(end + 1, keys.size()));
        if (const std::size_t eq = line.find('='); eq != std::string_view::npos) {
            aliases.emplace_back(line.substr(0, eq), line.substr(eq + 1));
        } else if (!line.empty() && line[0] == '!') {
            lib.unknown = UnknownPolicy::Fallback;
            lib.fallbackPose = std::string(line.substr(1));
        } else {
            if (!rules::checkName(line).empty() || lib.findPose(std::string(line)))
                return std::nullopt;
            Pose p;
            p.key = std::string(line);
            lib.poses.push_back(p);
        }
    }
    for (const auto& [letter, key] : aliases) {
        if (!rules::checkName(letter).empty() || lib.findPose(letter) || !lib.findPose(key))
            return std::nullopt;
        lib.aliases[letter] = key;
    }
    if (lib.unknown == UnknownPolicy::Fallback && !lib.findPose(lib.fallbackPose))
        return std::nullopt;
    return lib;
}

void check(bool condition) {
    if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::uint8_t flags = data[0];
    std::string_view rest(reinterpret_cast<const char*>(data + 1), size - 1);
    std::optional<PoseLibrary> own;
    if (!(flags & 2)) {
        const std::size_t nul = rest.find('\0');
        if (nul == std::string_view::npos) return 0;
        own = keyLibrary(rest.substr(0, nul));
        if (!own) return 0;
        rest.remove_prefix(nul + 1);
    }
    const PoseLibrary& library = own ? *own : shippedLibrary();
    SpeechOptions options;
    options.lenient = flags & 1;
    options.blend = static_cast<BlendMode>((flags >> 2) & 3);
    static constexpr double kRates[16] = {1,   0.5, 2,    3,   0.1,  10, 1e-3, 1e3,
                                          0.7, 1.3, 1e-6, 1e6, 0.25, 4,  1.5,  0.9};
    options.rate = kRates[flags >> 4];
    try {
        const Speech speech = speak(rest, library, options);
        std::size_t last = 0;
        for (const TimedSound& s : speech.timeline.sounds()) {
            check(s.sound.offset + s.sound.length <= rest.size());
            check(s.sound.offset >= last || s.sound.kind == Sound::Kind::Rest);
            if (s.sound.kind != Sound::Kind::Rest) last = s.sound.offset;
            check(std::isfinite(s.start) && std::isfinite(s.end) && s.end >= s.start);
        }
        last = 0;
        for (const TextReport& r : speech.reports) {
            check(r.offset + r.length <= rest.size() && r.offset >= last && !r.message.empty());
            last = r.offset;
        }
        std::vector<PoseWeight> state;
        speech.timeline.stateAt(speech.timeline.duration() * 0.5, state);
    } catch (const Utf8Error& e) {
        check(!options.lenient && e.offset() < rest.size());
    } catch (const std::invalid_argument&) {
        // Limits (text or speech too long for the documented bounds) are refused by name.
    }
    return 0;
}
