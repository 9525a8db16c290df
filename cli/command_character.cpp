// articula character: fit articula's head to the user's own mesh (docs/CHARACTER.md).
//   character fit MESH [--library LIB] [--landmarks FILE] [--part NAME=ROLE]... -o CHAR.json
//   character info CHAR.json
//   character pose CHAR.json [POSE[=WEIGHT]]... -o OUT.obj   (the skin posed, to look at)
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "articula/character/character.hpp"
#include "articula/character/character_fit.hpp"
#include "articula/character/deformer.hpp"
#include "articula/character/mesh_reader.hpp"
#include "articula/character/parts.hpp"
#include "articula/io/terminal_text.hpp"
#include "articula/library/library_io.hpp"
#include "articula/library/library_merge.hpp"
#include "command_registry.hpp"
#include "head_source.hpp"

namespace articula::cli {
namespace {

using namespace articula::character;

struct CharacterOptions {
    std::string mesh, library, landmarks, output, file;
    std::vector<std::string> parts, poses;
};

void printLandmarks(const FaceLandmarks& l) {
    std::printf("landmarks (the mesh's units; the head's own left is +x):\n");
    for (const auto& [name, p] : namedLandmarks(l))
        std::printf("  %-19s %10.4f %10.4f %10.4f\n", name.c_str(), p.x, p.y, p.z);
    std::printf("  %-19s %zu points from the right corner to the left\n", "lip_seam",
                l.seamUpper.size());
}

void printFigures(const FitFigures& f) {
    const bool met = f.meanPercent <= 0.5 && f.p95Percent <= 1.5;
    std::printf(
        "fit: mean %.3f %%, p95 %.3f %%, max %.3f %% of the head height (%.4g), over %d face "
        "vertices; goal mean <= "
        "0.5 %%, p95 <= 1.5 %%: %s\n",
        f.meanPercent, f.p95Percent, f.maxPercent, f.headHeight, f.samples,
        met ? "met" : "NOT met");
}

void printParts(const std::vector<PartEntry>& parts) {
    std::printf("parts:\n");
    for (const auto& p : parts)
        std::printf("  mesh %d.%d %-24s %-24s %-12s %zu vertices\n", p.mesh, p.primitive,
                    printable(p.name).c_str(), printable(p.material).c_str(),
                    std::string(partRoleName(p.role)).c_str(), p.vertices);
}

int fail(const std::exception& e) {
    std::fprintf(stderr, "articula character: %s\n", printable(e.what(), Newlines::Keep).c_str());
    return 1;
}

int runFit(const CharacterOptions& o) {
    FittedCharacter fitted;
    try {
        FitOptions options;
        for (const auto& p : o.parts) options.parts.push_back(parsePartOverride(p));
        options.landmarksFile = o.landmarks;
        options.characterPath = o.output;
        const PoseLibrary library =
            loadLibraryOrThrow(o.library.empty() ? defaultLibraryPath() : o.library);
        fitted = fitCharacter(o.mesh, library, options);
    } catch (const LibraryLoadFailure& e) {
        std::fprintf(stderr, "%s\n", printable(e.messages(), Newlines::Keep).c_str());
        return 1;
    } catch (const CharacterError& e) {
        return fail(e);
    }
    const CharacterFile& c = fitted.file;
    printParts(c.parts);
    printLandmarks(c.landmarks);
    printFigures(c.figures);
    std::printf("bound: %zu vertices move (the face's skin, the mouth interior, the lower jaw)\n",
                fitted.boundVertices);
    try {
        saveCharacterFile(c, o.output);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "articula character: cannot write %s: %s\n",
                     printable(o.output).c_str(), e.what());
        return 3;
    }
    std::printf("wrote %s\n", printable(o.output).c_str());
    return 0;
}

int runInfo(const CharacterOptions& o) {
    try {
        const CharacterFile c = readCharacterFile(o.file);
        std::printf("file:      %s\n", printable(o.file).c_str());
        std::printf("mesh:      %s (sha256 %s)\n", printable(c.meshPath).c_str(),
                    c.meshSha256.c_str());
        std::printf("library:   %s, %zu poses, %zu muscles, net %d x %d\n",
                    printable(c.library.name).c_str(), c.library.poses.size(),
                    c.library.muscles.size(), c.library.head.spec.nu, c.library.head.spec.nv);
        std::printf("scale:     %.6g mesh units per head unit\n", c.headToMesh.scale);
        printParts(c.parts);
        printLandmarks(c.landmarks);
        printFigures(c.figures);
    } catch (const std::exception& e) {
        return fail(e);
    }
    return 0;
}

// The skin and lower jaw posed, as OBJ (positions only), to look at in any viewer.
int runPose(const CharacterOptions& o) {
    try {
        const CharacterFile c = readCharacterFile(o.file);
        CharacterMesh mesh = loadCharacterMesh(c, o.file);
        const Deformer deformer(c, mesh);
        TargetSpec spec;
        spec.name = "pose";
        for (const auto& p : o.poses) {
            const auto eq = p.rfind('=');
            spec.poses.push_back(
                {p.substr(0, eq), eq == std::string::npos ? 1.0 : std::stod(p.substr(eq + 1))});
        }
        const MorphTargets t = deformer.targets({spec});
        for (std::size_t k = 0; k < t.primitives.size(); ++k) {
            auto& prim = mesh.primitives[deformer.movingPrimitives()[k]];
            const glm::mat3 back = glm::inverse(prim.toAccessor);
            for (std::size_t v = 0; v < prim.positions.size(); ++v)
                prim.positions[v] += back * t.primitives[k].deltas[0][v];
        }
        std::string out;
        std::size_t base = 1;
        for (const auto& p : mesh.primitives) {
            if (p.role == PartRole::Other) continue;
            out += "o " + p.name + "_" + std::string(partRoleName(p.role)) + "\n";
            for (const auto& v : p.positions)
                out += "v " + std::to_string(v.x) + " " + std::to_string(v.y) + " " +
                       std::to_string(v.z) + "\n";
            for (std::size_t f = 0; f + 2 < p.triangles.size(); f += 3)
                out += "f " + std::to_string(base + p.triangles[f]) + " " +
                       std::to_string(base + p.triangles[f + 1]) + " " +
                       std::to_string(base + p.triangles[f + 2]) + "\n";
            base += p.positions.size();
        }
        writeOutput(o.output, out);
    } catch (const std::exception& e) {
        return fail(e);
    }
    return 0;
}

const bool registered = registerCommand(
    "character", "Fit articula's head to your own character's mesh, and look at the fit",
    [](CLI::App& sub) {
        auto o = std::make_shared<CharacterOptions>();
        sub.require_subcommand(1);
        auto* fit = sub.add_subcommand(
            "fit", "Find the face, fit the head to it, bind, write a character file");
        fit->add_option("MESH", o->mesh, "the character: .glb .gltf .vrm .obj .fbx .dae")
            ->required();
        fit->add_option("--library", o->library,
                        "pose library whose head and poses to fit (default: the shipped one)");
        fit->add_option("--landmarks", o->landmarks,
                        "JSON file of landmarks to use instead of the ones found");
        fit->add_option("--part", o->parts,
                        "NAME=ROLE: the part NAME (primitive or material) is ROLE "
                        "(skin, eyes, upper_teeth, lower_teeth, other)");
        fit->add_option("-o,--output", o->output, "character file to write (atomically)")
            ->required();
        auto* info = sub.add_subcommand("info", "What a character file holds");
        info->add_option("CHAR", o->file, "character file")->required();
        auto* pose = sub.add_subcommand("pose", "Write the character in a pose mix as OBJ");
        pose->add_option("CHAR", o->file, "character file")->required();
        pose->add_option("POSE", o->poses, "pose keys, each KEY or KEY=WEIGHT (none: rest)");
        pose->add_option("-o,--output", o->output, "OBJ to write")->required();
        sub.footer(
            "Exit codes: 0 ok, 1 bad input (no face, sealed mouth, bad file), 2 bad usage, 3 "
            "cannot write.");
        return [o, fit, info] {
            if (fit->parsed()) return runFit(*o);
            if (info->parsed()) return runInfo(*o);
            return runPose(*o);
        };
    });

}  // namespace
}  // namespace articula::cli
