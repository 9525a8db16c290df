// libFuzzer entry point: parseLibrary must never crash, hang or leak on any bytes, and
// whatever it accepts must save and load back to the same bytes.
//   cmake -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang -DARTICULA_FUZZ=ON
//   cmake --build build-fuzz --target fuzz_library
//   build-fuzz/fuzz/fuzz_library -max_len=65536 tests/data/libraries
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "articula/library/library_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const articula::LoadResult r = articula::parseLibrary(text, "fuzz.json");
    (void)r.formatted();
    if (r.ok()) {
        const std::string saved = articula::serializeLibrary(*r.library);
        const articula::LoadResult again = articula::parseLibrary(saved, "saved.json");
        if (!again.ok() || articula::serializeLibrary(*again.library) != saved) std::abort();
    }
    return 0;
}
