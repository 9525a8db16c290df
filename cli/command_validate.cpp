// articula validate: check pose library files, reporting every problem of every file.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/io/strict_json.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/library/library_io.hpp"
#include "command_registry.hpp"

namespace articula::cli {
namespace {

// poses/schema.json sits next to the libraries it describes, so `articula validate
// poses/*.json` meets it. A file that is not a valid library is skipped as a JSON Schema
// only when it is one: a "$schema" naming json-schema.org and none of a library's top-level
// keys. A broken library with a "$schema" key is still reported as broken.
bool isJsonSchema(const std::string& text) {
    const StrictJson doc = parseStrictJson(text);
    if (!doc.ok() || !doc.value.is_object()) return false;
    for (const char* key :
         {"format_version", "name", "author", "license", "language", "alphabet", "default_duration",
          "pauses", "unknown", "fallback_pose", "aliases", "head", "muscles", "poses"})
        if (doc.value.contains(key)) return false;
    const auto it = doc.value.find("$schema");
    return it != doc.value.end() && it->is_string() &&
           it->get<std::string>().find("json-schema.org") != std::string::npos;
}

int runValidate(const std::vector<std::string>& files) {
    int status = 0;
    for (const std::string& file : files) {
        // Read once: a FIFO or /dev/stdin cannot be read twice. The verdict is loadLibrary's,
        // the one every other command gets.
        std::string text;
        LoadResult r;
        const bool read = readLibraryFile(file, text, r);
        if (read && character::isCharacterText(text)) {
            // A character file: its library by the library's rules, and the rest of it.
            try {
                const auto c = character::parseCharacterFile(text, file);
                std::printf("%s: ok (character; %zu poses, %zu muscles)\n", file.c_str(),
                            c.library.poses.size(), c.library.muscles.size());
            } catch (const character::CharacterError& e) {
                std::fprintf(stderr, "%s\n", printable(e.what(), Newlines::Keep).c_str());
                status = 1;
            }
            continue;
        }
        if (read) r = parseLibrary(text, file);
        if (!r.ok() && isJsonSchema(text)) {
            std::printf("%s: skipped (a JSON Schema, not a pose library)\n", file.c_str());
            continue;
        }
        std::fputs(r.formatted().c_str(), stderr);  // errors, and warnings of valid files
        if (r.ok()) {
            std::printf("%s: ok (%zu poses, %zu muscles)\n", file.c_str(), r.library->poses.size(),
                        r.library->muscles.size());
        } else {
            status = 1;
        }
    }
    std::fflush(stdout);
    return status;
}

const bool registered = registerCommand(
    "validate", "Check pose library files (exit 0 all valid, 1 any invalid)", [](CLI::App& sub) {
        auto files = std::make_shared<std::vector<std::string>>();
        sub.add_option("FILE", *files, "pose library JSON files (/dev/stdin reads the input)")
            ->required();
        sub.footer(
            "Every problem is reported on stderr as FILE: /json/pointer: message (or "
            "FILE:line:column for syntax errors); valid files print FILE: ok on stdout. The "
            "verdict is the one `say`, `render` and `mesh` give the same file. A JSON Schema "
            "file (poses/schema.json: a \"$schema\" and no library keys) is skipped, so "
            "`articula validate poses/*.json` checks the libraries.");
        return [files] { return runValidate(*files); };
    });

}  // namespace
}  // namespace articula::cli
