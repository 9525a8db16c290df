// What can be checked without Assimp is checked here, in-process, where it can be said at its
// line (OBJ) or record (FBX); then Assimp reads the file in its own process
// (assimp_process.hpp) and every number it sends back is checked (assimp_reply.hpp).
#include "articula/character/assimp_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <utility>
#include <vector>

#include "assimp_process.hpp"

namespace articula::character {
namespace {

bool hasExtension(const std::string& path, const char* wanted) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == wanted;
}

// An OBJ's vertices and faces checked line by line before Assimp reads it, so what is wrong
// is said at its line and column: Assimp says only "vertex index out of range", or drops a
// NaN into a vertex it has renumbered. Positions must be finite floats; a face's vertex
// indices (1-based, negative counting back from the last vertex so far) must name a vertex
// of the file; at least one face must have three vertices.
void checkObj(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CharacterError(path + ": cannot read");
    std::string line;
    std::size_t vertices = 0;
    while (std::getline(in, line))
        if (line.size() > 1 && line[0] == 'v' && (line[1] == ' ' || line[1] == '\t')) ++vertices;
    in.clear();
    in.seekg(0);
    std::size_t number = 0, seen = 0, faces = 0;
    const auto where = [&](std::size_t column) {
        return path + ":" + std::to_string(number) + ":" + std::to_string(column) + ": ";
    };
    while (std::getline(in, line)) {
        ++number;
        if (line.size() < 2 || (line[1] != ' ' && line[1] != '\t')) continue;
        if (line[0] == 'v') {
            ++seen;
            const char* at = line.c_str() + 1;
            for (int c = 0; c < 3; ++c) {
                while (*at == ' ' || *at == '\t') ++at;
                const std::size_t column = std::size_t(at - line.c_str()) + 1;
                char* end = nullptr;
                const double x = std::strtod(at, &end);
                if (end == at)
                    throw CharacterError(where(column) + "vertex " + std::to_string(seen) +
                                         " has fewer than 3 coordinates");
                if (!std::isfinite(x) || !std::isfinite(float(x)))
                    throw CharacterError(where(column) + "vertex " + std::to_string(seen) +
                                         " is not a finite position");
                at = end;
            }
        } else if (line[0] == 'f') {
            std::size_t corners = 0;
            const char* at = line.c_str() + 1;
            for (;;) {
                while (*at == ' ' || *at == '\t' || *at == '\r') ++at;
                if (*at == '\0' || *at == '#') break;
                const std::size_t column = std::size_t(at - line.c_str()) + 1;
                char* end = nullptr;
                const long long k = std::strtoll(at, &end, 10);
                if (end == at)
                    throw CharacterError(where(column) + "a face's vertex is not a number");
                const long long resolved = k < 0 ? static_cast<long long>(seen) + k + 1 : k;
                if (k == 0 || resolved < 1 || resolved > static_cast<long long>(vertices))
                    throw CharacterError(where(column) + "a face names vertex " +
                                         std::to_string(k) + " of " + std::to_string(vertices));
                ++corners;
                at = end;
                while (*at && *at != ' ' && *at != '\t' && *at != '\r') ++at;  // /vt/vn
            }
            if (corners >= 3) ++faces;
        }
    }
    if (faces == 0)
        throw CharacterError(path + ": no triangles: no face (f line) of three or more vertices");
}

// An FBX's object connections (child -> parent) must not form a cycle: Assimp 5.2.5 follows
// them recursively while it builds the node tree and never returns from a cycle (a stack
// overflow, found by fuzz/fuzz_assimp.cpp). Both ASCII ("C: "OO",1,2", FBX 6's
// "Connect: "OO", "Model::a", "Model::b"") and binary files (the top-level Connections
// record's C records) are read; what cannot be read is left to Assimp, which says why.
using Connections = std::vector<std::pair<std::string, std::string>>;

void asciiFbxConnections(const std::string& text, Connections& out) {
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t end = text.find('\n', at);
        if (end == std::string::npos) end = text.size();
        std::size_t b = at;
        while (b < end && (text[b] == ' ' || text[b] == '\t')) ++b;
        const bool c = text.compare(b, 2, "C:") == 0, connect = text.compare(b, 8, "Connect:") == 0;
        if (c || connect) {
            std::vector<std::string> fields;
            std::string field;
            for (std::size_t k = b + (c ? 2 : 8); k < end; ++k) {
                if (text[k] == ',') {
                    fields.push_back(field);
                    field.clear();
                } else if (text[k] != '"' && text[k] != ' ' && text[k] != '\t' && text[k] != '\r')
                    field += text[k];
            }
            fields.push_back(field);
            if (fields.size() >= 3) out.emplace_back(fields[1], fields[2]);
        }
        at = end + 1;
    }
}

