#include "head_source.hpp"

#include <cstdio>
#include <stdexcept>

#include "articula/render/image.hpp"

namespace articula::cli {

void addHeadSourceOptions(CLI::App& sub, HeadSourceOptions& o) {
    (void)o;
    (void)sub;
}

LoadedHead loadHead(const HeadSourceOptions& o) {
    (void)o;
    LoadedHead h{makeDefaultHead(), {}};
    h.net = toCartesian(h.model.rest);
    return h;
}

void writeOutput(const std::string& path, const std::string& bytes) {
    if (path == "-") {
        std::fwrite(bytes.data(), 1, bytes.size(), stdout);
        std::fflush(stdout);
        return;
    }
    std::FILE* f = std::fopen((path + ".tmp").c_str(), "wb");
    if (!f) throw std::runtime_error(path + ": cannot write");
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
    std::rename((path + ".tmp").c_str(), path.c_str());
}

}  // namespace articula::cli
