#include "audio_file_riff.hpp"

#include <algorithm>
#include <cstdint>
#include <string_view>

namespace articula::detail {
namespace {

struct Chunk {
    std::string id;
    std::uint64_t size = 0;
};

bool readChunk(std::istream& in, std::uint64_t at, bool bigEndian, Chunk& out) {
    char b[8];
    in.clear();
    in.seekg(static_cast<std::streamoff>(at));
    if (!in.read(b, 8)) return false;
    out.id.assign(b, 4);
    out.size = 0;
    for (int k = 0; k < 4; ++k) {
        const auto byte = static_cast<std::uint64_t>(static_cast<unsigned char>(b[4 + k]));
        out.size |= byte << (8 * (bigEndian ? 3 - k : k));
    }
    return true;
}

std::string printableId(const std::string& id) {
    std::string s;
    for (char c : id) s += (c >= 0x20 && c < 0x7f) ? c : '?';
    return s;
}

}  // namespace

std::string riffLayoutProblem(std::istream& in) {
    char head[12];
    in.seekg(0, std::ios::end);
    const auto end = static_cast<std::uint64_t>(std::max<std::streamoff>(0, in.tellg()));
    in.seekg(0);
    if (!in.read(head, 12)) return "";
    const std::string_view riff(head, 4), wave(head + 8, 4);
    if ((riff != "RIFF" && riff != "RIFX" && riff != "RF64") || wave != "WAVE") return "";
    const bool bigEndian = riff == "RIFX";
    Chunk c;
    for (std::uint64_t at = 12; at + 8 <= end && readChunk(in, at, bigEndian, c);) {
        if (c.id == "data") return "";
        const std::uint64_t body = at + 8, padded = c.size + (c.size & 1);
        if (body + c.size > end)
            return "chunk \"" + printableId(c.id) + "\" at byte " + std::to_string(at) +
                   " runs past the end of the file (" + std::to_string(c.size) + " bytes)";
        if (c.id == "LIST") {
            Chunk sub;
            for (std::uint64_t s = body + 4; s + 8 <= body + c.size;
                 s += 8 + sub.size + (sub.size & 1)) {
                if (!readChunk(in, s, bigEndian, sub)) break;
                if (s + 8 + sub.size > body + c.size)
                    return "chunk \"LIST\" at byte " + std::to_string(at) + ": its sub-chunk \"" +
                           printableId(sub.id) + "\" at byte " + std::to_string(s) +
                           " runs past the end of the LIST (" + std::to_string(sub.size) +
                           " bytes)";
            }
        }
        at = body + padded;
    }
    return "";
}

}  // namespace articula::detail
