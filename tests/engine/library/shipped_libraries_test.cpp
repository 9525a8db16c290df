// Every pose library shipped in poses/ validates without warnings and round-trips exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "articula/library/library_io.hpp"

namespace articula {
namespace {

// The *.json files of poses/ that are libraries (schema.json describes them, it is not one).
std::vector<std::filesystem::path> shippedLibraries() {
    std::vector<std::filesystem::path> out;
    if (!std::filesystem::is_directory(ARTICULA_POSES_DIR)) return out;
    for (const auto& e : std::filesystem::directory_iterator(ARTICULA_POSES_DIR))
        if (e.path().extension() == ".json" && e.path().filename() != "schema.json")
            out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(ShippedLibraries, EveryLibraryValidatesAndRoundTrips) {
    const auto files = shippedLibraries();
    if (files.empty()) GTEST_SKIP() << "no pose libraries in " << ARTICULA_POSES_DIR << " yet";
    for (const auto& path : files) {
        SCOPED_TRACE(path.string());
        const LoadResult r = loadLibrary(path.string());
        ASSERT_TRUE(r.ok()) << r.formatted();
        EXPECT_TRUE(r.issues.empty()) << r.formatted();  // no warnings either
        const std::string saved = serializeLibrary(*r.library);
        const LoadResult again = parseLibrary(saved, path.filename().string());
        ASSERT_TRUE(again.ok()) << again.formatted();
        EXPECT_EQ(serializeLibrary(*again.library), saved);
        // Shipped files are kept in the canonical form, so an editor save gives no diff.
        std::ifstream in(path, std::ios::binary);
        std::stringstream bytes;
        bytes << in.rdbuf();
        EXPECT_EQ(bytes.str(), saved) << "not in canonical form: load and save it once";
    }
}

TEST(ShippedLibraries, SchemaIsValidJson) {
    const std::filesystem::path schema = std::filesystem::path(ARTICULA_POSES_DIR) / "schema.json";
    if (!std::filesystem::exists(schema)) GTEST_SKIP() << "no schema.json";
    std::ifstream in(schema, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    const auto doc = nlohmann::json::parse(bytes.str(), nullptr, false);
    ASSERT_FALSE(doc.is_discarded());
    EXPECT_EQ(doc.value("$schema", ""), "https://json-schema.org/draft/2020-12/schema");
}

}  // namespace
}  // namespace articula
