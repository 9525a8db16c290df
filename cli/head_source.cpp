#include "head_source.hpp"

#include <cstdio>
#include <stdexcept>

#include "articula/character/character.hpp"
#include "articula/head/muscle_field.hpp"
#include "articula/io/atomic_file.hpp"
#include "articula/library/library_io.hpp"

namespace articula::cli {

void addHeadSourceOptions(CLI::App& sub, HeadSourceOptions& o) {
    sub.add_option("--library", o.library,
                   "pose library (JSON) whose head to use; default: the engine's default head");
    sub.add_option("--pose", o.pose, "pose key to show (needs --library); default: rest");
}

PoseLibrary loadLibraryOrThrow(const std::string& path) {
    // A character file (docs/CHARACTER.md) stands for its library: the head fitted to the
    // character, in the library's own units.
    if (character::isCharacterFile(path)) {
        try {
            return character::readCharacterFile(path).library;
        } catch (const character::CharacterError& e) {
            throw LibraryLoadFailure(e.what());
        }
    }
    LoadResult r = loadLibrary(path);
    if (!r.ok()) {
        std::string text = r.formatted();
        if (!text.empty() && text.back() == '\n') text.pop_back();
        throw LibraryLoadFailure(text);
    }
    // Warnings are printed but do not stop the command.
    for (const auto& issue : r.issues)
        if (issue.warning) {
            std::fputs(r.formatted().c_str(), stderr);
            break;
        }
    return std::move(*r.library);
}

LoadedHead loadHead(const HeadSourceOptions& o) {
    if (o.library.empty()) {
        if (!o.pose.empty()) throw std::runtime_error("--pose " + o.pose + " needs --library FILE");
        LoadedHead h{makeDefaultHead(), {}};
        h.net = toCartesian(h.model.rest);
        return h;
    }
    const PoseLibrary library = loadLibraryOrThrow(o.library);
    const std::string key = o.pose.empty() ? kRestPoseKey : o.pose;
    const Pose* pose = library.findPose(key);
    if (!pose) {
        const auto alias = library.aliases.find(key);
        if (alias != library.aliases.end()) pose = library.findPose(alias->second);
    }
    if (!pose) throw std::runtime_error(o.library + ": no pose '" + key + "'");
    return {library.head, deformedNet(library, *pose)};
}

void writeOutput(const std::string& path, const std::string& bytes) {
    if (path == "-") {
        if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size() ||
            std::fflush(stdout) != 0)
            throw std::runtime_error("cannot write to standard output");
        return;
    }
    writeFileAtomically(path, bytes);
}

void writePngOutput(const std::string& path, const render::Image& image) {
    const std::vector<std::uint8_t> png = render::encodePng(image);
    writeOutput(path, std::string(png.begin(), png.end()));
}

}  // namespace articula::cli
