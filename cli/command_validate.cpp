// articula validate: check pose library files, reporting every problem of every file.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "articula/io/strict_json.hpp"
#include "articula/library/library_io.hpp"
#include "command_registry.hpp"

namespace articula::cli {
namespace {

// poses/schema.json sits next to the libraries it describes, so `articula validate
// poses/*.json` meets it: a JSON Schema document (a "$schema" naming json-schema.org and no
// "format_version") is reported as skipped rather than as a broken library.
bool isJsonSchema(const std::string& file) {
    std::FILE* fp = std::fopen(file.c_str(), "rb");
    if (fp == nullptr) return false;
    std::string text;
    char buf[65536];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, fp)) > 0 && text.size() <= kMaxLibraryFileBytes)
        text.append(buf, n);
    std::fclose(fp);
    if (text.size() > kMaxLibraryFileBytes) return false;
    const StrictJson doc = parseStrictJson(text);
    if (!doc.ok() || !doc.value.is_object() || doc.value.contains("format_version")) return false;
    const auto it = doc.value.find("$schema");
    return it != doc.value.end() && it->is_string() &&
           it->get<std::string>().find("json-schema.org") != std::string::npos;
}

int runValidate(const std::vector<std::string>& files) {
    int status = 0;
    for (const std::string& file : files) {
        if (isJsonSchema(file)) {
            std::printf("%s: skipped (a JSON Schema, not a pose library)\n", file.c_str());
            continue;
        }
        const LoadResult r = loadLibrary(file);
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
        sub.add_option("FILE", *files, "pose library JSON files")->required();
        sub.footer(
            "Every problem is reported on stderr as FILE: /json/pointer: message (or "
            "FILE:line:column for syntax errors); valid files print FILE: ok on stdout. A JSON "
            "Schema file (poses/schema.json) is skipped, so `articula validate poses/*.json` "
            "checks the libraries.");
        return [files] { return runValidate(*files); };
    });

}  // namespace
}  // namespace articula::cli
