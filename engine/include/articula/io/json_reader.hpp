#pragma once
// Typed, located reading of a parsed JSON document (strict_json.hpp). Each accessor checks
// one value and, when it is not what the format wants, records a problem under the value's
// JSON pointer ("/default_duration: must be a number, got \"fast\"") and returns false, so
// one pass over a document reports every problem instead of stopping at the first.
//
//     JsonReader r;
//     JsonFields f;
//     if (r.object(doc, "", {"name", "size"}, f)) {
//         if (auto* v = r.required(f, "name", "")) r.string(*v, "/name", name);
//         if (auto* v = f.get("size")) r.integerIn(*v, "/size", 1, 64, size);
//     }
//     for (const JsonProblem& p : r.problems()) ...   // p.fatal: an error, else a warning
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "articula/io/strict_json.hpp"

namespace articula {

// ---- Message pieces ---------------------------------------------------------------------------

// A number as messages show it: up to 9 significant digits, shortest form ("0.2", "-1e-05").
std::string jsonNumberText(double v);
// "\"s\"".
std::string quoteForMessage(std::string_view s);
// s cut to at most `max` bytes (without splitting a UTF-8 sequence) and "..." appended.
std::string shortenForMessage(std::string_view s, std::size_t max = 40);
// What a value is, for "must be X, got Y": "null", "true", "5", "\"text\"", "an array", ...
std::string describeJson(const OrderedJson& v);
// " (did you mean \"sigma\"?)" when a candidate is within two edits of name, else "".
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);
// base + "/" + the escaped token (or the index).
std::string pointerAt(const std::string& base, std::string_view token);
std::string pointerAt(const std::string& base, std::size_t index);

// ---- The reader -------------------------------------------------------------------------------

// The known members of one JSON object, by name (filled by JsonReader::object).
class JsonFields {
  public:
    const OrderedJson* get(std::string_view name) const;
    void set(std::string_view name, const OrderedJson* v);

  private:
    std::vector<std::pair<std::string_view, const OrderedJson*>> found_;
};

class JsonReader {
  public:
    // After maxProblems problems one more says "too many problems; stopped reporting after N"
    // and the rest are counted (failed()) but not recorded.
    explicit JsonReader(std::size_t maxProblems = 200) : maxProblems_(maxProblems) {}

    // Problems found before reading (the parser's), recorded first and counted against the
    // cap, not as this reader's errors.
    void addParseProblems(const std::vector<JsonProblem>& problems);

    void error(const std::string& pointer, const std::string& message);
    void warn(const std::string& pointer, const std::string& message);
    // Records `problem` as an error unless it is "" (a rule's verdict); true when it is "".
    bool check(const std::string& pointer, const std::string& problem);
    bool failed() const { return errors_ > 0; }  // an error was reported by this reader
    // False once the cap is reached: costly messages need not be built any more.
    bool reporting() const { return problems_.size() < maxProblems_; }
    const std::vector<JsonProblem>& problems() const { return problems_; }

    // What object() does with a member that is not in `known`.
    enum class Unknown {
        Error,  // "unknown field \"sigmma\" (did you mean \"sigma\"?)"
        Ignore  // a newer writer may have added it
    };
    // Checks that v is an object and fills `out` with its known members. Returns false
    // (reported) when v is not an object.
    bool object(const OrderedJson& v, const std::string& pointer,
                std::initializer_list<const char*> known, JsonFields& out,
                Unknown unknown = Unknown::Error);
    // The member, or null with "required field is missing" under pointer/name.
    const OrderedJson* required(const JsonFields& f, const char* name, const std::string& pointer);

    // Each reads v into out when it has the type (and range), else reports and returns false
    // leaving out as it was.
    bool number(const OrderedJson& v, const std::string& pointer, double& out);  // finite
    bool integer(const OrderedJson& v, const std::string& pointer, long long& out);
    bool integerIn(const OrderedJson& v, const std::string& pointer, long long lo, long long hi,
                   int& out);  // "must be in lo..hi, got n"
    bool string(const OrderedJson& v, const std::string& pointer, std::string& out);
    bool boolean(const OrderedJson& v, const std::string& pointer, bool& out);
    bool positive(const OrderedJson& v, const std::string& pointer, double& out);  // > 0
    // An array of exactly n elements; `shape` names it in the message ("[i, j]").
    bool tuple(const OrderedJson& v, const std::string& pointer, std::size_t n, const char* shape);
    // A number that `rule` (double -> "" or a problem) allows.
    template <class Rule>
    bool numberBy(const OrderedJson& v, const std::string& pointer, Rule rule, double& out) {
        double x = 0.0;
        if (!number(v, pointer, x) || !check(pointer, rule(x))) return false;
        out = x;
        return true;
    }

  private:
    void add(const std::string& pointer, const std::string& message, bool warning);

    std::size_t maxProblems_;
    std::vector<JsonProblem> problems_;
    std::size_t errors_ = 0;
};

}  // namespace articula
