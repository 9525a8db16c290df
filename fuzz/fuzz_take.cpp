// Takes (align/take.hpp, *.take.json): whatever a take file holds, parseTake reads a valid
// take or throws a TakeError whose every line names the file and a place. A take it reads is
// what the editor then works with, so it must also survive what the editor does next:
// written back (takeToJson) it reads again to the same JSON (a saved take always reopens),
// and its corrections apply to its alignment (anchorsOf, applyCorrections) with times that
// stay finite and inside the recording.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <string_view>

#include "articula/align/take.hpp"

namespace {

void check(bool condition) {
    if (!condition) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace articula;
    const std::string name = "fuzz.take.json";
    const std::string_view json(reinterpret_cast<const char*>(data), size);
    Take take;
    try {
        take = parseTake(json, name);
    } catch (const TakeError& e) {
        std::istringstream lines(e.what());
        std::string line;
        bool any = false;
        while (std::getline(lines, line)) {
            check(line.rfind(name + ":", 0) == 0 && line.size() > name.size() + 2);
            any = true;
        }
        check(any);
        return 0;
    }
    const std::string written = takeToJson(take);
    try {
        check(takeToJson(parseTake(written, name)) == written);
    } catch (const TakeError&) {
        std::abort();  // the writer wrote a take its own reader refuses
    }
    check(!recordingPath("/takes/a.take.json", take).empty());
    if (take.alignment) {
        Alignment a = *take.alignment;
        (void)anchorsOf(take.corrections);
        applyCorrections(a, take.corrections);
        for (const AlignedPhoneme& p : a.phonemes)
            check(std::isfinite(p.start) && std::isfinite(p.end) && p.start <= p.end + 1e-9 &&
                  p.start >= -1e-9);
        for (const AlignedWord& w : a.words) check(std::isfinite(w.start) && std::isfinite(w.end));
    }
    return 0;
}
