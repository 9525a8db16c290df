// articula validate: check pose library files, reporting every problem of every file.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "articula/library_io.hpp"
#include "command_registry.hpp"

namespace articula::cli {
namespace {

int runValidate(const std::vector<std::string>& files) {
    int status = 0;
    for (const std::string& file : files) {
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
            "FILE:line:column for syntax errors); valid files print FILE: ok on stdout.");
        return [files] { return runValidate(*files); };
    });

}  // namespace
}  // namespace articula::cli
