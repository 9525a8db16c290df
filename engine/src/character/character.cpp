// The character file: the library is written by the library's own writer and embedded, so a
// character file's "/library" is exactly a library file and validates by the same rules.
#include "articula/character/character.hpp"

#include <array>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "articula/character/gltf_document.hpp"
#include "articula/character/gltf_mesh.hpp"
#include "articula/character/mesh_reader.hpp"
#include "articula/io/atomic_file.hpp"
#include "articula/library/library_io.hpp"

namespace articula::character {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const glm::dvec3& v) {
    return Json::array({v.x, v.y, v.z});
}

struct Reader {
    std::string file;
    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const {
        throw CharacterError(file + ": " + pointer + ": " + what);
    }
    const Json& member(const Json& obj, const std::string& pointer, const char* key) const {
        if (!obj.is_object()) fail(pointer, "must be an object");
        const auto it = obj.find(key);
        if (it == obj.end()) fail(pointer + "/" + key, "missing");
        return *it;
    }
    double number(const Json& obj, const std::string& pointer, const char* key) const {
        const Json& v = member(obj, pointer, key);
        if (!v.is_number() || !std::isfinite(v.get<double>()))
            fail(pointer + "/" + key, "must be a finite number");
        return v.get<double>();
    }
    std::string text(const Json& obj, const std::string& pointer, const char* key) const {
        const Json& v = member(obj, pointer, key);
        if (!v.is_string()) fail(pointer + "/" + key, "must be a string");
        return v.get<std::string>();
    }
    glm::dvec3 point(const Json& v, const std::string& pointer) const {
        if (!v.is_array() || v.size() != 3) fail(pointer, "must be [x, y, z]");
        glm::dvec3 p;
        for (int c = 0; c < 3; ++c) {
            if (!v[c].is_number() || !std::isfinite(v[c].get<double>()))
                fail(pointer + "/" + std::to_string(c), "must be a finite number");
            p[c] = v[c].get<double>();
        }
        return p;
    }
};

// SHA-256 (FIPS 180-4).
class Sha256 {
  public:
    void update(const unsigned char* data, std::size_t n) {
        for (std::size_t k = 0; k < n; ++k) {
            block_[fill_++] = data[k];
            if (fill_ == 64) compress(), fill_ = 0;
        }
        bits_ += 8ull * n;
    }
    std::string hex() {
        const std::uint64_t bits = bits_;
        unsigned char pad = 0x80;
        update(&pad, 1);
        pad = 0;
        while (fill_ != 56) update(&pad, 1);
        for (int k = 7; k >= 0; --k) {
            unsigned char b = static_cast<unsigned char>(bits >> (8 * k));
            update(&b, 1);
        }
        static const char* digits = "0123456789abcdef";
        std::string out;
        for (std::uint32_t w : h_)
            for (int k = 28; k >= 0; k -= 4) out += digits[(w >> k) & 15];
        return out;
    }

