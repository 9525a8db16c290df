// poses/schema.json states the same bounds as library_rules.hpp: each number the schema
// gives is compared with the header's, and its patterns (language tags, names) are matched
// against the rules' verdicts on a table of strings.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "articula/library/library_rules.hpp"

namespace articula {
namespace {

const nlohmann::json& schema() {
    static const nlohmann::json doc = [] {
        std::ifstream in(std::filesystem::path(ARTICULA_POSES_DIR) / "schema.json",
                         std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        return nlohmann::json::parse(text.str());
    }();
    return doc;
}

const nlohmann::json& at(const std::string& pointer) {
    return schema().at(nlohmann::json::json_pointer(pointer));
}

TEST(LibraryRulesSchema, NumbersAreTheHeaders) {
    EXPECT_EQ(at("/$defs/duration/exclusiveMinimum"), 0);
    EXPECT_EQ(at("/$defs/duration/maximum"), rules::kMaxSeconds);
    EXPECT_EQ(at("/$defs/pause/minimum"), 0);
    EXPECT_EQ(at("/$defs/pause/maximum"), rules::kMaxSeconds);
    EXPECT_EQ(at("/$defs/angularAmplitude/minimum"), -rules::kMaxAngularAmplitude);
    EXPECT_EQ(at("/$defs/angularAmplitude/maximum"), rules::kMaxAngularAmplitude);
    EXPECT_EQ(at("/$defs/radialAmplitude/minimum"), -rules::kMaxRadialAmplitude);
    EXPECT_EQ(at("/$defs/radialAmplitude/maximum"), rules::kMaxRadialAmplitude);
    EXPECT_EQ(at("/$defs/sigma/minimum"), rules::kMinSigma);
    EXPECT_EQ(at("/$defs/sigma/maximum"), rules::kMaxSigma);
    EXPECT_EQ(at("/$defs/name/minLength"), 1);
    EXPECT_EQ(at("/$defs/name/maxLength"), rules::kMaxNameLength);
    EXPECT_EQ(at("/$defs/netSize/minimum"), 1);
    EXPECT_EQ(at("/$defs/netSize/maximum"), rules::kMaxNetSize);
    EXPECT_EQ(at("/$defs/head/properties/net/maxItems"), rules::kMaxNetSize);
    EXPECT_EQ(at("/$defs/head/properties/net/items/maxItems"), rules::kMaxNetSize);
    EXPECT_EQ(at("/$defs/order/minimum"), rules::kMinOrder);
    EXPECT_EQ(at("/$defs/order/maximum"), rules::kMaxOrder);
    EXPECT_EQ(at("/$defs/range/prefixItems/0/maximum"), rules::kMaxNetSize - 1);
    EXPECT_EQ(at("/$defs/range/prefixItems/1/maximum"), rules::kMaxNetSize - 1);
    EXPECT_EQ(at("/properties/muscles/maxItems"), rules::kMaxMuscles);
    EXPECT_EQ(at("/properties/poses/maxItems"), rules::kMaxPoses);
    // The latitude bound is pi/2 plus the pole tolerance, as the file writes it.
    const auto& beta = at("/$defs/head/properties/net/items/items/prefixItems/1");
    EXPECT_NEAR(beta.at("maximum").get<double>(), rules::kPi / 2 + rules::kPoleTolerance, 1e-10);
    EXPECT_NEAR(beta.at("minimum").get<double>(), -rules::kPi / 2 - rules::kPoleTolerance, 1e-10);
    const auto& r = at("/$defs/head/properties/net/items/items/prefixItems/2");
    EXPECT_EQ(r.at("minimum").get<double>(), rules::kMinRadius);
    EXPECT_EQ(r.at("maximum").get<double>(), rules::kMaxRadius);
    // Every name, key and alias letter uses the one definition.
    EXPECT_EQ(at("/$defs/muscle/properties/name/$ref"), "#/$defs/name");
    EXPECT_EQ(at("/$defs/pose/properties/key/$ref"), "#/$defs/name");
    EXPECT_EQ(at("/properties/aliases/propertyNames/$ref"), "#/$defs/name");
    EXPECT_EQ(at("/$defs/muscle/properties/sigma/$ref"), "#/$defs/sigma");
    EXPECT_EQ(at("/$defs/activation/properties/sigma/$ref"), "#/$defs/sigma");
    EXPECT_EQ(at("/$defs/activation/properties/alpha0/$ref"), "#/$defs/angularAmplitude");
    EXPECT_EQ(at("/$defs/activation/properties/beta0/$ref"), "#/$defs/angularAmplitude");
    EXPECT_EQ(at("/$defs/activation/properties/r0/$ref"), "#/$defs/radialAmplitude");
}

TEST(LibraryRulesSchema, LanguagePatternIsTheRule) {
    const std::regex pattern(at("/properties/language/pattern").get<std::string>());
    for (const char* tag : {"", "ru", "en-GB", "zh-Hant-TW", "x", "ru-", "-ru", "abcdefghi",
                            "en-abcdefghi", "en-GB-1", "r1", "ru GB", "ру"})
        EXPECT_EQ(std::regex_search(tag, pattern), rules::checkLanguage(tag).empty()) << tag;
}

TEST(LibraryRulesSchema, NamePatternIsTheRule) {
    // Short names (the length is maxLength's, in characters; std::regex counts bytes).
    const std::regex pattern(at("/$defs/name/pattern").get<std::string>());
    for (const std::string name : {"x", "ж", "a b", "jaw_open", "", " x", "x ", " ", "a\tb", "a\nb",
                                   "a\x7f", "\x01", "a  b"})
        EXPECT_EQ(std::regex_search(name, pattern), rules::checkName(name).empty())
            << nlohmann::json(name).dump();
}

}  // namespace
}  // namespace articula
