// articula info: what a pose library holds, and which letters of its alphabet it covers.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/io/utf8.hpp"
#include "articula/library/library_io.hpp"
#include "command_registry.hpp"

namespace articula::cli {
namespace {

struct InfoOptions {
    std::string file;
    bool json = false;
};

struct Coverage {
    std::vector<std::string> letters;  // the alphabet's letters, in order, once each
    std::vector<std::string> missing;  // those neither a pose key nor an alias
};

Coverage coverage(const PoseLibrary& lib) {
    Coverage c;
    for (const CodePoint& cp : decodeUtf8(lib.alphabet, Utf8Mode::Lenient).codePoints) {
        std::string letter;
        appendUtf8(letter, cp.value);
        if (std::find(c.letters.begin(), c.letters.end(), letter) != c.letters.end()) continue;
        c.letters.push_back(letter);
        if (lib.poseIndex(letter) < 0 && !lib.aliases.count(letter)) c.missing.push_back(letter);
    }
    return c;
}

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

std::string range(const std::pair<int, int>& r) {
    return std::to_string(r.first) + ".." + std::to_string(r.second);
}

std::size_t displayWidth(const std::string& s) {
    return decodeUtf8(s, Utf8Mode::Lenient).codePoints.size();
}

std::string padded(const std::string& s, std::size_t width) {
    const std::size_t w = displayWidth(s);
    return w >= width ? s : s + std::string(width - w, ' ');
}

std::string joined(const std::vector<std::string>& items, const char* separator = " ") {
    std::string out;
    for (std::size_t k = 0; k < items.size(); ++k) out += (k ? separator : "") + items[k];
    return out;
}

void printText(const std::string& file, const PoseLibrary& lib) {
    const SurfaceSpec& s = lib.head.spec;
    // Names, keys and the alphabet are the file's: shown, never obeyed by the terminal.
    auto field = [](const char* name, const std::string& value) {
        std::printf("%-10s %s\n", name, printable(value).c_str());
    };
    field("file:", file);
    field("name:", lib.name.empty() ? "(none)" : lib.name);
    field("author:", lib.author.empty() ? "(none)" : lib.author);
    field("license:", lib.license.empty() ? "(none)" : lib.license);
    field("language:", lib.language.empty() ? "(none)" : lib.language);
    field("format:", std::to_string(lib.formatVersion));
    field("net:", std::to_string(s.nu) + " x " + std::to_string(s.nv) + " control points, orders " +
                      std::to_string(s.orderU) + " x " + std::to_string(s.orderV));
    field("duration:", num(lib.defaultDuration) + " s a sound (pauses: word " +
                           num(lib.pauses.word) + " s, comma " + num(lib.pauses.comma) +
                           " s, sentence " + num(lib.pauses.sentence) + " s)");
    field("unknown:",
          lib.unknown == UnknownPolicy::Skip ? "skip" : "fallback to \"" + lib.fallbackPose + "\"");
    field("muscles:", std::to_string(lib.muscles.size()));
    std::size_t width = 0;
    for (const Muscle& m : lib.muscles) width = std::max(width, displayWidth(m.name));
    for (const Muscle& m : lib.muscles) {
        std::string line =
            "centre (" + num(m.centerI) + ", " + num(m.centerJ) + ")  sigma " + num(m.sigma);
        if (m.mask.rows) line += "  rows " + range(*m.mask.rows);
        if (m.mask.columns)
            line += "  columns " + range(*m.mask.columns) +
                    (m.mask.columns->first > m.mask.columns->second ? " (across the seam)" : "");
        if (!m.mirrorOf.empty()) line += "  mirror of " + m.mirrorOf;
        std::printf("  %s  %s\n", printable(padded(m.name, width)).c_str(),
                    printable(line).c_str());
    }
    std::vector<std::string> keys;
    for (const Pose& p : lib.poses) keys.push_back(p.key);
    field("poses:", std::to_string(lib.poses.size()) + ": " + joined(keys));
    if (lib.alphabet.empty()) {
        field("letters:", "no alphabet given");
    } else {
        const Coverage c = coverage(lib);
        field("letters:", std::to_string(c.letters.size() - c.missing.size()) + "/" +
                              std::to_string(c.letters.size()) + " of the alphabet covered" +
                              (c.missing.empty() ? "" : " (missing: " + joined(c.missing) + ")"));
    }
    std::vector<std::string> aliases;
    for (const auto& [letter, key] : lib.aliases) aliases.push_back(letter + " -> " + key);
    field("aliases:", aliases.empty() ? "(none)" : joined(aliases, ", "));
}

void printJson(const std::string& file, const PoseLibrary& lib) {
    using nlohmann::ordered_json;
    ordered_json j;
    j["file"] = file;
    j["name"] = lib.name;
    j["author"] = lib.author;
    j["license"] = lib.license;
    j["language"] = lib.language;
    j["format_version"] = lib.formatVersion;
    j["net"] = {{"nu", lib.head.spec.nu},
                {"nv", lib.head.spec.nv},
                {"order", {lib.head.spec.orderU, lib.head.spec.orderV}}};
    j["default_duration"] = lib.defaultDuration;
    ordered_json muscles = ordered_json::array();
    for (const Muscle& m : lib.muscles) {
        ordered_json mj = {
            {"name", m.name}, {"center", {m.centerI, m.centerJ}}, {"sigma", m.sigma}};
        if (m.mask.rows) mj["mask"]["rows"] = {m.mask.rows->first, m.mask.rows->second};
        if (m.mask.columns) mj["mask"]["columns"] = {m.mask.columns->first, m.mask.columns->second};
        if (!m.mirrorOf.empty()) mj["mirror_of"] = m.mirrorOf;
        muscles.push_back(mj);
    }
    j["muscles"] = muscles;
    ordered_json keys = ordered_json::array();
    for (const Pose& p : lib.poses) keys.push_back(p.key);
    j["poses"] = keys;
    const Coverage c = coverage(lib);
    j["letters"] = {{"alphabet", c.letters.size()},
                    {"covered", c.letters.size() - c.missing.size()},
                    {"missing", c.missing}};
    j["aliases"] = lib.aliases;
    std::printf("%s\n", j.dump(2).c_str());
}

int runInfo(const InfoOptions& o) {
    if (character::isCharacterFile(o.file)) {
        // A character file: its library (the head fitted to the character).
        try {
            const auto c = character::readCharacterFile(o.file);
            if (o.json)
                printJson(o.file, c.library);
            else {
                printText(o.file, c.library);
                std::printf("%-10s %s, fitted: mean %.3g %%, p95 %.3g %% of the head height\n",
                            "character:", printable(c.meshPath).c_str(), c.figures.meanPercent,
                            c.figures.p95Percent);
            }
        } catch (const character::CharacterError& e) {
            std::fprintf(stderr, "%s\n", printable(e.what(), Newlines::Keep).c_str());
            return 1;
        }
        std::fflush(stdout);
        return 0;
    }
    const LoadResult r = loadLibrary(o.file);
    std::fputs(r.formatted().c_str(), stderr);
    if (!r.ok()) return 1;
    if (o.json)
        printJson(o.file, *r.library);
    else
        printText(o.file, *r.library);
    std::fflush(stdout);
    return 0;
}

const bool registered = registerCommand(
    "info", "Describe a pose library: net, muscles, poses, letters covered", [](CLI::App& sub) {
        auto o = std::make_shared<InfoOptions>();
        sub.add_option("FILE", o->file, "pose library JSON file")->required();
        sub.add_flag("--json", o->json, "machine-readable output (one JSON object)");
        sub.footer(
            "A letter of the alphabet is covered when it is a pose key or an alias. An invalid "
            "file prints its problems on stderr and exits 1.");
        return [o] { return runInfo(*o); };
    });

}  // namespace
}  // namespace articula::cli
