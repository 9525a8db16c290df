#pragma once
// Pose library files: JSON load with strict validation, deterministic save, the starter
// library and where the shipped libraries live. The format is documented in poses/FORMAT.md
// (JSON Schema: poses/schema.json).
//
// Load never throws for bad input and never stops at the first problem: every issue names
// the file, the JSON pointer and what is wrong, e.g.
//   ru.json: /muscles/3/sigma: must be > 0, got -1
//   ru.json:12:5: syntax error: unexpected number literal; expected ':'
//   ru.json: warning: /poses/31/muscles: ignored: the pose keeps the previous shape
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "articula/head/pose_library.hpp"

namespace articula {

// Files larger than this are refused before parsing.
inline constexpr std::size_t kMaxLibraryFileBytes = 64u * 1024u * 1024u;
// Validation stops collecting after this many issues (and says so).
inline constexpr std::size_t kMaxLibraryIssues = 200;

struct LibraryIssue {
    std::string pointer;   // JSON pointer ("/muscles/3/sigma"); "" for the whole document
    std::string message;   // what is wrong, e.g. "must be > 0, got -1"
    bool warning = false;  // warnings do not make the library invalid
    int line = 0;          // 1-based line:column (code points) for syntax errors, else 0
    int column = 0;
};

struct LoadResult {
    std::optional<PoseLibrary> library;  // set when there is no error (warnings allowed)
    std::vector<LibraryIssue> issues;    // errors and warnings in document order
    std::string file;                    // the name issues are reported under

    bool ok() const;  // library is set and no issue is an error
    // One line per issue, each ending in "\n":
    //   "<file>: <pointer>: <message>", "<file>:<line>:<column>: <message>",
    //   "<file>: <message>" (no pointer), warnings as "<file>: warning: <pointer>: ...".
    std::string formatted() const;
};

// Parses and validates a library held in memory; displayName is what issues are reported
// under (a file name). Checks: JSON syntax, types, unknown fields (errors), every bound of
// library_rules.hpp (orders, net size, r and beta, names, times, amplitudes, sigma, centres
// and masks inside the grid, dominance, counts: the commands' rules too), unique pose keys
// and muscle names, references (pose -> muscle, mirror -> twin, alias -> pose, fallback
// pose), the `rest` pose, the required landmarks and the format version (newer than
// kLibraryFormatVersion is refused).
LoadResult parseLibrary(std::string_view json, const std::string& displayName);

// Reads and parses the file at `path` (reported under `path` as given). A missing or
// unreadable file, a directory, or a file over kMaxLibraryFileBytes gives one issue.
LoadResult loadLibrary(const std::string& path);

// The file's bytes, read once (so a FIFO or /dev/stdin works) and at most
// kMaxLibraryFileBytes + 1 of them; false with `failure` holding loadLibrary's issue (cannot
// open, a directory, too big, cannot read) when it cannot be read. loadLibrary(path) is
// readLibraryFile followed by parseLibrary(text, path).
bool readLibraryFile(const std::string& path, std::string& text, LoadResult& failure);

// The library as JSON text, deterministic: fixed key order, 2-space indentation, numbers
// with up to 9 significant digits (shortest form, "0.2", "-1.5e-05", integers without a
// point), -0 written as 0, UTF-8 kept unescaped. One muscle per line, one pose per block
// with one line per muscle entry, one net row per line. Optional fields are written only
// when set. A library written once reads back to a library that writes identical bytes.
// Throws std::invalid_argument naming the JSON pointer of a non-finite number or of a
// string that is not valid UTF-8 (they could not be read back).
std::string serializeLibrary(const PoseLibrary& library);

// serializeLibrary written with writeFileAtomically (atomic_file.hpp); throws its errors.
void saveLibrary(const PoseLibrary& library, const std::string& path);

// A new library for the editor's "New": the default head (makeDefaultHead()), no muscles,
// one `rest` pose, language "", default duration 0.2 s.
PoseLibrary makeStarterLibrary();

// The directory of the shipped pose libraries: $ARTICULA_DATA_DIR/poses when that variable
// is set and non-empty, else the source tree's poses/ baked in at build time.
std::string shippedPosesDir();
// shippedPosesDir() + "/ru.json".
std::string defaultLibraryPath();

}  // namespace articula
