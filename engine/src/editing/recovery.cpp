#include "articula/editing/recovery.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

#include "articula/io/atomic_file.hpp"
#include "articula/io/strict_json.hpp"
#include "articula/io/user_dirs.hpp"

namespace articula {

namespace fs = std::filesystem;

namespace {

// Key order is kept, so the embedded library reads back with its landmarks etc. in file order.
using Json = nlohmann::ordered_json;

constexpr const char* kUntitledName = "untitled.json";

std::uint64_t fnv1a64(const std::string& s) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::int64_t nowMs() {
    using namespace std::chrono;
    return duration_cast<milliseconds>(system_clock::now().time_since_epoch()).count();
}

// The recovery file's header fields; nullopt when the text is not a recovery file.
std::optional<RecoveryFile> readHeader(const std::string& path, const Json& j) {
    if (!j.is_object() || !j.contains("articula_recovery") || !j.contains("library")) return {};
    const auto& v = j["articula_recovery"];
    if (!v.is_number_integer() || v.get<int>() != kRecoveryFormatVersion) return {};
    RecoveryFile f;
    f.path = path;
    if (auto it = j.find("original_path"); it != j.end() && it->is_string())
        f.originalPath = it->get<std::string>();
    if (auto it = j.find("written_at_ms"); it != j.end() && it->is_number_integer())
        f.writtenAtMs = it->get<std::int64_t>();
    return f;
}

// A recovery file holds one library and a small header: anything much larger is not one (and
// is not read into memory whole).
constexpr std::uintmax_t kMaxRecoveryFileBytes = kMaxLibraryFileBytes + 64 * 1024;

bool readFile(const std::string& path, std::string& out) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > kMaxRecoveryFileBytes) return false;
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream s;
    s << in.rdbuf();
    out = s.str();
    return !in.bad() && out.size() <= kMaxRecoveryFileBytes;
}

// The strict reader (io/strict_json.hpp): bounded depth and size, so that a hostile file
// in the state directory cannot exhaust the stack when the library in it is written out
// again (nlohmann's dump recurses); nullopt when it is not JSON.
std::optional<Json> parseJson(const std::string& text) {
    StrictJson doc = parseStrictJson(text);
    if (!doc.ok()) return std::nullopt;
    return std::move(doc.value);
}

LoadResult failure(const std::string& file, const std::string& message) {
    LoadResult r;
    r.file = file;
    r.issues.push_back({"", message, false, 0, 0});
    return r;
}

}  // namespace

std::string stateDirectory() {
    return detail::userDirectory("ARTICULA_STATE_DIR", "XDG_STATE_HOME", ".local/state", "state");
}

std::string recoveryDirectory() {
    return (fs::path(stateDirectory()) / "recovery").string();
}

std::string recoveryPathFor(const std::string& documentPath) {
    std::string name = kUntitledName;
    if (!documentPath.empty()) {
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016llx",
                      static_cast<unsigned long long>(fnv1a64(detail::absolutePath(documentPath))));
        name = std::string(hex) + ".json";
    }
    return (fs::path(recoveryDirectory()) / name).string();
}

void writeRecovery(const Document& doc, const std::string& characterSetup) {
    const std::string file = recoveryPathFor(doc.path());
    detail::ensurePrivateDirectory(fs::path(file).parent_path().string());
    // The library text is embedded verbatim: it is a JSON object, exactly as a save writes it.
    std::string setup;
    if (!characterSetup.empty()) {
        const std::optional<Json> j = parseJson(characterSetup);
        if (!j || !j->is_object())
            throw std::runtime_error(file + ": the character setup to keep is not a JSON object");
        setup = ",\n  \"character_setup\": " + j->dump();
    }
    const std::string text =
        "{\n  \"articula_recovery\": " + std::to_string(kRecoveryFormatVersion) +
        ",\n  \"original_path\": " + nlohmann::json(detail::absolutePath(doc.path())).dump() +
        ",\n  \"written_at_ms\": " + std::to_string(nowMs()) + setup +
        ",\n  \"library\": " + serializeLibrary(doc.library()) + "\n}\n";
    writeFileAtomically(file, text);
}

std::string recoveredCharacterSetup(const RecoveryFile& file) {
    std::string text;
    if (!readFile(file.path, text)) return {};
    const std::optional<Json> j = parseJson(text);
    if (!j || !j->is_object() || !j->contains("character_setup")) return {};
    const Json& setup = (*j)["character_setup"];
    return setup.is_object() ? setup.dump() : std::string();
}

std::vector<RecoveryFile> listRecoveries() {
    std::vector<RecoveryFile> found;
    std::error_code ec;
    const fs::path dir = recoveryDirectory();
    if (!fs::is_directory(dir, ec)) return found;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path p = it->path();
        if (p.extension() != ".json" || p.filename().string().front() == '.') continue;
        if (!it->is_regular_file(ec)) continue;
        std::string text;
        if (!readFile(p.string(), text)) continue;
        const std::optional<Json> j = parseJson(text);
        if (!j) continue;
        if (auto f = readHeader(p.string(), *j)) found.push_back(std::move(*f));
    }
    std::sort(found.begin(), found.end(), [](const RecoveryFile& a, const RecoveryFile& b) {
        return a.writtenAtMs != b.writtenAtMs ? a.writtenAtMs > b.writtenAtMs : a.path < b.path;
    });
    return found;
}

std::optional<RecoveryFile> findRecovery() {
    auto all = listRecoveries();
    if (all.empty()) return std::nullopt;
    return all.front();
}

Document restoreRecovery(const RecoveryFile& file) {
    std::string text;
    if (!readFile(file.path, text))
        throw LibraryLoadError(failure(file.path, "cannot read the recovery file"));
    const std::optional<Json> j = parseJson(text);
    if (!j || !readHeader(file.path, *j))
        throw LibraryLoadError(failure(file.path, "not an articula recovery file (version " +
                                                      std::to_string(kRecoveryFormatVersion) +
                                                      ")"));
    LoadResult loaded = parseLibrary((*j)["library"].dump(), file.path);
    if (!loaded.ok()) throw LibraryLoadError(std::move(loaded));
    const auto header = readHeader(file.path, *j);
    Document doc(std::move(*loaded.library), header->originalPath);
    doc.markUnsaved();
    return doc;
}

void discardRecovery(const std::string& documentPath) {
    RecoveryFile f;
    f.path = recoveryPathFor(documentPath);
    discardRecoveryFile(f);
}

void discardRecovery(const Document& doc) {
    discardRecovery(doc.path());
}

void discardRecoveryFile(const RecoveryFile& file) {
    std::error_code ec;
    fs::remove(file.path, ec);
    if (ec) throw std::runtime_error("cannot remove " + file.path + ": " + ec.message());
}

}  // namespace articula