// Binary FBX: records of (end offset, property count, property bytes, name), 32-bit fields
// before version 7500 and 64-bit from it, nested records until a null record.
void binaryFbxConnections(const std::string& d, Connections& out) {
    if (d.size() < 27) return;
    std::uint32_t version = 0;
    std::memcpy(&version, d.data() + 23, 4);
    const bool wide = version >= 7500;
    const std::size_t head = wide ? 25 : 13;
    const auto word = [&](std::size_t at) -> std::uint64_t {
        if (wide) {
            std::uint64_t v = 0;
            std::memcpy(&v, d.data() + at, 8);
            return v;
        }
        std::uint32_t v = 0;
        std::memcpy(&v, d.data() + at, 4);
        return v;
    };
    // One record at `at` (inside [at, limit)): its name, its properties' span, its end.
    struct Record {
        std::string name;
        std::size_t properties = 0, propertyCount = 0, children = 0, end = 0;
    };
    const auto record = [&](std::size_t at, std::size_t limit, Record& r) {
        if (at + head > limit) return false;
        const std::uint64_t end = word(at), count = word(at + (wide ? 8 : 4)),
                            bytes = word(at + (wide ? 16 : 8));
        const std::size_t nameLength = std::uint8_t(d[at + head - 1]);
        if (end == 0) return false;  // the null record that closes a list
        if (end <= at || end > limit || at + head + nameLength > end ||
            bytes > end - (at + head + nameLength))
            return false;
        r.name = d.substr(at + head, nameLength);
        r.properties = at + head + nameLength;
        r.propertyCount = std::size_t(count);
        r.children = r.properties + std::size_t(bytes);
        r.end = std::size_t(end);
        return true;
    };
    // The first properties of a C record: a string, then two ids (64-bit 'L' or strings).
    const auto ids = [&](const Record& r, std::string& a, std::string& b) {
        std::size_t at = r.properties;
        std::vector<std::string> values;
        for (std::size_t k = 0; k < r.propertyCount && k < 3 && at < r.children; ++k) {
            const char type = d[at++];
            if (type == 'L' && at + 8 <= r.children) {
                std::int64_t v = 0;
                std::memcpy(&v, d.data() + at, 8);
                values.push_back(std::to_string(v));
                at += 8;
            } else if ((type == 'S' || type == 'R') && at + 4 <= r.children) {
                std::uint32_t n = 0;
                std::memcpy(&n, d.data() + at, 4);
                if (n > r.children - at - 4) return false;
                values.push_back(d.substr(at + 4, n));
                at += 4 + n;
            } else if (type == 'I' && at + 4 <= r.children) {
                std::int32_t v = 0;
                std::memcpy(&v, d.data() + at, 4);
                values.push_back(std::to_string(v));
                at += 4;
            } else
                return false;
        }
        if (values.size() < 3) return false;
        a = values[1];
        b = values[2];
        return true;
    };
    std::size_t at = 27;
    Record top;
    while (record(at, d.size(), top)) {
        if (top.name == "Connections") {
            std::size_t child = top.children;
            Record c;
            while (record(child, top.end, c)) {
                std::string a, b;
                if (c.name == "C" && ids(c, a, b)) out.emplace_back(a, b);
                child = c.end;
            }
        }
        at = top.end;
    }
}

void checkFbx(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CharacterError(path + ": cannot read");
    const std::string d((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    Connections links;
    if (d.compare(0, 18, "Kaydara FBX Binary") == 0)
        binaryFbxConnections(d, links);
    else
        asciiFbxConnections(d, links);
    // Depth-first over child -> parent: a link back to an object on the current path is a cycle.
    std::map<std::string, std::vector<std::string>> parents;
    for (const auto& [child, parent] : links)
        if (parent != "0" && !parent.empty()) parents[child].push_back(parent);
    std::map<std::string, int> state;  // 1 on the path, 2 done
    for (const auto& [start, unused] : parents) {
        if (state[start] != 0) continue;
        std::vector<std::pair<std::string, std::size_t>> stack{{start, 0}};
        state[start] = 1;
        while (!stack.empty()) {
            auto& [node, next] = stack.back();
            const auto found = parents.find(node);
            if (found == parents.end() || next >= found->second.size()) {
                state[node] = 2;
                stack.pop_back();
                continue;
            }
            const std::string parent = found->second[next++];
            if (state[parent] == 1)
                throw CharacterError(path + ": Connections: object " + parent +
                                     " is connected to itself through its children (a cycle "
                                     "of connections: not a scene)");
            if (state[parent] == 0) {
                state[parent] = 1;
                stack.emplace_back(parent, 0);
            }
        }
    }
}

}  // namespace

bool isAssimpMeshPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    return ext == ".obj" || ext == ".fbx" || ext == ".dae";
}

std::chrono::milliseconds assimpReadTimeout(std::uintmax_t fileBytes) {
    return std::chrono::seconds(60) + std::chrono::seconds(fileBytes / (1024 * 1024));
}

CharacterMesh readAssimpMesh(const std::string& path, const AssimpReadOptions& options) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        throw CharacterError(path + ": no such file (or not a regular file)");
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) throw CharacterError(path + ": cannot read: " + ec.message());
    if (bytes > kMaxMeshFileBytes)
        throw CharacterError(path + ": " + std::to_string(bytes) + " bytes: larger than the " +
                             std::to_string(kMaxMeshFileBytes) + " a mesh may have");
    if (hasExtension(path, ".obj")) checkObj(path);
    if (hasExtension(path, ".fbx")) checkFbx(path);
    std::string reader = options.reader;
    if (reader.empty()) {
        std::string looked;
        reader = findAssimpReader(looked);
        if (reader.empty())
            throw CharacterError(path +
                                 ": cannot read it: articula-assimp-reader is not "
                                 "installed (looked in: " +
                                 looked + "; or set ARTICULA_ASSIMP_READER)");
    }
    const std::chrono::milliseconds timeout =
        options.timeout.count() > 0 ? options.timeout : assimpReadTimeout(bytes);
    return decodeAssimpReply(runAssimpReader(path, reader, timeout, options.keepGoing), path);
}

}  // namespace articula::character