  private:
    static std::uint32_t rotr(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }
    void compress() {
        static constexpr std::uint32_t K[64] = {
            0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4,
            0xab1c5ed5, 0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe,
            0x9bdc06a7, 0xc19bf174, 0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f,
            0x4a7484aa, 0x5cb0a9dc, 0x76f988da, 0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7,
            0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967, 0x27b70a85, 0x2e1b2138, 0x4d2c6dfc,
            0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85, 0xa2bfe8a1, 0xa81a664b,
            0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070, 0x19a4c116,
            0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
            0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7,
            0xc67178f2};
        std::uint32_t w[64];
        for (int k = 0; k < 16; ++k)
            w[k] = std::uint32_t(block_[4 * k]) << 24 | std::uint32_t(block_[4 * k + 1]) << 16 |
                   std::uint32_t(block_[4 * k + 2]) << 8 | block_[4 * k + 3];
        for (int k = 16; k < 64; ++k) {
            const std::uint32_t s0 = rotr(w[k - 15], 7) ^ rotr(w[k - 15], 18) ^ (w[k - 15] >> 3);
            const std::uint32_t s1 = rotr(w[k - 2], 17) ^ rotr(w[k - 2], 19) ^ (w[k - 2] >> 10);
            w[k] = w[k - 16] + s0 + w[k - 7] + s1;
        }
        std::uint32_t a = h_[0], b = h_[1], c = h_[2], d = h_[3], e = h_[4], f = h_[5], g = h_[6],
                      h = h_[7];
        for (int k = 0; k < 64; ++k) {
            const std::uint32_t t1 =
                h + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + K[k] + w[k];
            const std::uint32_t t2 =
                (rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c));
            h = g, g = f, f = e, e = d + t1, d = c, c = b, b = a, a = t1 + t2;
        }
        h_[0] += a, h_[1] += b, h_[2] += c, h_[3] += d, h_[4] += e, h_[5] += f, h_[6] += g,
            h_[7] += h;
    }
    std::array<std::uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                       0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
    unsigned char block_[64]{};
    int fill_ = 0;
    std::uint64_t bits_ = 0;
};

}  // namespace

std::string sha256File(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CharacterError(path + ": cannot open");
    Sha256 sha;
    std::array<char, 1 << 16> buffer;
    while (in) {
        in.read(buffer.data(), buffer.size());
        sha.update(reinterpret_cast<const unsigned char*>(buffer.data()), std::size_t(in.gcount()));
    }
    if (in.bad()) throw CharacterError(path + ": cannot read");
    return sha.hex();
}

std::string serializeCharacterFile(const CharacterFile& c) {
    Json doc;
    doc["format"] = kCharacterFormat;
    doc["version"] = kCharacterFormatVersion;
    doc["mesh"] = {{"path", c.meshPath}, {"sha256", c.meshSha256}};
    Json parts = Json::array();
    for (const auto& p : c.parts)
        parts.push_back({{"mesh", p.mesh},
                         {"primitive", p.primitive},
                         {"name", p.name},
                         {"material", p.material},
                         {"role", std::string(partRoleName(p.role))},
                         {"vertices", p.vertices}});
    doc["parts"] = parts;
    Json marks = Json::object();
    for (const auto& [name, p] : namedLandmarks(c.landmarks)) marks[name] = vec(p);
    doc["landmarks"] = marks;
    Json up = Json::array(), down = Json::array();
    for (const auto& p : c.landmarks.seamUpper) up.push_back(vec(p));
    for (const auto& p : c.landmarks.seamLower) down.push_back(vec(p));
    doc["seam"] = {{"upper", up}, {"lower", down}};
    Json rot = Json::array();
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) rot.push_back(c.headToMesh.rotation[col][r]);
    doc["head_to_mesh"] = {{"scale", c.headToMesh.scale},
                           {"rotation", rot},
                           {"translation", vec(c.headToMesh.translation)}};
    doc["fit"] = {{"mean_percent", c.figures.meanPercent},
                  {"p95_percent", c.figures.p95Percent},
                  {"max_percent", c.figures.maxPercent},
                  {"head_height", c.figures.headHeight},
                  {"samples", c.figures.samples}};
    doc["library"] = Json::parse(serializeLibrary(c.library));
    return doc.dump(1) + "\n";
}

void saveCharacterFile(const CharacterFile& c, const std::string& path) {
    writeFileAtomically(path, serializeCharacterFile(c));
}

bool isCharacterFile(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return false;  // a FIFO is read once, by the library reader
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::string head(4096, '\0');
    in.read(head.data(), head.size());
    head.resize(std::size_t(in.gcount()));
    return isCharacterText(head);
}

bool isCharacterText(std::string_view head) {
    head = head.substr(0, 4096);
    const auto brace = head.find_first_not_of(" \t\r\n");
    if (brace == std::string::npos || head[brace] != '{') return false;
    return head.find(std::string("\"format\": \"") + kCharacterFormat + "\"") !=
               std::string::npos ||
           head.find(std::string("\"format\":\"") + kCharacterFormat + "\"") != std::string::npos;
}

