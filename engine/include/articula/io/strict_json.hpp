#pragma once
// Strict, bounded JSON parsing for files users hand us (pose libraries and friends).
//
// Over nlohmann's parser it adds: line:column (code points) for syntax errors, numbers that
// overflow a double (1e999) refused, duplicate object keys reported (JSON leaves them
// undefined), and limits on nesting depth, container size and total values so that no input
// can exhaust the stack or memory. Object members keep their order in the file.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace articula {

using OrderedJson = nlohmann::ordered_json;

struct JsonLimits {
    std::size_t maxDepth = 64;               // nested arrays/objects
    std::size_t maxContainerSize = 1000000;  // elements of one array / members of one object
    std::size_t maxValues = 16000000;        // values in the whole document
};

struct JsonProblem {
    std::string message;     // e.g. "syntax error: unexpected end of input; expected ']'"
    std::string pointer;     // JSON pointer of the offending value when known, else ""
    std::size_t line = 0;    // 1-based; 0 when the problem is reported by pointer only
    std::size_t column = 0;  // 1-based, counted in code points
    bool fatal = true;       // false: the document is usable (a duplicate key: last one wins)
};

struct StrictJson {
    OrderedJson value;                  // null after a fatal problem
    std::vector<JsonProblem> problems;  // in document order
    bool ok() const;                    // no fatal problem
};

// Parses one JSON document (UTF-8, an optional leading BOM skipped). Never throws for bad
// input; syntax errors stop at the first one (JSON cannot be resynchronised reliably).
StrictJson parseStrictJson(std::string_view text, const JsonLimits& limits = {});

// A JSON pointer token: "~" -> "~0", "/" -> "~1" (RFC 6901).
std::string jsonPointerEscape(std::string_view token);

}  // namespace articula
