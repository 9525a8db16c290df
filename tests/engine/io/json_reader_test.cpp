// The typed, located JSON reader (json_reader.hpp) on its own: each accessor's message and
// pointer, unknown fields with suggestions, the problem cap, and the strict parser's
// duplicate keys (the last value is kept).
#include "articula/io/json_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace articula {
namespace {

OrderedJson parse(const std::string& text) {
    StrictJson doc = parseStrictJson(text);
    EXPECT_TRUE(doc.ok());
    return doc.value;
}

std::vector<std::string> messages(const JsonReader& r) {
    std::vector<std::string> out;
    for (const JsonProblem& p : r.problems())
        out.push_back((p.fatal ? "" : "warning: ") + p.pointer + ": " + p.message);
    return out;
}

TEST(JsonReader, TypedAccessorsReportWhereAndWhat) {
    const OrderedJson doc = parse(R"({"n": "five", "i": 2.5, "k": 9, "s": 3, "b": "yes",
        "p": 0, "t": [1, 2, 3], "ok": 4})");
    JsonReader r;
    JsonFields f;
    ASSERT_TRUE(r.object(doc, "", {"n", "i", "k", "s", "b", "p", "t", "ok", "gone"}, f));
    double d = -1;
    long long i = -1;
    int k = -1;
    std::string s = "unchanged";
    bool b = false;
    EXPECT_FALSE(r.number(*f.get("n"), "/n", d));
    EXPECT_FALSE(r.integer(*f.get("i"), "/i", i));
    EXPECT_FALSE(r.integerIn(*f.get("k"), "/k", 1, 8, k));
    EXPECT_FALSE(r.string(*f.get("s"), "/s", s));
    EXPECT_FALSE(r.boolean(*f.get("b"), "/b", b));
    EXPECT_FALSE(r.positive(*f.get("p"), "/p", d));
    EXPECT_FALSE(r.tuple(*f.get("t"), "/t", 2, "[x, y]"));
    EXPECT_EQ(r.required(f, "gone", "/inner"), nullptr);
    // A failed read leaves the destination as it was.
    EXPECT_EQ(d, -1);
    EXPECT_EQ(k, -1);
    EXPECT_EQ(s, "unchanged");
    int ok = 0;
    EXPECT_TRUE(r.integerIn(*f.get("ok"), "/ok", 1, 8, ok));
    EXPECT_EQ(ok, 4);
    const std::vector<std::string> expected = {
        "/n: must be a number, got \"five\"",
        "/i: must be an integer, got 2.5",
        "/k: must be in 1..8, got 9",
        "/s: must be a string, got 3",
        "/b: must be true or false, got \"yes\"",
        "/p: must be > 0, got 0",
        "/t: must be [x, y], got an array of 3",
        "/inner/gone: required field is missing",
    };
    EXPECT_EQ(messages(r), expected);
    EXPECT_TRUE(r.failed());
}

TEST(JsonReader, UnknownFieldsAreErrorsWithASuggestionOrIgnored) {
    const OrderedJson doc = parse(R"({"sigmma": 1, "a/b": 2})");
    JsonReader strict;
    JsonFields f;
    strict.object(doc, "/m", {"sigma", "name"}, f);
    const std::vector<std::string> expected = {
        "/m/sigmma: unknown field \"sigmma\" (did you mean \"sigma\"?)",
        "/m/a~1b: unknown field \"a/b\"",  // the pointer is escaped, the message is not
    };
    EXPECT_EQ(messages(strict), expected);

    JsonReader lenient;
    JsonFields g;
    EXPECT_TRUE(lenient.object(doc, "", {"sigma"}, g, JsonReader::Unknown::Ignore));
    EXPECT_TRUE(lenient.problems().empty());
    EXPECT_FALSE(lenient.failed());
}

TEST(JsonReader, RulesAndNumbersAsMessagesShowThem) {
    JsonReader r;
    const auto atMostTwo = [](double x) {
        return x <= 2 ? std::string() : "must be at most 2, got " + jsonNumberText(x);
    };
    double x = 0;
    EXPECT_TRUE(r.numberBy(parse("1.5"), "/x", atMostTwo, x));
    EXPECT_EQ(x, 1.5);
    EXPECT_FALSE(r.numberBy(parse("2.5"), "/x", atMostTwo, x));
    EXPECT_EQ(x, 1.5);
    EXPECT_EQ(messages(r), std::vector<std::string>{"/x: must be at most 2, got 2.5"});
    EXPECT_EQ(jsonNumberText(0.1 + 0.2), "0.3");  // 9 significant digits, shortest form
    EXPECT_EQ(jsonNumberText(-1.5e-5), "-1.5e-05");
    EXPECT_EQ(describeJson(parse("\"" + std::string(50, 'x') + "\"")),
              "\"" + std::string(40, 'x') + "...\"");
    // A cut never splits a UTF-8 sequence ("ж" is two bytes).
    EXPECT_EQ(shortenForMessage("aжж", 2), "a...");
}

TEST(JsonReader, ProblemsStopAtTheCapAndSaySo) {
    JsonReader r(3);
    for (int k = 0; k < 5; ++k) r.error("/" + std::to_string(k), "bad");
    EXPECT_EQ(r.problems().size(), 4u);
    EXPECT_EQ(r.problems().back().message, "too many problems; stopped reporting after 3");
    EXPECT_FALSE(r.reporting());
    EXPECT_TRUE(r.failed());
}

TEST(StrictJson, ADuplicateKeyKeepsTheLastValue) {
    const StrictJson doc = parseStrictJson(R"({"a": 1, "b": {"c": 1, "c": [2]}, "a": 3})");
    ASSERT_TRUE(doc.ok());
    ASSERT_EQ(doc.problems.size(), 2u);
    EXPECT_EQ(doc.problems[0].pointer, "/b/c");
    EXPECT_EQ(doc.problems[1].message, "duplicate key \"a\" (the last one is used)");
    EXPECT_FALSE(doc.problems[1].fatal);
    EXPECT_EQ(doc.value.size(), 2u);  // one member per name
    EXPECT_EQ(doc.value.dump(), R"({"a":3,"b":{"c":[2]}})");
}

// nlohmann's lexer ends the input at a NUL byte: "{...}\0garbage" parsed as "{...}" and a
// library with garbage after a NUL passed every command. A NUL is a syntax error, located.
TEST(StrictJson, ANulByteIsASyntaxErrorAtItsPlace) {
    const std::string text = std::string("{\"a\": \"\u0436\u0436\",\n \"b\": 1}\0garbage", 30);
    ASSERT_EQ(text.size(), 30u);
    const StrictJson doc = parseStrictJson(text);
    EXPECT_FALSE(doc.ok());
    ASSERT_EQ(doc.problems.size(), 1u);
    EXPECT_EQ(doc.problems[0].message, "syntax error: a NUL byte (JSON text cannot contain one)");
    EXPECT_EQ(doc.problems[0].line, 2u);
    EXPECT_EQ(doc.problems[0].column, 9u);
    EXPECT_TRUE(doc.value.is_null());
    const StrictJson inString = parseStrictJson(std::string("[\"a\0b\"]", 7));
    EXPECT_FALSE(inString.ok());
    EXPECT_EQ(inString.problems.at(0).column, 4u);
}

}  // namespace
}  // namespace articula