CharacterFile readCharacterFile(const std::string& path) {
    const Reader R{path};
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec) throw CharacterError(path + ": cannot read: " + ec.message());
    if (size > kMaxCharacterFileBytes)
        throw CharacterError(path + ": larger than a character file may be");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CharacterError(path + ": cannot open");
    std::stringstream text;
    text << in.rdbuf();
    return parseCharacterFile(text.str(), path);
}

CharacterFile parseCharacterFile(std::string_view text, const std::string& path) {
    const Reader R{path};
    Json doc;
    try {
        doc = Json::parse(text);
    } catch (const Json::parse_error& e) {
        throw CharacterError(path + ": byte " + std::to_string(e.byte) + ": not JSON (" + e.what() +
                             ")");
    }
    CharacterFile c;
    if (!doc.is_object()) R.fail("", "must be a JSON object");
    if (R.text(doc, "", "format") != kCharacterFormat)
        R.fail("/format", std::string("must be \"") + kCharacterFormat + "\"");
    const double version = R.number(doc, "", "version");
    if (version != kCharacterFormatVersion)
        R.fail("/version",
               "version " + std::to_string(int(version)) + " is not known (this articula reads 1)");
    const Json& mesh = R.member(doc, "", "mesh");
    c.meshPath = R.text(mesh, "/mesh", "path");
    c.meshSha256 = R.text(mesh, "/mesh", "sha256");
    if (c.meshSha256.size() != 64 ||
        c.meshSha256.find_first_not_of("0123456789abcdef") != std::string::npos)
        R.fail("/mesh/sha256", "must be 64 lowercase hex digits");
    const Json& parts = R.member(doc, "", "parts");
    if (!parts.is_array()) R.fail("/parts", "must be an array");
    for (std::size_t k = 0; k < parts.size(); ++k) {
        const std::string at = "/parts/" + std::to_string(k);
        PartEntry p;
        p.mesh = int(R.number(parts[k], at, "mesh"));
        p.primitive = int(R.number(parts[k], at, "primitive"));
        p.name = R.text(parts[k], at, "name");
        p.material = R.text(parts[k], at, "material");
        const auto role = parsePartRole(R.text(parts[k], at, "role"));
        if (!role) R.fail(at + "/role", "must be skin, eyes, upper_teeth, lower_teeth or other");
        p.role = *role;
        const double n = R.number(parts[k], at, "vertices");
        if (n < 0 || n > 1e9) R.fail(at + "/vertices", "out of range");
        p.vertices = std::size_t(n);
        c.parts.push_back(p);
    }
    const Json& marks = R.member(doc, "", "landmarks");
    FaceLandmarks& l = c.landmarks;
    const std::array<glm::dvec3*, 11> slots = landmarkPoints(l);
    const auto names = namedLandmarks(l);
    for (std::size_t k = 0; k < names.size(); ++k)
        *slots[k] = R.point(R.member(marks, "/landmarks", names[k].first.c_str()),
                            "/landmarks/" + names[k].first);
    const Json& seam = R.member(doc, "", "seam");
    for (const char* side : {"upper", "lower"}) {
        const Json& s = R.member(seam, "/seam", side);
        if (!s.is_array() || s.size() < 2 || s.size() > 1000)
            R.fail(std::string("/seam/") + side, "must be 2..1000 points");
        auto& out = std::string(side) == "upper" ? l.seamUpper : l.seamLower;
        for (std::size_t k = 0; k < s.size(); ++k)
            out.push_back(R.point(s[k], std::string("/seam/") + side + "/" + std::to_string(k)));
    }
    if (l.seamUpper.size() != l.seamLower.size())
        R.fail("/seam/lower", "must have as many points as /seam/upper");
    const Json& h = R.member(doc, "", "head_to_mesh");
    c.headToMesh.scale = R.number(h, "/head_to_mesh", "scale");
    if (!(c.headToMesh.scale > 0)) R.fail("/head_to_mesh/scale", "must be > 0");
    const Json& rot = R.member(h, "/head_to_mesh", "rotation");
    if (!rot.is_array() || rot.size() != 9)
        R.fail("/head_to_mesh/rotation", "must be 9 numbers (row-major)");
    for (int k = 0; k < 9; ++k) {
        if (!rot[k].is_number())
            R.fail("/head_to_mesh/rotation/" + std::to_string(k), "must be a number");
        c.headToMesh.rotation[k % 3][k / 3] = rot[k].get<double>();
    }
    c.headToMesh.translation =
        R.point(R.member(h, "/head_to_mesh", "translation"), "/head_to_mesh/translation");
    const Json& fit = R.member(doc, "", "fit");
    c.figures.meanPercent = R.number(fit, "/fit", "mean_percent");
    c.figures.p95Percent = R.number(fit, "/fit", "p95_percent");
    c.figures.maxPercent = R.number(fit, "/fit", "max_percent");
    c.figures.headHeight = R.number(fit, "/fit", "head_height");
    c.figures.samples = int(R.number(fit, "/fit", "samples"));
    const Json& lib = R.member(doc, "", "library");
    LoadResult loaded = parseLibrary(lib.dump(), path);
    if (!loaded.ok()) {
        std::string messages;
        for (const auto& issue : loaded.issues)
            if (!issue.warning)
                messages += path + ": /library" + issue.pointer + ": " + issue.message + "\n";
        throw CharacterError(messages.empty() ? path + ": /library: invalid"
                                              : messages.substr(0, messages.size() - 1));
    }
    c.library = std::move(*loaded.library);
    return c;
}

