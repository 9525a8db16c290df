// Built into the character module (the parent decodes) and into articula-assimp-reader (the
// child encodes): it uses only the header-defined parts of character_mesh.hpp.
#include "articula/character/assimp_reply.hpp"

#include <cmath>
#include <cstring>
#include <utility>

namespace articula::character {
namespace {

template <typename T>
void put(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

void putText(std::string& out, std::string_view text) {
    put(out, std::uint32_t(text.size()));
    out.append(text);
}

std::string header(std::uint32_t kind, std::size_t payload) {
    std::string out(kAssimpReplyMagic, sizeof kAssimpReplyMagic);
    put(out, kAssimpReplyVersion);
    put(out, kind);
    put(out, std::uint64_t(payload));
    return out;
}

// Reads the reply front to back; every read is checked against the bytes left first.
class Cursor {
  public:
    Cursor(std::string_view bytes, const std::string& path) : bytes_(bytes), path_(path) {}

    [[noreturn]] void malformed(const std::string& what, std::size_t at) const {
        throw CharacterError(path_ + ": the Assimp reader's reply is malformed at byte " +
                             std::to_string(at) + ": " + what);
    }
    std::size_t at() const { return at_; }
    std::size_t left() const { return bytes_.size() - at_; }

    template <typename T>
    T read(const char* what) {
        if (left() < sizeof(T))
            malformed(std::string(what) + " is cut off (end of the reply)", at_);
        T value;
        std::memcpy(&value, bytes_.data() + at_, sizeof(T));
        at_ += sizeof(T);
        return value;
    }
    // A count of `unit`-byte items, at most `limit`, whose bytes must all be there.
    std::size_t count(const char* what, std::size_t unit, std::size_t limit) {
        const std::size_t where = at_;
        const std::uint32_t n = read<std::uint32_t>(what);
        if (n > limit)
            malformed(std::string(what) + " " + std::to_string(n) + " exceeds the limit " +
                          std::to_string(limit),
                      where);
        if (std::uint64_t(n) * unit > left())
            malformed(std::string(what) + " " + std::to_string(n) + " needs " +
                          std::to_string(std::uint64_t(n) * unit) + " bytes, " +
                          std::to_string(left()) + " are left",
                      where);
        return n;
    }
    std::string text(const char* what, std::size_t limit) {
        const std::size_t n = count(what, 1, limit);
        std::string out(bytes_.substr(at_, n));
        at_ += n;
        return out;
    }
    template <typename T>
    void array(T* out, std::size_t n) {  // n * sizeof(T) bytes, already checked by count()
        if (n == 0) return;              // an empty vector's data() may be null
        std::memcpy(out, bytes_.data() + at_, n * sizeof(T));
        at_ += n * sizeof(T);
    }

  private:
    std::string_view bytes_;
    const std::string& path_;
    std::size_t at_ = 0;
};

// A reason is shown to the user: no control characters, whatever the child sent.
std::string printable(std::string reason) {
    for (char& c : reason)
        if ((unsigned char)c < 0x20 || c == 0x7f) c = '?';
    return reason;
}

}  // namespace

std::string encodeAssimpMesh(const CharacterMesh& mesh) {
    std::string body;
    put(body, std::uint32_t(mesh.primitives.size()));
    for (const CharacterPrimitive& p : mesh.primitives) {
        put(body, std::uint32_t(p.mesh));
        put(body, std::int32_t(p.materialIndex));
        putText(body, p.name);
        putText(body, p.material);
        put(body, std::uint32_t(p.positions.size()));
        for (const glm::vec3& v : p.positions) {
            put(body, v.x);
            put(body, v.y);
            put(body, v.z);
        }
        put(body, std::uint32_t(p.uv.empty() ? 0 : 1));
        for (const glm::vec2& t : p.uv) {
            put(body, t.x);
            put(body, t.y);
        }
        put(body, std::uint32_t(p.triangles.size() / 3));
        body.append(reinterpret_cast<const char*>(p.triangles.data()),
                    p.triangles.size() * sizeof(std::uint32_t));
    }
    return header(0, body.size()) + body;
}

std::string encodeAssimpFailure(std::string_view reason) {
    reason = reason.substr(0, kMaxAssimpReasonBytes);
    return header(1, reason.size()) + std::string(reason);
}

CharacterMesh decodeAssimpReply(std::string_view reply, const std::string& path) {
    Cursor in(reply, path);
    if (reply.size() < kAssimpReplyHeaderBytes)
        in.malformed(std::to_string(reply.size()) + " bytes, shorter than its " +
                         std::to_string(kAssimpReplyHeaderBytes) + "-byte header",
                     0);
    if (std::memcmp(reply.data(), kAssimpReplyMagic, sizeof kAssimpReplyMagic) != 0)
        in.malformed("it does not start with \"ARTASSIM\"", 0);
    in.read<std::uint64_t>("magic");
    const std::uint32_t version = in.read<std::uint32_t>("version");
    if (version != kAssimpReplyVersion)
        in.malformed("version " + std::to_string(version) + ", this articula reads " +
                         std::to_string(kAssimpReplyVersion) +
                         " (a reader from another build of articula?)",
                     8);
    const std::uint32_t kind = in.read<std::uint32_t>("kind");
    if (kind > 1) in.malformed("kind " + std::to_string(kind) + " (0 mesh, 1 failure)", 12);
    const std::uint64_t payload = in.read<std::uint64_t>("payload length");
    if (payload != in.left())
        in.malformed("the header says " + std::to_string(payload) + " bytes follow, " +
                         std::to_string(in.left()) + " do",
                     16);
    if (kind == 1) {  // the whole payload is the reason
        if (payload > kMaxAssimpReasonBytes)
            in.malformed("a reason of " + std::to_string(payload) + " bytes (at most " +
                             std::to_string(kMaxAssimpReasonBytes) + ")",
                         16);
        throw CharacterError(path + ": " + printable(std::string(reply.substr(in.at()))));
    }

    CharacterMesh mesh;
    mesh.path = path;
    // Each mesh takes at least its 28 fixed bytes.
    const std::size_t meshes = in.count("mesh count", 28, kMaxAssimpMeshes);
    std::size_t vertices = 0, triangles = 0;
    long long previous = -1;
    for (std::size_t m = 0; m < meshes; ++m) {
        CharacterPrimitive p;
        const std::size_t start = in.at();
        const std::uint32_t index = in.read<std::uint32_t>("mesh index");
        if (index > 0x7fffffffu || (long long)index <= previous)
            in.malformed("mesh index " + std::to_string(index) + " after " +
                             std::to_string(previous) + " (not increasing)",
                         start);
        previous = index;
        p.mesh = int(index);
        p.primitive = 0;
        const std::size_t materialAt = in.at();
        p.materialIndex = in.read<std::int32_t>("material index");
        if (p.materialIndex < -1)
            in.malformed("material index " + std::to_string(p.materialIndex), materialAt);
        p.name = printable(in.text("mesh name length", kMaxAssimpNameBytes));
        p.material = printable(in.text("material name length", kMaxAssimpNameBytes));
        const std::string what = "mesh " + std::to_string(index) + " (" + p.name + ")";
        const std::size_t n = in.count("vertex count", 12, kMaxCharacterVertices);
        vertices += n;
        if (vertices > kMaxCharacterVertices)
            throw CharacterError(path + ": more than " + std::to_string(kMaxCharacterVertices) +
                                 " vertices");
        p.positions.resize(n);
        in.array(reinterpret_cast<float*>(p.positions.data()), 3 * n);
        for (std::size_t k = 0; k < n; ++k) {
            const glm::vec3& v = p.positions[k];
            if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                throw CharacterError(path + ": " + what + ": vertex " + std::to_string(k) +
                                     " is not a finite position");
        }
        const std::size_t uvAt = in.at();
        const std::uint32_t hasUv = in.read<std::uint32_t>("has-UV flag");
        if (hasUv > 1) in.malformed("has-UV flag " + std::to_string(hasUv) + " (0 or 1)", uvAt);
        if (hasUv) {
            if (std::uint64_t(n) * 8 > in.left())
                in.malformed("the UVs of " + std::to_string(n) + " vertices are cut off", uvAt);
            p.uv.resize(n);
            in.array(reinterpret_cast<float*>(p.uv.data()), 2 * n);
        }
        const std::size_t t = in.count("triangle count", 12, kMaxCharacterTriangles);
        triangles += t;
        if (triangles > kMaxCharacterTriangles)
            throw CharacterError(path + ": more than " + std::to_string(kMaxCharacterTriangles) +
                                 " triangles");
        p.triangles.resize(3 * t);
        in.array(p.triangles.data(), 3 * t);
        for (std::size_t k = 0; k < p.triangles.size(); ++k)
            if (p.triangles[k] >= n)
                throw CharacterError(path + ": " + what + ": triangle " + std::to_string(k / 3) +
                                     " names vertex " + std::to_string(p.triangles[k]) + " of " +
                                     std::to_string(n));
        if (!p.triangles.empty()) mesh.primitives.push_back(std::move(p));
    }
    if (in.left() != 0)
        in.malformed(std::to_string(in.left()) + " bytes after the last mesh", in.at());
    if (mesh.primitives.empty()) throw CharacterError(path + ": no triangles in the mesh");
    return mesh;
}

}  // namespace articula::character
