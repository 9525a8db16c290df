#pragma once
// What head a command draws: the default head, or a library's head in one of its poses.
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "articula/head/head_model.hpp"
#include "articula/head/pose_library.hpp"
#include "articula/render/image.hpp"

namespace articula::cli {

struct HeadSourceOptions {
    std::string library;  // empty: the engine's default head
    std::string pose;     // empty: rest
};

struct LoadedHead {
    HeadModel model;
    std::vector<glm::dvec3> net;  // deformed by the pose, x y z
};

void addHeadSourceOptions(CLI::App& sub, HeadSourceOptions& options);
// Throws std::runtime_error with the library's validation messages or "no pose KEY".
LoadedHead loadHead(const HeadSourceOptions& options);

// A library that does not load: what() is "invalid pose library" and the messages;
// messages() the validation messages alone (file, JSON pointer, what is wrong), one a line.
class LibraryLoadFailure : public std::runtime_error {
  public:
    explicit LibraryLoadFailure(const std::string& messages)
        : std::runtime_error("invalid pose library\n" + messages), messages_(messages) {}
    const std::string& messages() const { return messages_; }

  private:
    std::string messages_;
};

// Loads a library, printing its warnings to stderr; throws LibraryLoadFailure on errors.
PoseLibrary loadLibraryOrThrow(const std::string& path);

// Writes bytes to a file atomically (writeFileAtomically: devices and FIFOs directly), or to
// stdout for "-". Throws std::runtime_error "cannot write <path>: <why>".
void writeOutput(const std::string& path, const std::string& bytes);

// A still image as PNG through writeOutput (so -o - is stdout).
void writePngOutput(const std::string& path, const render::Image& image);

}  // namespace articula::cli