std::string resolvedMeshPath(const CharacterFile& c, const std::string& characterPath) {
    const std::filesystem::path mesh(c.meshPath);
    if (mesh.is_absolute()) return mesh.string();
    return (std::filesystem::path(characterPath).parent_path() / mesh).lexically_normal().string();
}

CharacterMesh loadCharacterMesh(const CharacterFile& c, const std::string& characterPath) {
    return loadCharacterMesh(c, characterPath, nullptr);
}

CharacterMesh loadCharacterMesh(const CharacterFile& c, const std::string& characterPath,
                                GltfDocument* document) {
    const std::string path = resolvedMeshPath(c, characterPath);
    const std::string sha = sha256File(path);
    if (sha != c.meshSha256)
        throw CharacterError(
            characterPath + ": /mesh/sha256: " + path +
            " was changed since the fit (its sha256 differs): run `articula character fit` again");
    std::string ext = std::filesystem::path(path).extension().string();
    for (auto& ch : ext) ch = char(std::tolower(static_cast<unsigned char>(ch)));
    CharacterMesh mesh;
    if (document && (ext == ".glb" || ext == ".gltf" || ext == ".vrm")) {
        *document = readGltfDocument(path);
        mesh = characterMeshFromGltf(*document);
    } else {
        mesh = readCharacterMeshFile(path);
    }
    for (const auto& part : c.parts) {
        bool matched = false;
        for (auto& p : mesh.primitives)
            if (p.mesh == part.mesh && p.primitive == part.primitive) {
                if (p.positions.size() != part.vertices)
                    throw CharacterError(
                        characterPath + ": /parts: mesh " + std::to_string(part.mesh) + " has " +
                        std::to_string(p.positions.size()) + " vertices, the file says " +
                        std::to_string(part.vertices));
                p.role = part.role;
                matched = true;
            }
        if (!matched)
            throw CharacterError(characterPath + ": /parts: no mesh " + std::to_string(part.mesh) +
                                 " primitive " + std::to_string(part.primitive) + " in " + path);
    }
    return mesh;
}

}  // namespace articula::character
