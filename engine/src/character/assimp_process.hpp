#pragma once
// The Assimp reader as a child process (articula/character/assimp_mesh.hpp says why): finding
// the program, running it on one file, collecting what it writes, and turning its death,
// failure or silence into an error naming the file.
#include <chrono>
#include <functional>
#include <string>

namespace articula::character {

// The articula-assimp-reader to run ($ARTICULA_ASSIMP_READER, beside the executable,
// ../libexec/articula/ from it, the build tree's), or "" with `looked` saying where it looked.
std::string findAssimpReader(std::string& looked);

// Runs `reader path` (stdin /dev/null, stdout a pipe, stderr inherited, no other descriptor,
// default signal dispositions) and returns all it wrote, at most kMaxAssimpReplyBytes, once
// it has exited 0. Throws CharacterError "<path>: ..." when it cannot start, dies of a
// signal, exits non-zero, writes more than that or runs longer than `timeout` (it is then
// killed). `keepGoing` (may be empty) is asked every 100 ms: false kills the child and throws
// AssimpReadCancelled. Its pid is always waited for: no zombie is left, whatever happens.
std::string runAssimpReader(const std::string& path, const std::string& reader,
                            std::chrono::milliseconds timeout,
                            const std::function<bool()>& keepGoing);

}  // namespace articula::character
